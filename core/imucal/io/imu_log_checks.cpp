#include "imucal/io/imu_log_checks.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "imucal/io/input_limits.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

constexpr double kGapFactor = 1.5;  ///< a step longer than this many median steps is a gap
constexpr std::size_t kMaxGapWarnings = 10;
constexpr double kSaturationFraction = 0.999;
constexpr double kUnitCheckSeconds = 1.0;

std::string shortest(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

/// A value for people: `digits` significant digits (without the rounding noise of a
/// computed value), or with `fixed`, digits after the point.
std::string formatted(double value, int digits, bool fixed = false) {
  std::array<char, 32> buffer{};
  const auto format = fixed ? std::chars_format::fixed : std::chars_format::general;
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format, digits);
  return std::string(buffer.data(), result.ptr);
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// "1 sample", "3 samples", "1e+17 samples"
std::string countOf(double count, const std::string& noun) {
  return formatted(count, 15) + " " + noun + (count == 1.0 ? "" : "s");
}

void warnGaps(ImuLog& log, const LogPlaces& places) {
  const double step = 1.0 / log.sampleRate;
  std::size_t gaps = 0;
  double missing = 0.0;  // a count that may exceed every integer type
  std::string firstUnlisted;
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    const double dt = log.samples[i].t - log.samples[i - 1].t;
    if (dt <= kGapFactor * step) continue;
    const double samples = std::max(1.0, std::round(dt / step) - 1.0);
    missing += samples;
    if (++gaps <= kMaxGapWarnings)
      log.warnings.push_back(places.of(i) + ": gap of " + countOf(samples, "sample") + " (" +
                             formatted(dt - step, 6) + " s)");
    else if (gaps == kMaxGapWarnings + 1)
      firstUnlisted = places.of(i);
  }
  if (gaps > kMaxGapWarnings)
    log.warnings.push_back(firstUnlisted + ": " + countOf(double(gaps - kMaxGapWarnings), "more gap") +
                           " not listed, the first " + places.here + "; " + countOf(missing, "sample") + " missing in all");
}

/// One warning per sensor for the samples at its range (spec range 0: unknown).
void warnSaturation(ImuLog& log, const LogPlaces& places, Eigen::Vector3d ImuSample::*sensor, double range,
                    const std::string& name, double unitToSi, const std::string& unit) {
  if (range <= 0.0) return;
  std::size_t count = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    if ((log.samples[i].*sensor).cwiseAbs().maxCoeff() < kSaturationFraction * range) continue;
    if (count++ == 0) first = i;
  }
  if (count > 0)
    log.warnings.push_back(places.of(first) + ": " + countOf(double(count), name + " sample") +
                           " at or beyond 99.9 % of the range of " + formatted(range / unitToSi, 6) + " " + unit +
                           " (the first " + places.here + ")");
}

}  // namespace

std::pair<double, std::string_view> valueLimit(LogQuantity quantity) {
  switch (quantity) {
    case LogQuantity::Gyro: return {limits::kGyroRadPerSecond, "rad/s"};
    case LogQuantity::Accel: return {limits::kAccelMetrePerSecond2, "m/s^2"};
    case LogQuantity::Counter: return {limits::kLogTimeSeconds, "samples"};
    default: return {limits::kLogTimeSeconds, "s"};
  }
}

std::string orderProblem(double value, double previous, const std::string& previousPlace, bool counter) {
  if (value > previous) return {};
  const std::string what = counter ? "sample counter" : "timestamp";
  const std::string unit = counter ? "" : " s";
  if (value == previous) return "repeated " + what + ": " + shortest(value) + unit + " as on " + previousPlace;
  return what + " goes backward: " + shortest(value) + unit + " after " + shortest(previous) + unit + " on " +
         previousPlace;
}

double rateFromSteps(const std::vector<ImuSample>& samples, double fallback) {
  if (samples.size() < 2) return fallback;
  std::vector<double> steps;
  steps.reserve(samples.size() - 1);
  for (std::size_t i = 1; i < samples.size(); ++i) steps.push_back(samples[i].t - samples[i - 1].t);
  return 1.0 / median(std::move(steps));
}

std::string rateProblem(double rate) {
  if (rate <= limits::kLogSampleRateHz) return {};
  return "the median time step is " + formatted(1.0 / rate, 6) + " s: a sample rate above the limit of " +
         formatted(limits::kLogSampleRateHz, 6) + " Hz";
}

std::string accelUnitProblem(const std::vector<ImuSample>& samples, std::string_view unit, const std::string& what) {
  const bool counts = unit == "counts";
  const double toUnit = unit == "m_s2" ? 1.0 : units::kG;
  std::vector<double> norms;
  for (const ImuSample& s : samples) {
    if (s.t - samples.front().t >= kUnitCheckSeconds && !norms.empty()) break;
    norms.push_back(s.accel.norm() / toUnit);
  }
  const double norm = median(std::move(norms));
  const std::string about = "accelerometer norm is about " + formatted(norm, 1, true);
  const bool looksLikeMs2 = unit != "m_s2" && norm >= 5.0 && norm <= 20.0;
  const bool looksLikeG = unit == "m_s2" && norm >= 0.5 && norm <= 2.0;
  if (counts && looksLikeMs2)
    return about + " g with raw.accel_mg_per_count: the scale gives m/s^2 where it should give g";
  if (looksLikeG) return about + ": " + what + " says m/s^2 but the values look like g";
  if (looksLikeMs2) return about + ": " + what + " says g but the values look like m/s^2";
  return {};
}

void warnGapsAndSaturation(ImuLog& log, const LogPlaces& places, const SensorSpec& spec) {
  warnGaps(log, places);
  warnSaturation(log, places, &ImuSample::gyro, spec.gyro.range, "gyro", units::kDegPerSecond, "deg/s");
  warnSaturation(log, places, &ImuSample::accel, spec.accel.range, "accelerometer", units::kG, "g");
}

}  // namespace imucal::io
