#include "report/report_verdict.h"

#include "imucal/io/calibration_result_json.h"

namespace imucal::report {

Verdict verdictOf(const TermVector& observability, double target) {
  Verdict verdict;
  for (int i = 0; i < kTermCount; ++i) {
    if (observability(i) >= target) verdict.atTarget.push_back(i);
    else if (observability(i) >= io::kNotObservableBelow) verdict.belowTarget.push_back(i);
    else verdict.notObservable.push_back(i);
  }
  return verdict;
}

}  // namespace imucal::report
