#pragma once
// The largest inputs the readers take (README, "Limits"). Past a limit a reader throws
// InputError with the file, the line, the field and the limit, before it holds more
// than the limit in memory.

#include <cstddef>
#include <string>
#include <string_view>

namespace imucal::io::limits {

/// "must lie between LOW and HIGH UNIT", the reason a reader gives past a limit.
std::string between(double low, double high, std::string_view unit);
/// Why a plan of `seconds` is refused (more than kPlanSeconds).
std::string planTooLong(double seconds);
/// Why a plan of `steps` turns is refused (more than kPlanSteps).
std::string tooManySteps(std::size_t steps);

/// Any line of a log (comment, header or row), in bytes without the line break.
inline constexpr std::size_t kLogLineBytes = 64 * 1024;
/// The comment lines of a log together, in bytes (without their `#`).
inline constexpr std::size_t kLogCommentBytes = 1024 * 1024;
/// Columns in a log's header.
inline constexpr std::size_t kLogColumns = 256;
/// A time value in a log, in s (after t_ms, t_us): 31,700 years either way.
inline constexpr double kLogTimeSeconds = 1e12;
/// Sample rate of a log (1 / the median time step), in Hz.
inline constexpr double kLogSampleRateHz = 1e5;
/// Sensor values in SI: rad/s (about 5.7 million deg/s) and m/s^2 (about 10,000 g).
inline constexpr double kGyroRadPerSecond = 1e5;
inline constexpr double kAccelMetrePerSecond2 = 1e5;

/// One message of a ROS 2 or ROS 1 bag, in bytes (an Imu message is about 300 and its frame_id).
inline constexpr std::size_t kBagMessageBytes = 64 * 1024;

/// A JSON file (spec, plan, result, truth, section list), in bytes.
inline constexpr std::size_t kJsonFileBytes = 64 * 1024 * 1024;

/// Plans, from a plan file or the spec's plan section.
inline constexpr double kPlanSeconds = 86400.0;  ///< still periods, turns and dwells in all
inline constexpr double kTurnAngleDeg = 3600.0;  ///< one turn
inline constexpr double kTurnRateMinDegS = 0.01;
inline constexpr double kTurnRateMaxDegS = 2000.0;
inline constexpr std::size_t kPlanSteps = 10000;

}  // namespace imucal::io::limits
