#pragma once
// Reading a plan file (DESIGN.md section 9) with everything `imucal plan` wrote about
// each step, for the report: the turn (as readPlanFile reads it), when it starts, the
// face down after it and the predicted observability of every term. A plan holding
// only axis, sign and angle_deg per step is valid: the start times and faces follow
// from the turns, and the plan has no prediction.

#include <string>
#include <vector>

#include "imucal/path_planner.h"

namespace imucal::io {

struct PlanFile {
  Plan plan;               ///< steps, sequence, total time, termination, final observability
  bool predicted = false;  ///< every step carries its predicted observability
  std::string method;      ///< "method" ("greedy", "beam"); empty when absent
};

/// Throws InputError (file, line, "steps[3].observability.Bgx", reason) for a malformed
/// plan, or one where some steps carry a prediction and others do not.
PlanFile readPlanSteps(const std::string& path, const SensorSpec& spec);

/// The nominal attitude q_nb before each turn of `sequence` and after the last (size
/// turns + 1): level, z up at `heading`, then each turn composed as the trajectory does
/// (trajectory.cpp: q_nb(t2) = q_nb(t1) * rotation about the body axis).
std::vector<Quaternion> nominalStepAttitudes(const RotationSequence& sequence, double heading);

}  // namespace imucal::io
