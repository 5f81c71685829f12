#pragma once
// The result file of `imucal sixpos` (DESIGN.md section 9): the terms file form
// {"units": "SI", "terms": {"Bgx": {"value", "sigma"}, ...}}, in the system-level frame
// (lower-triangular dKa), followed by
//   "method": "six-position", "gyro_method": "turns" | "rate-table", "gravity_m_s2",
//   "placement_sigma_deg", "placement_pairs": how repeatably the unit sat on a face
//   "earth_rate_bound": {"Bgx": b, ...}   what the unknown heading may leave (in sigma)
//   "frame_rotation": Q (rows), pose frame -> accelerometer frame
//   "accel_pose_frame", "gyro_pose_frame": I + S and I + dKg in the pose frame (rows)
//   "poses": [{"pose", "down", "start_s", "end_s", "samples", "mean_gyro_rad_s",
//              "mean_accel_m_s2", "tilt_deg"}]
//   "rotations": [{"axis", "down_before", "start_s", "end_s", "measured", "used", "reason"}]
//   "notes": [...], "compensation": the form of compensation_json.h
//   "spec", "log", "generator"

#include <string>

#include "imucal/discrete/six_position.h"

namespace imucal::io {

/// Writes the result atomically.
void writeDiscreteResult(const std::string& path, const SixPositionResult& result, const SensorSpec& spec,
                         const std::string& logPath);

}  // namespace imucal::io
