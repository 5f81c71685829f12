#include "report/report_verdict.h"

#include "imucal/io/calibration_result_json.h"
#include "report/report_text.h"

namespace imucal::report {

Verdict verdictOf(const TermVector& observability, const PlanTarget& target) {
  return resultVerdict(observability, 1.0, target);
}

Verdict resultVerdict(const TermVector& observability, double inflation, const PlanTarget& target) {
  Verdict verdict;
  for (int i = 0; i < target.termCount(); ++i) {
    switch (resultStatus(observability(i), inflation, target.degree()(i))) {
      case TermStatus::AtTarget: verdict.atTarget.push_back(i); break;
      case TermStatus::BelowTarget: verdict.belowTarget.push_back(i); break;
      case TermStatus::NotObservable: verdict.notObservable.push_back(i); break;
    }
  }
  return verdict;
}

QString termStatusText(TermStatus status) {
  switch (status) {
    case TermStatus::AtTarget: return Report::tr("at target");
    case TermStatus::BelowTarget: return Report::tr("below target");
    case TermStatus::NotObservable: break;
  }
  return Report::tr("not observable");
}

}  // namespace imucal::report
