#pragma once
// The unit's attitude as measured now, for the operator's cube (DESIGN.md section 10):
// the gyro, compensated with the current estimate of the error terms, integrated by
// the strapdown attitude update (strapdown.h: coning, Earth rate), the unit taken to
// stay where it is (velocity and position are held at rest at the site). Whenever the
// caller says the unit is still, roll and pitch are pulled towards the attitude that
// makes the measured specific force point up; the heading is left alone (gravity says
// nothing about it).
//
// For the turn of the moment (beginTurn) it also measures the angle turned so far
// about the turn's body axis and the rate about it, both relative to the Earth (the
// Earth rate taken out), the rate smoothed by a first-order low-pass.
//
// Internal units SI (rad, rad/s, s). No Qt: the workbench feeds it samples.

#include <optional>

#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/model/error_model.h"
#include "imucal/model/imu_sample.h"
#include "imucal/signal/strapdown.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal {

class AttitudeTracker {
 public:
  struct Options {
    /// Levelling: the tilt error decays with this time constant while still (s). With
    /// a gyro bias b left in the samples the tilt then lags by about |b_horizontal| * tau.
    double levelTimeConstant = 0.5;
    /// The rate about the turn's axis is low-passed with this time constant (s).
    double rateTimeConstant = 0.5;
  };

  /// Starts at attitude q_nb at `site` (latitude and height: Earth rate, gravity).
  AttitudeTracker(const earth::Site& site, const Quaternion& q_nb) : AttitudeTracker(site, q_nb, Options{}) {}
  AttitudeTracker(const earth::Site& site, const Quaternion& q_nb, Options options);

  /// The error terms the samples are compensated with from the next sample on
  /// (error_model.h, SampleCompensation); none at first.
  void setCompensation(const ErrorTerms& terms);

  /// Adds a raw sample (times increasing). `still`: the unit is still now (the
  /// session's still detector says so); it is then levelled.
  void push(const ImuSample& raw, bool still);

  /// A turn about `turn.axis` starts now: the angle and rate count from the next sample.
  void beginTurn(const Turn& turn);
  /// No turn: turnedAngle() and turnRate() are 0 until the next beginTurn().
  void endTurn();

  /// q_nb after the last sample.
  const Quaternion& attitude() const { return nav_.state().q_nb; }
  /// The turn begun last, if any.
  const std::optional<Turn>& turn() const { return turn_; }
  /// The angle turned about the turn's signed body axis since beginTurn (rad; positive
  /// in the turn's sense).
  double turnedAngle() const { return turned_; }
  /// The low-passed rate about that axis (rad/s; positive in the turn's sense).
  double turnRate() const { return rate_; }

 private:
  /// The correction phi (strapdown.h, Strapdown::correct) that levels the attitude by
  /// the share dt / tau of its tilt error, from the specific force f_b of a still unit.
  Eigen::Vector3d levelling(const Eigen::Vector3d& f_b, double dt) const;
  /// The rate of the body relative to the Earth about the turn's axis (rad/s).
  double axisRate(const Eigen::Vector3d& gyro_b) const;

  earth::Site site_;
  Options options_;
  Strapdown nav_;
  SampleCompensation compensation_{ErrorTerms{}};
  std::optional<ImuSample> previous_;  ///< the last sample, raw
  std::optional<Turn> turn_;
  double turned_ = 0.0;
  double rate_ = 0.0;
};

}  // namespace imucal
