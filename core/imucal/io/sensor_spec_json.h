#pragma once
// The sensor spec file (DESIGN.md section 9): JSON with a display unit in every key,
// missing keys taking SensorSpec::defaults(), unknown keys rejected.
//
// Keys beyond DESIGN.md's example (all optional):
//   filter: update_rate_hz (zero-motion updates per second, default 100),
//           still_update_span (while the unit is still, one update spans this many of
//           them, default 3; 1: every one; docs/profile.md),
//           start_still_s (the still period the filter starts from, default 10),
//           max_passes (filter passes when re-linearizing to a fixed point, default 5)
//   gyro:  bias_instability_deg_h, bias_correlation_s, quantization_deg_s, range_deg_s
//   accel: bias_instability_ug, bias_correlation_s, quantization_mg, range_g
//   raw:   gyro_deg_s_per_count, gyro_offset_counts, accel_mg_per_count,
//          accel_offset_counts (a number, or [x, y, z])
//   plan.target_sigma (DESIGN.md section 12): gyro_bias_deg_h, gyro_scale_ppm,
//          gyro_nonorth_arcsec, accel_bias_ug, accel_scale_ppm, accel_nonorth_arcsec
//          (the 1-sigma each group should reach; 0 or absent: none); with it
//          plan.target_observability may be 0 (no target degree)
//   hand_motion: axis_error_deg, rate_unevenness, lever_arm_m [x, y, z] (the simulated
//          hand), fixed_centre (true: a turntable or gimbal; default false: by hand),
//          carry_m (how far the hand carries the unit while it turns; default 0.3 by
//          hand, 0 about a fixed centre)
//   model options (DESIGN.md section 13), each "auto" (default: the log decides,
//          calibration/model_options.h), "off" or a number: gyro.g_sensitivity_deg_s_g,
//          filter.turn_closure_deg (the attitude 1-sigma a motion leaves per sqrt(g s) of
//          specific force beyond gravity), hand_motion.hold_rate_deg_s (the hand's
//          rotation rate while it holds the unit, RMS per axis); filter.noise "auto" or
//          "off" (the spec's ARW and VRW as given)
//   site.gravity_m_s2 (local gravity where known; absent: the normal gravity formula)
//   simulation: g_sensitivity_deg_s_g, hold_rate_deg_s, turn_closure_deg, noise_factor,
//          warm_up_drift_deg_h, warm_up_time_s, gyro_random_walk_deg_h_sqrt_h,
//          accel_random_walk_ug_sqrt_s: what the simulated unit does beyond the model
//          (SimulationSpec)
//   log:   columns {"their_name": "gx_deg_s", ...},
//          preamble_lines (lines before the header that are not # comments: a logger's
//          metadata such as "Fs,100"; kept as comments), time: "column" (default) or
//          "rows" (no time column: row k at k / sample_rate_hz), header (the column
//          names of a log without a header line, comma-separated, e.g. for an Arduino's
//          "ax,ay,az,gx,gy,gz" counts "ax_counts,ay_counts,az_counts,gx_counts,gy_counts,
//          gz_counts"; "" or absent: the log has its header line; imu_log_csv.h)

#include <QByteArray>
#include <string>

#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Reads a spec file. Throws InputError (file, line, key, reason) for syntax errors,
/// unknown keys, values of the wrong type and every problem validateSpec() finds.
SensorSpec readSensorSpec(const std::string& path);
/// The same for bytes (a preset from resources), named `displayName` in errors.
SensorSpec parseSensorSpec(const QByteArray& bytes, const std::string& displayName);

/// The JSON text of a spec, every key written; reading it back gives the same spec.
QByteArray sensorSpecToJson(const SensorSpec& spec);
/// Writes it atomically.
void writeSensorSpec(const std::string& path, const SensorSpec& spec);

}  // namespace imucal::io
