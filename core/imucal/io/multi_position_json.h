#pragma once
// The result file of `imucal multipos` (DESIGN.md section 12.1): the terms file form
// {"units": "SI", "terms": {"Bgx": {"value", "sigma"}, ...}} in the system-level frame,
// followed by
//   "method": "multi-position", "accel_method": "gravity-norm" | "face-vectors",
//   "gravity_m_s2", "determination": {"Bgx": prior sigma / sigma, ...},
//   "residuals": {"gravity_norm_rms_raw_m_s2", "gravity_norm_rms_m_s2",
//                 "direction_rms_deg", "accel_variance_factor", "gyro_variance_factor"},
//   "poses": [{"start_s", "end_s", "samples", "mean_gyro_rad_s", "mean_accel_m_s2"}],
//   "motions_used", "notes": [...], "compensation", "spec", "log", "generator"

#include <QJsonObject>
#include <string>

#include "imucal/coarse/multi_position.h"

namespace imucal::io {

/// The keys after "terms" (for the multipos file and the coarse stage in a result).
QJsonObject multiPositionJson(const MultiPositionResult& result, const SensorSpec& spec);

/// Writes the result atomically.
void writeMultiPositionResult(const std::string& path, const MultiPositionResult& result, const SensorSpec& spec,
                              const std::string& logPath);

}  // namespace imucal::io
