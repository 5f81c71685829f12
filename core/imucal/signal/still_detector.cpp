#include "imucal/signal/still_detector.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/units.h"

namespace imucal {

StillDetectorConfig StillDetectorConfig::forSpec(const SensorSpec& spec) {
  StillDetectorConfig c;
  // White noise per sample is ARW sqrt(fs); five times that, but not below the tremor
  // of a unit resting on a bench (0.2 deg/s, 0.02 m/s^2) nor the output resolution.
  const double perSampleGyro = spec.gyro.arw * std::sqrt(spec.sampleRate);
  const double perSampleAccel = spec.accel.vrw * std::sqrt(spec.sampleRate);
  c.gyroSpread = std::max({5.0 * perSampleGyro, 0.2 * units::kDeg, 2.0 * spec.gyro.quantization});
  c.accelSpread = std::max({5.0 * perSampleAccel, 0.02, 2.0 * spec.accel.quantization});
  // The mean rate must stay below a slow hand turn, with room for a MEMS bias.
  c.rotationRate = std::max(kMinStillRotationRate, 5.0 * spec.gyro.bias);
  return c;
}

StillDetector::StillDetector(const StillDetectorConfig& config, double sampleRate)
    : config_(config),
      windowSize_(std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(config.window * sampleRate)))) {}

bool StillDetector::windowBelow(double factor) const {
  const double n = static_cast<double>(window_.size());
  const Eigen::Vector3d meanGyro = sumGyro_ / n, meanAccel = sumAccel_ / n;
  const Eigen::Vector3d varGyro = (sumGyroSq_ / n - meanGyro.cwiseAbs2()).cwiseMax(0.0);
  const Eigen::Vector3d varAccel = (sumAccelSq_ / n - meanAccel.cwiseAbs2()).cwiseMax(0.0);
  const double gyroLimit = factor * config_.gyroSpread, accelLimit = factor * config_.accelSpread;
  return varGyro.maxCoeff() < gyroLimit * gyroLimit && varAccel.maxCoeff() < accelLimit * accelLimit &&
         meanGyro.norm() < factor * config_.rotationRate;
}

Eigen::Vector3d StillDetector::meanAccel() const {
  return window_.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(sumAccel_ / static_cast<double>(window_.size()));
}

double StillDetector::windowDuration() const { return window_.empty() ? 0.0 : window_.back().t - window_.front().t; }

void StillDetector::resum() {
  sumGyro_.setZero();
  sumGyroSq_.setZero();
  sumAccel_.setZero();
  sumAccelSq_.setZero();
  for (const ImuSample& s : window_) {
    sumGyro_ += s.gyro;
    sumGyroSq_ += s.gyro.cwiseAbs2();
    sumAccel_ += s.accel;
    sumAccelSq_ += s.accel.cwiseAbs2();
  }
  sinceResum_ = 0;
}

bool StillDetector::push(const ImuSample& s) {
  window_.push_back(s);
  sumGyro_ += s.gyro;
  sumGyroSq_ += s.gyro.cwiseAbs2();
  sumAccel_ += s.accel;
  sumAccelSq_ += s.accel.cwiseAbs2();
  if (window_.size() > windowSize_) {
    const ImuSample& old = window_.front();
    sumGyro_ -= old.gyro;
    sumGyroSq_ -= old.gyro.cwiseAbs2();
    sumAccel_ -= old.accel;
    sumAccelSq_ -= old.accel.cwiseAbs2();
    window_.pop_front();
    if (++sinceResum_ >= windowSize_) resum();
  }
  if (window_.size() == 1) stateSince_ = s.t;
  lastTime_ = s.t;
  if (window_.size() < windowSize_) return still_;

  if (still_) {
    if (!windowBelow(config_.hysteresis)) {
      still_ = false;
      quietSince_ = -1.0;
      stateSince_ = s.t;
    }
  } else if (windowBelow(1.0)) {
    if (quietSince_ < 0.0) quietSince_ = window_.front().t;
    if (s.t - quietSince_ >= config_.holdTime) {
      still_ = true;
      stateSince_ = quietSince_;
    }
  } else {
    quietSince_ = -1.0;
  }
  return still_;
}

std::vector<StillPeriod> findStillPeriods(const std::vector<ImuSample>& samples,
                                          const StillDetectorConfig& config, double sampleRate,
                                          double minDuration) {
  std::vector<StillPeriod> periods;
  StillDetector detector(config, sampleRate);
  bool inPeriod = false;
  StillPeriod current;
  const auto close = [&](std::size_t last) {
    current.last = last;
    current.endTime = samples[last].t;
    if (current.endTime - current.startTime < minDuration) return;
    Eigen::Vector3d g = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
    for (std::size_t k = current.first; k <= current.last; ++k) {
      g += samples[k].gyro;
      f += samples[k].accel;
    }
    const double n = static_cast<double>(current.last - current.first + 1);
    current.meanGyro = g / n;
    current.meanAccel = f / n;
    periods.push_back(current);
  };
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const bool still = detector.push(samples[k]);
    if (still && !inPeriod) {
      inPeriod = true;
      current = StillPeriod{};
      const double start = samples[k].t - detector.timeInState();
      current.first = static_cast<std::size_t>(
          std::lower_bound(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), start,
                           [](const ImuSample& s, double t) { return s.t < t; }) -
          samples.begin());
      current.startTime = samples[current.first].t;
    } else if (!still && inPeriod) {
      inPeriod = false;
      // The window that noticed the motion still held it for window samples.
      const std::size_t back = std::min(k, static_cast<std::size_t>(std::lround(config.window * sampleRate)));
      close(std::max(current.first, k - back));
    }
  }
  if (inPeriod && !samples.empty()) close(samples.size() - 1);
  return periods;
}

}  // namespace imucal
