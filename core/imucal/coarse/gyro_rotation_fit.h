#pragma once
// The gyro part of the coarse stage (multi_position.h): bias Bg, the full dKg and,
// where the spec has it, the g-sensitivity G from the still poses and the motions
// between them (Tedaldi, Pretto and Menegatti, ICRA 2014, as in imu_tk), needing no
// heading:
//
//  * each pose's mean rate is Bg + (I + dKg) w_ie^b + G f, of which only the vertical
//    part of the Earth rate, Omega sin(L) u (u up, from the calibrated accelerometers),
//    is known; the horizontal part needs the heading: the fit leaves it in the
//    residuals (the variance factor sees it) and the bias sigmas hold its spread over an
//    unknown heading. G f differs from face to face where Bg does not: that is what
//    separates them;
//  * the gyro, compensated with the terms, integrated from the last sample of one pose
//    to the first of the next, must turn the gravity direction of the first into that of
//    the second: u_B = R' u_A, R = prod_k exp([phi_k x]), phi_k = dt (I + dKg)^-1 (w~ - Bg
//    - G f) (rates and f at mid-interval). Residual u_B - R' u_A: three numbers, two of them
//    independent (the one along u_B is second order), with no false zero at 180 deg.
//
// Levenberg-Marquardt on the 12 terms (21 with G) with the analytic Jacobian
// d(R' u_A) = [v x] R' sum_k C_k Jr(phi_k) d phi_k (C_k = R_1 ... R_k, Jr the right
// Jacobian of exp), the spec's prior on each term, sigma from the normal matrix scaled
// by the variance factor. Between integrations of the samples it works on the turns
// linearized where they were last integrated (MotionTurn), integrating again from each
// solution until it stays: the integrated turns' solution at a few integrations. Each
// pose's gravity direction at an end is the mean of the samples near that end (4 s at
// most: the gyro also turns with the Earth) turned to it with the gyro, so that a hand's
// shake does not blur it; directions and fit are repeated until the fit stops moving,
// from the bias of the longest pose.

#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/signal/held_poses.h"
#include "imucal/model/sensor_spec.h"

namespace imucal {

inline constexpr int kGyroTermCount = 21;  ///< Bg (3), dKg (9), G (9), both column-major
/// The terms the fit solves for: without G in the spec its nine stay at 0.
int fittedGyroTermCount(const SensorSpec& spec);
using GyroTermVector = Eigen::Matrix<double, kGyroTermCount, 1>;
using GyroTermMatrix = Eigen::Matrix<double, kGyroTermCount, kGyroTermCount>;

/// From pose `from` to pose `from + 1`: samples from the last of one to the first of the
/// next.
struct PoseMotion {
  std::size_t from = 0;
  SampleRange samples;
};

/// How one motion fits, for sizing the turn closure (model_options.h): its residual
/// u_B - R' u_A (unit vectors), the variance per axis its noise and the horizontal Earth
/// rate give it, the specific force beyond gravity it holds (int e dt, turn_closure.h,
/// m/s), and its leverage: the trace over its rows of the fit's hat matrix, the share of
/// its residual that the fitted terms took.
struct MotionMisfit {
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  double noiseVariance = 0.0;
  double excessForce = 0.0;
  double leverage = 0.0;
};

struct GyroRotationFit {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();  ///< dKg
  Eigen::Matrix3d gSensitivity = Eigen::Matrix3d::Zero();  ///< G (rad/s per m/s^2)
  GyroTermMatrix covariance = GyroTermMatrix::Zero();
  double directionRms = 0.0;    ///< RMS angle between measured and turned gravity (rad)
  double varianceFactor = 1.0;  ///< chi^2 per degree of freedom (the sigmas hold max(1, it))
  int motions = 0;
  std::vector<MotionMisfit> misfits;  ///< per motion, in the order given

  /// Prior sigma over fit sigma per term.
  GyroTermVector determination(const SensorSpec& spec) const;
};

/// The prior 1-sigma of the gyro terms; G's is 0 where the spec has none.
GyroTermVector gyroPrior(const SensorSpec& spec);

/// The gyro and accelerometer terms the coarse stage works with, as it compensates.
struct PoseCompensation {
  GyroTermVector gyro = GyroTermVector::Zero();
  Eigen::Vector3d accelBias = Eigen::Vector3d::Zero();
  Eigen::Matrix3d accelMatrix = Eigen::Matrix3d::Zero();
  /// The accelerometer terms' covariance (Ba, dKa as in accel_pose_fit.h): their error
  /// turns each pose's gravity direction, which a motion's residual holds too.
  Eigen::Matrix<double, 9, 9> accelCovariance = Eigen::Matrix<double, 9, 9>::Zero();
};

/// v = R' u, R the rotation the compensated gyro integrates over `range` (body at its
/// last sample relative to body at its first), and dv / d(gyro terms) when `jacobian`
/// is not null. The accelerometer terms compensate the f that G multiplies.
Eigen::Vector3d turnThroughMotion(const std::vector<ImuSample>& samples, const SampleRange& range,
                                  const PoseCompensation& terms, const Eigen::Vector3d& u,
                                  Eigen::Matrix<double, 3, kGyroTermCount>* jacobian = nullptr);

/// A motion's turn R (as turnThroughMotion) at terms x0 and, when integrated with it,
/// its Jacobian as a rotation of the start: R(x0 + dx) = exp([S dx x]) R(x0) to first
/// order, S = sum_k C_k Jr(phi_k) d phi_k / dx. The fit works on it between integrations
/// (fitGyroRotations).
struct MotionTurn {
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, kGyroTermCount> S = Eigen::Matrix<double, 3, kGyroTermCount>::Zero();

  /// v = R' u with R = exp([S dx x]) C, and dv / d(dx) when `jacobian` is not null.
  Eigen::Vector3d turnAt(const GyroTermVector& dx, const Eigen::Vector3d& u,
                         Eigen::Matrix<double, 3, kGyroTermCount>* jacobian = nullptr) const;
};
MotionTurn integrateMotionTurn(const std::vector<ImuSample>& samples, const SampleRange& range,
                               const PoseCompensation& terms, bool withJacobian);

/// A pose's gravity direction (unit, up) at its first and at its last sample.
struct PoseGravity {
  Eigen::Vector3d first = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d last = Eigen::Vector3d::UnitZ();
};
PoseGravity poseGravity(const std::vector<ImuSample>& samples, const HeldPose& pose, const PoseCompensation& terms);

/// The gyro terms of `terms` in the fit's order (Bg, dKg, G).
GyroTermVector gyroTermsOf(const ErrorTerms& terms);

/// Fits Bg and dKg; `accel` holds the accelerometer terms (its gyro part is ignored).
/// The fit starts from `start` where given (terms near the solution, such as a filter
/// pass's, spare it most of its iterations), else from the bias of the longest pose.
GyroRotationFit fitGyroRotations(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                                 const std::vector<PoseMotion>& motions, const PoseCompensation& accel,
                                 const SensorSpec& spec, const GyroTermVector* start = nullptr);

}  // namespace imucal
