#pragma once
// The attitude along an animated turn, as a function of the time since it started: a
// rotation about a body axis fixed in the body, q_nb(t) = q_start * q(axis, angle * R(t)),
// with R the rate profile of a planned turn (trajectory.h: raised-cosine ramps, so the
// cube starts and stops smoothly). No clock: the cube view drives it, tests call it.

#include "imucal/model/attitude.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal::widgets {

class TurnAnimation {
 public:
  TurnAnimation() = default;
  /// A turn by `angle` (rad) about the signed body axis, lasting `duration` (s, > 0).
  TurnAnimation(const Quaternion& start, const SignedAxis& axis, double angle, double duration);

  const Quaternion& start() const { return start_; }
  /// The attitude after the whole turn.
  const Quaternion& target() const { return target_; }
  double duration() const { return duration_; }

  /// The attitude `elapsed` s after the start: start() before 0, exactly target() from
  /// duration() on (a copy, not the end of a sum of increments).
  Quaternion attitudeAt(double elapsed) const;
  bool finishedAt(double elapsed) const { return elapsed >= duration_; }

 private:
  Quaternion start_ = Quaternion::Identity();
  Quaternion target_ = Quaternion::Identity();
  Eigen::Vector3d axis_b_ = Eigen::Vector3d::UnitZ();
  double angle_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace imucal::widgets
