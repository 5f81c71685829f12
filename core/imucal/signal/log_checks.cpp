#include "imucal/signal/log_checks.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>


namespace imucal {

namespace {

/// Gravity turns by at least this for a stretch of the log to count.
constexpr double kFaceChange = 60.0 * units::kDeg;
/// A ratio of gyro to gravity turn within this factor of 57.3 (or of 1 / 57.3) is a
/// unit's mistake: a hand's turns come out within a few percent of 1 or, with turns
/// about the vertical as well (a 360 deg turn on a face), a few times more.
constexpr double kUnitRatioFactor = 3.0;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char text[400];
  std::snprintf(text, sizeof text, pattern, a, b, c, d);
  return text;
}

}  // namespace

std::optional<std::string> aliasedTurnWarning(const std::vector<ImuSample>& samples, double sampleRate) {
  if (samples.empty() || !(sampleRate > 0.0)) return std::nullopt;
  const double period = 1.0 / sampleRate;
  double largest = 0.0, firstTime = 0.0;
  std::size_t beyond = 0;
  for (const ImuSample& s : samples) {
    const double angle = s.gyro.norm() * period;
    if (angle > kMaxTurnPerSample && beyond++ == 0) firstTime = s.t - samples.front().t;
    largest = std::max(largest, angle);
  }
  if (beyond == 0) return std::nullopt;
  char text[400];
  std::snprintf(text, sizeof text,
                "the gyro turns up to %.1f deg between two samples (%zu samples beyond %.0f deg, the first at t = %.2f "
                "s): beyond that the filter may not follow a turn, and give a wrong result with a confident sigma "
                "(turns at 13 deg a sample put the gyro scale factors 36 to 41 sigma off); turn below %.0f deg/s, or "
                "record faster",
                largest / units::kDeg, beyond, kMaxTurnPerSample / units::kDeg, firstTime,
                kMaxTurnPerSample * sampleRate / units::kDeg);
  return std::string(text);
}

std::optional<std::string> sampleRateWarning(double logRate, const SensorSpec& spec) {
  if (!(logRate > 0.0) || !(spec.sampleRate > 0.0) || std::abs(logRate / spec.sampleRate - 1.0) <= 0.05)
    return std::nullopt;
  return format("the samples come at %.6g Hz, and the spec's sample_rate_hz says %.6g: the spec's noise and the "
                "still detection are for its rate; give the spec this log's rate",
                logRate, spec.sampleRate);
}

std::optional<std::string> gyroUnitWarning(const std::vector<ImuSample>& samples, double sampleRate) {
  const std::size_t block = static_cast<std::size_t>(std::max(1.0, std::round(sampleRate)));  // 1 s
  if (!(sampleRate > 0.0) || samples.size() < 3 * block) return std::nullopt;
  // The gyro at rest, per axis: its median over the log (mostly still poses), so that a
  // bias does not add up over long holds.
  Eigen::Vector3d rest;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    values.reserve(samples.size());
    for (const ImuSample& s : samples) values.push_back(s.gyro(axis));
    std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
    rest(axis) = values[values.size() / 2];
  }
  // Per second: the direction of gravity the accelerometers see, and how far the gyro turned.
  std::vector<Eigen::Vector3d> down;
  std::vector<double> turned;
  for (std::size_t first = 0; first + block <= samples.size(); first += block) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double angle = 0.0;
    for (std::size_t k = first; k < first + block; ++k) {
      sum += samples[k].accel;
      angle += (samples[k].gyro - rest).norm() / sampleRate;
    }
    down.push_back(sum.normalized());
    turned.push_back(angle);
  }
  // From each anchor second to the first where gravity has turned by kFaceChange: the
  // gyro's turn over gravity's (at least 1 for a right unit; more with turns about the
  // vertical).
  std::vector<double> ratios;
  double gyroTurn = 0.0;
  for (std::size_t anchor = 0, j = 1; j < down.size(); ++j) {
    gyroTurn += turned[j];
    const double gravityTurn = std::atan2(down[anchor].cross(down[j]).norm(), down[anchor].dot(down[j]));
    if (gravityTurn < kFaceChange) continue;
    ratios.push_back(gyroTurn / gravityTurn);
    anchor = j;
    gyroTurn = 0.0;
  }
  if (ratios.empty()) return std::nullopt;
  std::nth_element(ratios.begin(), ratios.begin() + long(ratios.size() / 2), ratios.end());
  const double ratio = ratios[ratios.size() / 2];
  const double degree = 1.0 / units::kDeg;  // 57.3
  const auto near = [](double value, double target) {
    return value > target / kUnitRatioFactor && value < target * kUnitRatioFactor;
  };
  if (near(ratio, 1.0 / degree))
    return format("the gyro turns %.3g times as far as gravity does (1/57.3 would be rad/s read as deg/s): are "
                  "the gyro columns in rad/s (gx_rad_s)?",
                  ratio);
  if (near(ratio, degree))
    return format("the gyro turns %.3g times as far as gravity does (57.3 would be deg/s read as rad/s): are the "
                  "gyro columns in deg/s (gx_deg_s)?",
                  ratio);
  return std::nullopt;
}

std::vector<std::string> logWarnings(const std::vector<ImuSample>& samples, const SensorSpec& spec, double sampleRate) {
  std::vector<std::string> warnings;
  for (const std::optional<std::string>& w : {sampleRateWarning(sampleRate, spec), aliasedTurnWarning(samples, sampleRate),
                                              gyroUnitWarning(samples, sampleRate)})
    if (w) warnings.push_back(*w);
  return warnings;
}

}  // namespace imucal
