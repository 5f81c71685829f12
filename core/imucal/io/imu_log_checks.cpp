#include "imucal/io/imu_log_checks.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "imucal/io/input_limits.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

constexpr double kGapFactor = 1.5;  ///< a step longer than this many median steps is a gap
constexpr std::size_t kMaxGapWarnings = 10;
constexpr double kSaturationFraction = 0.999;
constexpr double kUnitCheckSeconds = 1.0;

std::string shortest(double value) {
  std::string text;
  appendShortestNumber(text, value);
  return text;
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

LogWarnings::LogWarnings(const SensorSpec& spec, double sampleRate, std::string noun, std::string here)
    : noun_(std::move(noun)), here_(std::move(here)), step_(1.0 / sampleRate) {
  gyro_.range = spec.gyro.range;
  accel_.range = spec.accel.range;
}

void LogWarnings::add(const ImuSample& sample, int place) {
  if (samples_++ > 0) {
    const double dt = sample.t - previousTime_;
    if (dt > kGapFactor * step_) {
      const double samples = std::max(1.0, std::round(dt / step_) - 1.0);
      missing_ += samples;
      if (++gaps_ <= kMaxGapWarnings)
        listed_.push_back(placeOf(place) + ": gap of " + countOf(samples, "sample") + " (" +
                          formatted(dt - step_, 6) + " s)");
      else if (gaps_ == kMaxGapWarnings + 1)
        firstUnlisted_ = place;
    }
  }
  previousTime_ = sample.t;
  for (auto [sensor, saturation] : {std::pair{&sample.gyro, &gyro_}, std::pair{&sample.accel, &accel_}})
    if (saturation->range > 0.0 && sensor->cwiseAbs().maxCoeff() >= kSaturationFraction * saturation->range &&
        saturation->count++ == 0)
      saturation->first = place;
}

void LogWarnings::appendTo(std::vector<std::string>& warnings) const {
  warnings.insert(warnings.end(), listed_.begin(), listed_.end());
  if (gaps_ > kMaxGapWarnings)
    warnings.push_back(placeOf(firstUnlisted_) + ": " + countOf(double(gaps_ - kMaxGapWarnings), "more gap") +
                       " not listed, the first " + here_ + "; " + countOf(missing_, "sample") + " missing in all");
  const struct {
    const Saturation& saturation;
    const char* name;
    double unitToSi;
    const char* unit;
  } sensors[] = {{gyro_, "gyro", units::kDegPerSecond, "deg/s"}, {accel_, "accelerometer", units::kG, "g"}};
  for (const auto& s : sensors)
    if (s.saturation.count > 0)
      warnings.push_back(placeOf(s.saturation.first) + ": " + countOf(double(s.saturation.count), std::string(s.name) + " sample") +
                         " at or beyond 99.9 % of the range of " + formatted(s.saturation.range / s.unitToSi, 6) + " " +
                         s.unit + " (the first " + here_ + ")");
}

void warnGapsAndSaturation(ImuLog& log, const LogPlaces& places, const SensorSpec& spec) {
  LogWarnings warnings(spec, log.sampleRate, places.noun, places.here);
  for (std::size_t i = 0; i < log.samples.size(); ++i) warnings.add(log.samples[i], places.numbers[i]);
  warnings.appendTo(log.warnings);
}

}  // namespace imucal::io
