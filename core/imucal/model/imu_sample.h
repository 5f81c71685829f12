#pragma once
#include <cstddef>

#include <Eigen/Core>

namespace imucal {

/// One IMU sample at time t (s): angular rate w_ib^b (rad/s) and specific force f_ib^b
/// (m/s^2), instantaneous values at t.
struct ImuSample {
  double t = 0.0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
};

/// A gyro reading this close to its full scale `range` (rad/s; 0: none given) on some
/// axis is clipped: the true rate is beyond it by an unknown amount.
inline constexpr double kClippedFraction = 0.999;
inline bool gyroClipped(const Eigen::Vector3d& gyro, double range) {
  return range > 0.0 && gyro.cwiseAbs().maxCoeff() >= kClippedFraction * range;
}

/// Samples [first, last] of a log, both included.
struct SampleRange {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t size() const { return last - first + 1; }
};

}  // namespace imucal
