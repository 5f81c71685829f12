#pragma once
// The IMU log CSV (DESIGN.md section 9).
//
//   # optional comment lines
//   t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g
//   0.00,0.01,...
//
// Time: `t_s`, `t_ms` or `t_us`, or a sample counter `sample` with the spec's rate.
// Gyro columns gx gy gz with unit rad_s | deg_s | counts; accelerometer ax ay az with
// m_s2 | g | counts. `counts` use the spec's raw scale and offset per axis. Other
// software's column names are mapped to these by the spec's "log.columns". Columns
// that are none of these are ignored (and listed in the warnings).

#include <string>
#include <vector>

#include "imucal/imu_sample.h"
#include "imucal/sensor_spec.h"

namespace imucal::io {

/// Units a log is written in.
struct LogUnits {
  bool gyroDegPerSecond = false;  ///< false: rad_s
  bool accelG = false;            ///< false: m_s2
};

struct ImuLog {
  std::string file;                   ///< where it was read from
  /// The units of its x columns (deg_s and g for counts, the raw scale's units).
  LogUnits units;
  std::vector<std::string> comments;  ///< the `#` lines, without the `#` and one space
  std::vector<ImuSample> samples;     ///< SI, t from the first sample (s) or as written
  std::vector<std::string> warnings;  ///< gaps, saturation, ignored columns; "line N: ..."
  double sampleRate = 0.0;            ///< Hz: the spec's for counters, else 1 / median dt
};

/// Reads and validates a log. Throws InputError naming file, line, column and reason
/// for: a missing column, an unknown unit, NaN or infinite values, text in a number,
/// a line with the wrong number of fields, a truncated last line, backward or repeated
/// timestamps, an empty file, a header without samples, counts without the spec's raw
/// scale, and an accelerometer unit that the gravity norm contradicts (about 1 in a
/// column declared m_s2, about 9.8 in one declared g).
/// Reports (does not reject) gaps, saturated samples and ignored columns as warnings.
ImuLog readImuLog(const std::string& path, const SensorSpec& spec);

/// Writes samples (SI) with a `t_s` column, each value in the shortest form that
/// reads back to the same double; comment lines first. Atomic (temporary + rename).
void writeImuLog(const std::string& path, const std::vector<ImuSample>& samples,
                 const std::vector<std::string>& comments, LogUnits units = {});

}  // namespace imucal::io
