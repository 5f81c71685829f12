#pragma once
// The filter's zero-rotation update over a window of its update intervals
// (error_state_model.h). One update per interval would be exact for the continuous
// model, but the strapdown integrates each pair of samples by the trapezoid rule, so
// at one sample per interval every interval's noise is shared with the next, and
// taking them as independent made the terms of a carried unit 1.5 times their sigma
// (NEES 44 for 30 terms). Over kStillRateWindow the shared part is a few percent. The
// window keeps what the update needs as the filter goes: the angle the strapdown
// integrated and the Earth rate it expected, the mean linearization point, and the
// covariance of the states with the window's integrated gyro noise, carried through
// each propagation (C <- Phi C, plus the interval's own share) and each zero-motion
// update (C <- (I - K H) C), so that the one update at the window's end is the exact
// one for noise correlated with the process.
//
// A hand that holds the unit turns it at a rate of its own (hand_motion.hold_rate_deg_s),
// one unknown for the whole hold: windows of kStillRateWindow would each count it
// afresh, so with a hold rate the window is the whole core, and its update adds the
// hold rate's variance once.

#include "imucal/filter/error_state_model.h"

namespace imucal {

inline constexpr double kStillRateWindow = 0.1;  ///< s, the covariance analysis's step

class StillRateWindow {
 public:
  bool open() const { return time_ > 0.0; }
  double time() const { return time_; }  ///< s, of the intervals added so far
  /// Whether the window is complete: kStillRateWindow long, or never with a hold rate
  /// (it closes with the core).
  bool full(double holdRate) const { return holdRate == 0.0 && time_ >= kStillRateWindow - 1e-9; }

  /// An interval of the core after the filter propagated it by Phi: `angle` the rate the
  /// strapdown integrated over it less the Earth rate it expected (rad), `point` its
  /// linearization point, T its length.
  void add(const Transition& Phi, const LinearizationPoint& point, const Eigen::Vector3d& angle, double arw,
           double T);
  /// After a zero-motion update of gain K (rows of the velocity and position states).
  void afterZeroMotionUpdate(const Eigen::Matrix<double, kStateCount, 6>& K);
  /// The update's observation and its z, for the window so far.
  StillRateObservation observation(double arw, double holdRate) const;
  Eigen::Vector3d z() const { return angle_ / time_; }
  void reset() { *this = StillRateWindow(); }

 private:
  double time_ = 0.0;
  Eigen::Vector3d angle_ = Eigen::Vector3d::Zero();
  LinearizationPoint sum_;  ///< of each interval's point times its length
  Eigen::Matrix<double, kStateCount, 3> cross_ = Eigen::Matrix<double, kStateCount, 3>::Zero();  ///< cov(x, int n)
};

}  // namespace imucal
