#pragma once
// The checks every reader of a log makes, whatever the file's form (DESIGN.md section
// 11): the rows of a CSV (imu_log_csv.h) and the messages of a bag (bag_imu_samples.h).
// Each sample has its place in the file, a line or a message number, which errors and
// warnings name ("line 12: gap of 3 samples", "message 12: gap of 3 samples").

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "imucal/io/imu_log_csv.h"

namespace imucal::io {

/// Where each sample of a log came from.
struct LogPlaces {
  std::string noun;          ///< "line" or "message"
  std::string here;          ///< "on this line" or "in this message", for "the first ..."
  std::vector<int> numbers;  ///< one per sample, 1-based

  /// "line 12"
  std::string of(std::size_t sample) const { return noun + " " + std::to_string(numbers[sample]); }
};

/// The largest magnitude a value may have in SI (a counter's as written), and its unit.
std::pair<double, std::string_view> valueLimit(LogQuantity quantity);

/// Why a time (s) or a counter's value cannot come after `previous`, the value at
/// `previousPlace`: it repeats it or goes backward. Empty where it comes after.
std::string orderProblem(double value, double previous, const std::string& previousPlace, bool counter);

/// 1 / the median time step of `samples`, `fallback` for a single sample.
double rateFromSteps(const std::vector<ImuSample>& samples, double fallback);
/// Why a rate from the time steps is beyond limits::kLogSampleRateHz; empty where it is not.
std::string rateProblem(double rate);

/// Why the accelerometer's norm over the first second contradicts its unit (`unit`:
/// "m_s2", "g" or "counts", which the raw scale turns into g): about 1 in m/s^2, about
/// 9.8 in g. `what` names the column or field in the reason. Empty where it does not.
std::string accelUnitProblem(const std::vector<ImuSample>& samples, std::string_view unit, const std::string& what);

/// Appends to `log.warnings` one per gap in time against `log.sampleRate` (the first
/// few, then one for the rest) and one per sensor for the samples at 99.9 % of the
/// spec's range.
void warnGapsAndSaturation(ImuLog& log, const LogPlaces& places, const SensorSpec& spec);

}  // namespace imucal::io
