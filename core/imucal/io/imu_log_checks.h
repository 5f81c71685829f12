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

/// The warnings of a log's samples, fed one at a time in order (a reader that streams
/// them): one per gap in time against `sampleRate` (the first few, then one for the
/// rest) and one per sensor for the samples at 99.9 % of the spec's range.
class LogWarnings {
 public:
  /// `noun` and `here` as LogPlaces has them.
  LogWarnings(const SensorSpec& spec, double sampleRate, std::string noun, std::string here);
  /// The next sample (t in s) and its place (a line or message number).
  void add(const ImuSample& sample, int place);
  /// Appends the warnings: the gaps, then the saturated samples of the gyro and the
  /// accelerometer.
  void appendTo(std::vector<std::string>& warnings) const;

 private:
  struct Saturation {
    double range = 0.0;  ///< SI; 0: unknown
    std::size_t count = 0;
    int first = 0;  ///< the place of the first
  };

  std::string placeOf(int number) const { return noun_ + " " + std::to_string(number); }

  std::string noun_, here_;
  double step_;
  std::size_t samples_ = 0;
  double previousTime_ = 0.0;
  std::size_t gaps_ = 0;
  double missing_ = 0.0;  ///< samples in all: a count that may exceed every integer type
  std::vector<std::string> listed_;
  int firstUnlisted_ = 0;
  Saturation gyro_, accel_;
};

/// Appends to `log.warnings` those of LogWarnings for all of its samples, against
/// `log.sampleRate`.
void warnGapsAndSaturation(ImuLog& log, const LogPlaces& places, const SensorSpec& spec);

}  // namespace imucal::io
