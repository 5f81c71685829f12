#include "imucal/io/bag_imu_samples.h"

#include <array>
#include <charconv>
#include <cmath>
#include <utility>

#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"

namespace imucal::io {

namespace {

/// "1700000000.000250000"
std::string stampText(std::int64_t ns) {
  const std::uint64_t magnitude = ns < 0 ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  std::array<char, 16> digits{};
  std::to_chars(digits.data(), digits.data() + digits.size(), 1000000000 + magnitude % 1000000000);
  return (ns < 0 ? "-" : "") + std::to_string(magnitude / 1000000000) + "." + std::string(digits.data() + 1, 9);
}

}  // namespace

BagImuSamples::BagImuSamples(std::string path, std::string topic, Decoder decode)
    : topic_(std::move(topic)), decode_(decode) {
  log_.file = std::move(path);
}

void BagImuSamples::requireSize(std::size_t size) const {
  if (size > limits::kBagMessageBytes)
    fail(nextPlace(), std::to_string(size) + " bytes, more than the limit of " + std::to_string(limits::kBagMessageBytes));
}

void BagImuSamples::add(const std::uint8_t* data, std::size_t size) {
  requireSize(size);
  RosImuMessage message;
  const std::string problem = decode_(data, data ? size : 0, message);
  if (!problem.empty()) fail(nextPlace(), problem);
  requireWithinLimits(message.angularVelocity, LogQuantity::Gyro, "angular_velocity");
  requireWithinLimits(message.linearAcceleration, LogQuantity::Accel, "linear_acceleration");
  if (log_.samples.empty()) firstStamp_ = message.stampNs;
  // An exact number of ns divided once: the same double as the stamp written in decimal seconds.
  const double t = static_cast<double>(message.stampNs - firstStamp_) / 1e9;
  if (!log_.samples.empty() && !(t > log_.samples.back().t)) {  // the previous place's text only where needed
    const std::string order = orderProblem(t, log_.samples.back().t, places_.of(log_.samples.size() - 1), false);
    if (!order.empty()) fail(nextPlace(), "header.stamp: " + order);
  }
  log_.samples.push_back({t, message.angularVelocity, message.linearAcceleration});
  places_.numbers.push_back(++number_);
}

ImuLog BagImuSamples::finish(const SensorSpec& spec, const std::string& bag, const std::string& type) {
  if (log_.samples.empty()) fail("topic", topic_ + " holds no messages");
  log_.comments.push_back(bag + ", topic " + topic_ + " (" + type + "), time from its header stamps, the first at " +
                          stampText(firstStamp_) + " s; covariances ignored");
  log_.sampleRate = rateFromSteps(log_.samples, spec.sampleRate);
  const std::string rate = rateProblem(log_.sampleRate);
  if (!rate.empty()) fail("header.stamp", rate);
  const std::string unit = accelUnitProblem(log_.samples, "m_s2", type);
  if (!unit.empty()) fail("linear_acceleration", unit);
  warnGapsAndSaturation(log_, places_, spec);
  return std::move(log_);
}

std::string BagImuSamples::nextPlace() const { return "message " + std::to_string(number_ + 1) + " of " + topic_; }

void BagImuSamples::fail(const std::string& field, const std::string& reason) const {
  throw InputError(log_.file, 0, field, reason);
}

/// Each value finite and within the limits of a log's values.
void BagImuSamples::requireWithinLimits(const Eigen::Vector3d& v, LogQuantity quantity, const std::string& field) const {
  const auto [limit, unit] = valueLimit(quantity);
  for (int i = 0; i < 3; ++i) {
    const std::string name = field + "." + "xyz"[i];
    if (!std::isfinite(v(i))) fail(nextPlace(), name + ": not a finite number");
    if (std::abs(v(i)) > limit) fail(nextPlace(), name + ": out of range: the value " + limits::between(-limit, limit, unit));
  }
}

}  // namespace imucal::io
