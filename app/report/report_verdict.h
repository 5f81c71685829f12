#pragma once
// The overall verdict of a run: which terms reached their target (plan_target.h: the
// spec's target observability degree and target sigma), which stayed below it, and which
// the log does not determine at all (below io::kNotObservableBelow). Shared by the
// report and the workbench's results pane.

#include <QString>
#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/plan/plan_target.h"

namespace imucal::report {

using io::TermStatus;

struct Verdict {
  std::vector<int> atTarget, belowTarget, notObservable;  ///< term indices, state order
  bool reached() const { return belowTarget.empty() && notObservable.empty(); }
};

Verdict verdictOf(const TermVector& observability, const PlanTarget& target);

/// A result's degree and term status at its inflated sigma: the one rule of the result
/// file, the command line, the workbench and the report (calibration_result_json.h).
using io::resultDegree;
using io::resultStatus;
/// The verdict on a result (resultStatus per term).
Verdict resultVerdict(const TermVector& observability, double inflation, const PlanTarget& target);

/// A term's status as the result tables read: "at target", "below target", "not observable".
QString termStatusText(TermStatus status);

}  // namespace imucal::report
