#pragma once
// What a log's samples say about how it was recorded, before anyone calibrates with it
// (DESIGN.md section 11: unit mistakes are reported, not silently used). `imucal
// inspect` and `imucal calibrate` print these as warnings.

#include <optional>
#include <string>
#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal {

/// The most a turn may move between two samples. The filter integrates the gyro one
/// sample at a time, and the simulator's samples are the rate at each instant; beyond
/// this a short turn's ramps fall between samples, and the integrated angle (and so the
/// gyro scale factors) comes out wrong with a confident sigma (README, "Limits": 1000
/// deg/s at 100 Hz, 13 deg a sample at its peak, put Kgxx, Kgyy, Kgzz 36 to 41 sigma off;
/// at 400 Hz, 3.3 deg, the result is consistent). A plan beyond it is refused
/// (planningProblems, turnSamplingProblems), a log beyond it warned about.
inline constexpr double kMaxTurnPerSample = 5.0 * units::kDeg;

/// The warning when the gyro turns more than kMaxTurnPerSample between two samples of
/// `samples` at `sampleRate` (Hz); nothing otherwise.
std::optional<std::string> aliasedTurnWarning(const std::vector<ImuSample>& samples, double sampleRate);

/// The warning when the log's rate (Hz, as measured) is not the spec's sample_rate_hz.
std::optional<std::string> sampleRateWarning(double logRate, const SensorSpec& spec);

/// The warning when the gyro's turns come out about 57 times too small or too large
/// against the turns of gravity that the accelerometers see (over each stretch in which
/// gravity turns by 60 deg, the median): rad/s columns labelled deg/s, or the other way
/// round.
std::optional<std::string> gyroUnitWarning(const std::vector<ImuSample>& samples, double sampleRate);

/// Every warning above that applies, in that order.
std::vector<std::string> logWarnings(const std::vector<ImuSample>& samples, const SensorSpec& spec, double sampleRate);

}  // namespace imucal
