#pragma once
// Reading a plan file (DESIGN.md section 9) as a rotation sequence to simulate or
// analyse:
//   {"steps": [{"axis": "x", "sign": 1, "angle_deg": 90, "rate_deg_s": 3, "dwell_s": 0,
//               ...}, ...], "total_time_s": 390, "termination": "target"}
// A step needs only axis, sign and angle_deg; rate and dwell default to the spec's,
// and the still periods are the spec's (or the file's `initial_still_s`,
// `final_still_s` when present).

#include <string>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/plan/path_planner.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal::io {

class JsonSource;

/// Throws InputError (file, line, "steps[3].axis", reason) for a malformed plan.
RotationSequence readPlanFile(const std::string& path, const SensorSpec& spec);
/// The same from a file already parsed, for readers that need more of it.
RotationSequence readPlanFile(const JsonSource& source, const SensorSpec& spec);

/// Writes a plan atomically: the steps with axis, sign, angle_deg, rate_deg_s, dwell_s,
/// start_s, duration_s, down and the predicted observability of every term, then
/// initial_still_s, final_still_s, total_time_s, termination, method and the final
/// observability (after the final still); where the plan holds its predicted sigma (one
/// the planner made, not one read from a file) also final_sigma and each term's
/// target_sigma (SI, 0: no target), and for the shortest search fewest_turns_proved.
void writePlanFile(const std::string& path, const Plan& plan, const std::string& method);

/// Writes an analysis atomically (DESIGN.md section 9):
/// {"total_time_s": T, "path": name, "terms": {"Bgx": {"observability": o, "sigma": s}, ...}}.
void writeAnalysisFile(const std::string& path, const PathAnalysis& analysis, const std::string& pathName);

}  // namespace imucal::io
