#include "report/report_verdict.h"

#include "imucal/io/calibration_result_json.h"

namespace imucal::report {

Verdict verdictOf(const TermVector& observability, const PlanTarget& target) {
  Verdict verdict;
  for (int i = 0; i < target.termCount(); ++i) {
    switch (io::termStatus(observability(i), target.degree()(i))) {
      case TermStatus::AtTarget: verdict.atTarget.push_back(i); break;
      case TermStatus::BelowTarget: verdict.belowTarget.push_back(i); break;
      case TermStatus::NotObservable: verdict.notObservable.push_back(i); break;
    }
  }
  return verdict;
}

}  // namespace imucal::report
