#pragma once
// The overall verdict of a run: which terms reached the spec's target observability
// degree (plan.target_observability), which stayed below it, and which the log does
// not determine at all (below io::kNotObservableBelow), as the result file's "status".

#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/io/calibration_result_json.h"

namespace imucal::report {

using io::TermStatus;

struct Verdict {
  std::vector<int> atTarget, belowTarget, notObservable;  ///< term indices, state order
  bool reached() const { return belowTarget.empty() && notObservable.empty(); }
};

/// Over the first `termCount` terms (the model's: 21, or 30 with g-sensitivity).
Verdict verdictOf(const TermVector& observability, double target, int termCount);

}  // namespace imucal::report
