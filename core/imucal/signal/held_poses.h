#pragma once
// The still poses of a log as the coarse stage (multi_position.h) needs them: periods
// where the specific force is steady, the unit set down or held in a hand. A held unit
// shakes by a few deg/s; that does not change the gravity norm and the coarse stage
// follows it with the gyro, so the rate may scatter more here than the still
// detector's default allows (StillDetectorConfig::forSpec); the specific force must be
// as steady as there.
//
// The mean rate of a raw MEMS gyro holds a bias of degrees per second, which the
// default detector allows for (five times the spec's bias): a slow turn would pass for
// still. So the poses are found twice: first with that allowance, then on the rates less
// the mean of the first still period found, with the detector's floor of 1 deg/s.

#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/signal/still_detector.h"

namespace imucal {

struct HeldPose {
  SampleRange samples;
  double startTime = 0.0, endTime = 0.0;
  Eigen::Vector3d meanGyro = Eigen::Vector3d::Zero();    ///< raw (rad/s)
  Eigen::Vector3d meanAccel = Eigen::Vector3d::Zero();   ///< raw (m/s^2)
  Eigen::Vector3d gyroNoise = Eigen::Vector3d::Zero();   ///< per-sample std (rad/s)
  Eigen::Vector3d accelNoise = Eigen::Vector3d::Zero();  ///< per-sample std (m/s^2)
  double duration() const { return endTime - startTime; }
};

/// The detector of held poses: forSpec's, with the rate's scatter allowed up to a
/// hand's tremor (kHeldTremor).
inline constexpr double kHeldTremorDegS = 3.0;
StillDetectorConfig heldPoseDetector(const SensorSpec& spec);

/// The held poses of a series in time order, each trimmed by `margin` (s) at both ends
/// and kept when at least `minDuration` (s) is left (the means are of the raw samples).
std::vector<HeldPose> findHeldPoses(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                    double minDuration, double margin);

/// Means and per-sample scatter of samples [first, last].
HeldPose measureHeldPose(const std::vector<ImuSample>& samples, const SampleRange& range);

/// How a held pose turns while it is held: the slope in time of the direction of its raw
/// specific force (1/s, across that direction; the hand's rotation about the horizontal
/// axes, du/dt = u x w), and the variance of each body-axis component of the slope from
/// the samples' scatter about that line.
struct PoseTilt {
  Eigen::Vector3d slope = Eigen::Vector3d::Zero();
  Eigen::Vector3d noiseVariance = Eigen::Vector3d::Zero();
};
PoseTilt measurePoseTilt(const std::vector<ImuSample>& samples, const HeldPose& pose);

/// A turn's span rate (filter.turn_span_rate_deg_s, TurnDetector) sized from the held
/// poses. The turning threshold, the still detector's rate, allows for a raw MEMS bias
/// (five times the spec's); the filter sees rates with the bias taken off, and where a
/// turn began at that threshold and ended at half of it, the slow ends of every turn
/// took zero-velocity updates while the unit still moved. So a turn spans the samples
/// about it above twice the largest rate of a held pose's sample about its pose's mean,
/// which no sample of a hold reaches: a hold's shake does not join a turn. No lower than
/// half kMinStillRotationRate and no higher than half the threshold (where it was); half
/// the threshold where there is no held pose.
struct HoldRateScatter {
  double largest = 0.0;  ///< the largest |w - pose mean| of a held pose's sample (rad/s)
  double span = 0.0;     ///< the span rate it gives (rad/s)
};
HoldRateScatter turnSpanFromHolds(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                                  const SensorSpec& spec);

}  // namespace imucal
