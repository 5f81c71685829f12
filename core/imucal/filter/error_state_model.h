#pragma once
// The error model of the system-level calibration (DESIGN.md sections 4-5, paper
// eqs. 6-7): one implementation for the filter and the planner.
//
// States (DESIGN.md section 4): phi (0-2), dv (3-5), dp (6-8, ENU metres), then the
// sensor terms in the order of kTermNames (9-29; with the gyro's g-sensitivity also G,
// 30-38). The sensor terms are random constants, so F = [[Fnn, Fns], [0, 0]]: nine
// navigation states driven by themselves and by the sensor terms. Every function here
// keeps that block form; dense() builds the plain matrix for tests and for the
// reference implementations.
//
// The matrices always hold 39 states. A model without g-sensitivity (30 states) keeps
// the G rows and columns of P at zero, and the covariance functions take the number of
// terms (21 or 30) so that they work on the 30x30 corner alone, as fast as before.

#include <Eigen/Core>

#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal {

inline constexpr int kStateCount = 39;
inline constexpr int kNavStateCount = 9;
inline constexpr int kSensorStateCount = kTermCount;

/// Offsets in the state vector.
namespace states {
inline constexpr int kAttitude = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kPosition = 6;
inline constexpr int kSensor = 9;  ///< first of the 21 terms; term i is state 9 + i
}  // namespace states

using StateVector = Eigen::Matrix<double, kStateCount, 1>;
using StateMatrix = Eigen::Matrix<double, kStateCount, kStateCount>;
using NavMatrix = Eigen::Matrix<double, kNavStateCount, kNavStateCount>;
using CouplingMatrix = Eigen::Matrix<double, kNavStateCount, kSensorStateCount>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Where the model is linearised: attitude, the rate w_ib^b and specific force f^b the
/// sensor sees (compensated with the current estimate), and the site.
struct LinearizationPoint {
  Eigen::Matrix3d C_nb = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();  ///< rad/s
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();      ///< m/s^2
  double latitude = 0.0;                              ///< rad
  double height = 0.0;                                ///< m
  /// A carried unit while it turns: its horizontal specific force is the hand's
  /// acceleration, which F keeps (errorDynamics); otherwise it is noise and tilt.
  bool carriedTurn = false;
};

/// Continuous-time F in block form (DESIGN.md section 5, unit at rest).
struct ErrorDynamics {
  NavMatrix Fnn = NavMatrix::Zero();
  CouplingMatrix Fns = CouplingMatrix::Zero();
  StateMatrix dense() const;
};
ErrorDynamics errorDynamics(const LinearizationPoint& point);

/// d(dKa f)/d(dKa) for the six lower-triangular terms (DESIGN.md section 5):
/// [[fx,0,0,0,0,0],[0,fx,0,fy,0,0],[0,0,fx,0,fy,fz]].
Eigen::Matrix<double, 3, 6> accelMatrixJacobian(const Eigen::Vector3d& f_b);

/// d(M v)/dM for a full 3x3 M taken column by column (dKg w, G f): [vx I3, vy I3, vz I3].
Eigen::Matrix<double, 3, 9> fullMatrixJacobian(const Eigen::Vector3d& v);

/// Phi = I + F T + (F T)^2 / 2 = [[A, B], [0, I]]; B's columns beyond the first
/// `termCount` (21 or 30, the model's terms) stay zero.
struct Transition {
  using CouplingFactor = Eigen::Matrix<double, 6, kSensorStateCount>;
  NavMatrix A = NavMatrix::Identity();
  CouplingMatrix B = CouplingMatrix::Zero();
  /// B = E D: E = T (I + Fnn T / 2) on the attitude and velocity columns, D = Fns's
  /// attitude and velocity rows (its position rows are zero), for the kernels' products.
  Eigen::Matrix<double, kNavStateCount, 6> E = Eigen::Matrix<double, kNavStateCount, 6>::Zero();
  CouplingFactor D = CouplingFactor::Zero();
  StateMatrix dense() const;
};
Transition discretize(const ErrorDynamics& F, double T, int termCount = kTermCount);

/// Qk = (Phi G Q G' Phi' + G Q G') T / 2 with Q = diag(ARW^2 I3, VRW^2 I3) and
/// G = [-C_nb 0; 0 C_nb; 0]: only the navigation block is non-zero.
NavMatrix discreteProcessNoise(const Transition& Phi, const Eigen::Matrix3d& C_nb, double arw,
                               double vrw, double T);

/// P <- Phi P Phi' + Qk, using the block form (the sensor block does not change), on
/// the states of a model of `termCount` terms (21 or 30).
void propagateCovariance(StateMatrix& P, const Transition& Phi, const NavMatrix& Qk, int termCount);

/// A unit carried between poses (hand_motion.carry_m): when a turn starts, its position
/// is let go by `carry` on each axis (P_pp += carry^2 I), so that the still period
/// after it holds the position where the unit was put down, not where it was picked up.
void releasePosition(StateMatrix& P, double carry);

/// Measurement sigmas of the zero-velocity / zero-position-change update
/// (DESIGN.md section 5), multiplied by filter.turning_sigma_factor while turning.
struct ZeroMotionNoise {
  double velocity = 0.01;  ///< m/s
  double position = 0.01;  ///< m
};
ZeroMotionNoise zeroMotionNoise(const SensorSpec& spec, bool turning);

/// The unit counts as turning, for the noise inflation, while its rate relative to the
/// local level frame (Earth rate removed) is above this: the still detector's rate
/// threshold (rad/s).
double turningRateThreshold(const SensorSpec& spec);

/// The rate above which a turn goes on (rad/s; TurnDetector): filter.turn_span_rate_deg_s,
/// at most the threshold; where that is 0, half the threshold.
double turnSpanRate(const SensorSpec& spec);

/// The turn detector shared by the filter and the planner: a turn starts when the rate
/// rises above the threshold and ends when it falls below half of it (hysteresis;
/// TurnDetector spans a long turn further where it is told a lower span rate).
inline bool isTurning(double rate, bool wasTurning, double threshold) {
  return rate > (wasTurning ? 0.5 : 1.0) * threshold;
}

/// The Kalman update for z = [v; dp] = H x + noise, H = [0 I 0 0; 0 0 I 0], in the
/// Joseph form written out for this H (P - K H P - (K H P)' + K S K', then symmetric).
/// Returns the gain K (39x6, zero beyond the model's states); S is the innovation
/// covariance.
struct ZeroMotionGain {
  Eigen::Matrix<double, kStateCount, 6> K = Eigen::Matrix<double, kStateCount, 6>::Zero();
  Matrix6 S;
};
ZeroMotionGain updateCovariance(StateMatrix& P, const ZeroMotionNoise& noise, int termCount);
/// The innovation covariance of that update, S = H P H' + R, before it is made (the
/// filter's gate).
Matrix6 zeroMotionInnovationCovariance(const StateMatrix& P, const ZeroMotionNoise& noise);

/// Where a stretch of the log set aside ends (calibration_filter.h): the velocity and
/// position errors start anew, known to the zero-motion update's sigmas and correlated
/// with nothing (their rows and columns of P cleared), and the attitude is let go by
/// `attitude` (rad) on each axis (P += attitude^2 I).
void anchorNavigation(StateMatrix& P, double attitude, const ZeroMotionNoise& noise);

/// The tilt (phi_E, phi_N) that levelling from a mean specific force `f_b` leaves, per
/// sensor term: phi_E = -(C df)_N / g, phi_N = (C df)_E / g, with df = Ba + dKa f the
/// error of the compensated force (DESIGN.md section 5).
/// The sigma of a heading that can be anything: a uniform angle's, pi / sqrt(3) (rad).
inline const double kAnyHeadingSigma = 1.8137993642342178;
using TiltJacobian = Eigen::Matrix<double, 2, kSensorStateCount>;
TiltJacobian levellingTilt(double gravity, const Eigen::Matrix3d& C_nb, const Eigen::Vector3d& f_b);

/// Where the attitude is levelled again from a still's mean force (a stretch set aside
/// that left it off, calibration_filter.h): the tilt becomes L times the terms' errors
/// plus independent `tiltNoise` (rad^2 on each axis), correlated with nothing else; the
/// heading keeps its correlations and is let go by `headingLetGo` (rad), to at most
/// kAnyHeadingSigma (its row scaled down to it). P stays the covariance of a linear map
/// of the states before plus independent noise, so positive.
void relevelAttitude(StateMatrix& P, const TiltJacobian& L, double tiltNoise, double headingLetGo);

/// The zero-rotation update at a still (README "The zero-rotation update"; models with
/// G only): while the unit does not turn, the rate the strapdown integrates, less the
/// Earth rate it expects there, is the gyro's error, z = H x + n with
/// H = [C_bn [w_ie^n x], 0, 0 | I, 0, dKg w, 0, G f] (psi-angle phi, strapdown.h) and n
/// the interval's mean gyro noise, ARW^2 / T. That noise also turned the attitude over
/// the interval: its covariance with the process noise is
/// M = (1/T) int Phi(T, s) [-C_nb; 0; 0] ARW^2 ds = 0.5 (A + I) [-C_nb; 0; 0] ARW^2, and
/// the update is the one for correlated process and measurement noise,
/// K = (P H' + M) S^-1 with S = H P H' + H M + M' H' + R, P <- P - K S K'.
/// Without it, the trace of G only turns the heading, which nothing holds while the unit
/// is still, and a real session put it far from what its still poses show.
struct StillRateObservation {
  Eigen::Matrix<double, 3, kStateCount> H = Eigen::Matrix<double, 3, kStateCount>::Zero();
  Eigen::Matrix<double, kStateCount, 3> M = Eigen::Matrix<double, kStateCount, 3>::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
};
/// `holdRate`: the hand's rotation while it holds the unit (hand_motion.hold_rate_deg_s),
/// one unknown rate for the whole window, which adds holdRate^2 to R on each axis.
StillRateObservation stillRateObservation(const LinearizationPoint& point, const Transition& Phi, double arw,
                                          double T, double holdRate = 0.0);
/// M's navigation rows alone, 0.5 (A + I) [-C_nb; 0; 0] ARW^2 (what a window of
/// intervals adds up, still_rate_window.h).
Eigen::Matrix<double, kNavStateCount, 3> stillRateCrossCovariance(const Transition& Phi,
                                                                   const Eigen::Matrix3d& C_nb, double arw);
/// The update above on the states of a model of `termCount` terms; returns the gain
/// (39x3, zero beyond the model's states).
Eigen::Matrix<double, kStateCount, 3> updateStillRate(StateMatrix& P, const StillRateObservation& o,
                                                      int termCount);

/// The zero-rotation update uses only the core of each still period: samples no nearer
/// than this to one whose rate (Earth rate included) exceeds kStillCoreRate. A turn
/// starts and ends on slow tails that the turn detector does not see (README).
inline constexpr double kStillCoreMargin = 1.0;                          ///< s
inline constexpr double kStillCoreRate = units::kDeg;  ///< rad/s

/// Where the start heading comes from (DESIGN.md section 5): gyrocompassing from the
/// mean rate where the gyro bias spec is well below (a tenth of) the horizontal Earth
/// rate, otherwise the spec's site.heading_deg with filter.attitude_sigma_arcmin[2].
enum class HeadingSource { Spec, Gyrocompass };
HeadingSource headingSource(const SensorSpec& spec);

/// The same propagation and update written the straightforward way, with full matrices
/// of the model's states (P = Phi P Phi' + Q; P = (I - K H) P (I - K H)' + K R K'): the
/// reference the benchmarks compare with and the tests check the block forms against.
void propagateCovarianceDense(StateMatrix& P, const Transition& Phi, const NavMatrix& Qk, int termCount);
ZeroMotionGain updateCovarianceDense(StateMatrix& P, const ZeroMotionNoise& noise, int termCount);

/// Initial covariance (DESIGN.md section 5). The filter levels from the mean specific
/// force of the first still period, so its tilt error is what the sensor errors made of
/// that mean: phi_N = (C df)_E / g, phi_E = -(C df)_N / g with df = Ba + dKa f. P0
/// holds that correlation exactly, plus the spec's attitude sigma (E, N) for what
/// levelling leaves unexplained; phi_U has the spec's heading sigma or, when
/// gyrocompassing over `stillDuration`, what the gyro errors make of it:
/// phi_U = -(C dw)_E / (W cos L), dw = Bg + dKg w_ie + G f, plus the ARW averaged over the
/// still period; dv and dp start with the measurement sigmas; the sensor terms have the
/// prior `termSigma` (the spec's, termPriorSigma(), unless a coarse stage narrowed it;
/// 0 for G without g-sensitivity, which keeps those states at zero).
StateMatrix initialCovariance(const SensorSpec& spec, const Eigen::Matrix3d& C_nb,
                              const Eigen::Vector3d& f_b, double stillDuration, const TermVector& termSigma);

}  // namespace imucal
