#pragma once
// Reading a plan file (DESIGN.md section 9) with everything `imucal plan` wrote about
// each step, for the report: the turn (as readPlanFile reads it), when it starts, the
// face down after it and the predicted observability of every term. A plan holding
// only axis, sign and angle_deg per step is valid: the start times and faces follow
// from the turns, and the plan has no prediction.

#include <string>
#include <vector>

#include "imucal/plan/path_planner.h"

namespace imucal::io {

struct PlanFile {
  Plan plan;               ///< steps, sequence, total time, termination, final observability
  bool predicted = false;  ///< every step carries its predicted observability
  std::string method;      ///< "method" ("greedy", "beam"); empty when absent
};

/// Throws InputError (file, line, "steps[3].observability.Bgx", reason) for a malformed
/// plan, or one where some steps carry a prediction and others do not.
PlanFile readPlanSteps(const std::string& path, const SensorSpec& spec);

}  // namespace imucal::io
