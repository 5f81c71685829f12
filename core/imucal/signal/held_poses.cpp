#include "imucal/signal/held_poses.h"

#include <algorithm>
#include <cmath>

#include "imucal/filter/error_state_model.h"
#include "imucal/model/units.h"

namespace imucal {

StillDetectorConfig heldPoseDetector(const SensorSpec& spec) {
  StillDetectorConfig c = StillDetectorConfig::forSpec(spec);
  c.gyroSpread = std::max(c.gyroSpread, kHeldTremorDegS * units::kDeg);
  return c;
}

namespace {

/// The same detector for rates from which the bias is already taken.
StillDetectorConfig unbiasedDetector(const SensorSpec& spec) {
  SensorSpec unbiased = spec;
  unbiased.gyro.bias = 0.0;
  return heldPoseDetector(unbiased);
}

}  // namespace

HeldPose measureHeldPose(const std::vector<ImuSample>& samples, const SampleRange& range) {
  HeldPose p;
  p.samples = range;
  p.startTime = samples[range.first].t;
  p.endTime = samples[range.last].t;
  const double n = static_cast<double>(range.size());
  Eigen::Vector3d sumW = Eigen::Vector3d::Zero(), sumF = Eigen::Vector3d::Zero();
  for (std::size_t k = range.first; k <= range.last; ++k) {
    sumW += samples[k].gyro;
    sumF += samples[k].accel;
  }
  p.meanGyro = sumW / n;
  p.meanAccel = sumF / n;
  Eigen::Vector3d varW = Eigen::Vector3d::Zero(), varF = Eigen::Vector3d::Zero();
  for (std::size_t k = range.first; k <= range.last; ++k) {
    varW += (samples[k].gyro - p.meanGyro).cwiseAbs2();
    varF += (samples[k].accel - p.meanAccel).cwiseAbs2();
  }
  const double dof = std::max(1.0, n - 1.0);
  p.gyroNoise = (varW / dof).cwiseSqrt();
  p.accelNoise = (varF / dof).cwiseSqrt();
  return p;
}

PoseTilt measurePoseTilt(const std::vector<ImuSample>& samples, const HeldPose& pose) {
  const std::size_t first = pose.samples.first, last = pose.samples.last;
  const double n = static_cast<double>(last - first + 1);
  double meanT = 0.0;
  Eigen::Vector3d meanU = Eigen::Vector3d::Zero();
  for (std::size_t k = first; k <= last; ++k) {
    meanT += samples[k].t / n;
    meanU += samples[k].accel.normalized() / n;
  }
  double stt = 0.0;
  Eigen::Vector3d stu = Eigen::Vector3d::Zero();
  for (std::size_t k = first; k <= last; ++k) {
    const double dt = samples[k].t - meanT;
    stt += dt * dt;
    stu += dt * (samples[k].accel.normalized() - meanU);
  }
  PoseTilt tilt;
  if (!(stt > 0.0)) return tilt;
  tilt.slope = stu / stt;
  Eigen::Vector3d scatter = Eigen::Vector3d::Zero();  // per axis, about the line
  for (std::size_t k = first; k <= last; ++k)
    scatter += (samples[k].accel.normalized() - meanU - tilt.slope * (samples[k].t - meanT)).cwiseAbs2();
  tilt.noiseVariance = scatter / (std::max(1.0, n - 2.0) * stt);
  return tilt;
}

std::vector<HeldPose> findHeldPoses(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                    double minDuration, double margin) {
  std::vector<HeldPose> poses;
  if (samples.size() < 2) return poses;
  const double rate = static_cast<double>(samples.size() - 1) / (samples.back().t - samples.front().t);
  const auto trim = static_cast<std::size_t>(std::lround(margin * rate));
  const std::vector<StillPeriod> first = findStillPeriods(samples, heldPoseDetector(spec), rate, minDuration);
  if (first.empty()) return poses;
  std::vector<ImuSample> unbiased = samples;
  for (ImuSample& s : unbiased) s.gyro -= first.front().meanGyro;
  for (const StillPeriod& period : findStillPeriods(unbiased, unbiasedDetector(spec), rate, 0.0)) {
    if (period.last < period.first + 2 * trim) continue;
    const SampleRange inside{period.first + trim, period.last - trim};
    if (samples[inside.last].t - samples[inside.first].t < minDuration) continue;
    poses.push_back(measureHeldPose(samples, inside));
  }
  return poses;
}

HoldRateScatter turnSpanFromHolds(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                                  const SensorSpec& spec) {
  HoldRateScatter s;
  const double halfThreshold = 0.5 * turningRateThreshold(spec);
  s.span = halfThreshold;
  if (poses.empty()) return s;
  for (const HeldPose& pose : poses)
    for (std::size_t k = pose.samples.first; k <= pose.samples.last; ++k)
      s.largest = std::max(s.largest, (samples[k].gyro - pose.meanGyro).norm());
  s.span = std::clamp(2.0 * s.largest, 0.5 * kMinStillRotationRate, halfThreshold);  // the threshold is >= kMin
  return s;
}

}  // namespace imucal
