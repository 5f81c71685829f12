#pragma once
// Still detection with hysteresis (DESIGN.md section 5): over a short moving window the
// spread of every gyro and accelerometer axis and the mean rotation rate must stay
// below thresholds for `holdTime` before the unit counts as still, and must exceed
// higher thresholds before it counts as moving again. The workbench's guidance, the
// filter's start-up and the six-position calibration all use this one detector.

#include <cstddef>
#include <deque>
#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal {

/// The still detector's rate threshold is no lower than this (rad/s): a hand that sets a
/// unit down still creeps at a fraction of a degree per second.
inline constexpr double kMinStillRotationRate = 1.0 * units::kDeg;

struct StillDetectorConfig {
  double window = 0.5;              ///< moving window (s)
  double holdTime = 1.3;            ///< still this long before it counts (s), as PX4 does
  double gyroSpread = 0.0;          ///< max per-axis std of the rate in the window (rad/s)
  double accelSpread = 0.0;         ///< max per-axis std of the specific force (m/s^2)
  double rotationRate = 0.0;        ///< max |mean rate| in the window (rad/s)
  double hysteresis = 2.0;          ///< leaving still needs thresholds this many times higher

  /// Thresholds for a sensor: several times its white noise in the window, and no lower
  /// than what a hand resting on a table produces.
  static StillDetectorConfig forSpec(const SensorSpec& spec);
};

/// A still period found in a series: sample indices [first, last] and the means.
struct StillPeriod {
  std::size_t first = 0;
  std::size_t last = 0;
  double startTime = 0.0;
  double endTime = 0.0;
  Eigen::Vector3d meanGyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d meanAccel = Eigen::Vector3d::Zero();
};

class StillDetector {
 public:
  StillDetector(const StillDetectorConfig& config, double sampleRate);

  /// Adds a sample; returns whether the unit is still after it.
  bool push(const ImuSample& sample);
  bool isStill() const { return still_; }
  /// How long the current state (still or moving) has lasted (s).
  double timeInState() const { return lastTime_ - stateSince_; }
  /// The mean specific force of the moving window (m/s^2); zero before the first sample.
  Eigen::Vector3d meanAccel() const;
  /// How long the moving window spans (s).
  double windowDuration() const;

 private:
  bool windowBelow(double factor) const;
  /// The window's sums added up afresh, so that a spike that has left it leaves no
  /// rounding behind (a running sum of squares would keep 1e-16 of it).
  void resum();

  StillDetectorConfig config_;
  std::size_t windowSize_;
  std::deque<ImuSample> window_;
  Eigen::Vector3d sumGyro_ = Eigen::Vector3d::Zero(), sumGyroSq_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sumAccel_ = Eigen::Vector3d::Zero(), sumAccelSq_ = Eigen::Vector3d::Zero();
  bool still_ = false;
  std::size_t sinceResum_ = 0;  ///< samples added since the sums were added up afresh
  double quietSince_ = -1.0;  ///< when the window first met the still thresholds; < 0: not
  double stateSince_ = 0.0;
  double lastTime_ = 0.0;
};

/// All still periods of at least `minDuration` (s) in a series, with their means.
/// A period's start is where its hold time began (the unit was already still then).
std::vector<StillPeriod> findStillPeriods(const std::vector<ImuSample>& samples,
                                          const StillDetectorConfig& config, double sampleRate,
                                          double minDuration);

}  // namespace imucal
