#include "imucal/widgets/turn_animation.h"

#include "imucal/sim/trajectory.h"

namespace imucal::widgets {

TurnAnimation::TurnAnimation(const Quaternion& start, const SignedAxis& axis, double angle, double duration)
    : start_(start.normalized()),
      target_(attitudeAfterTurn(start_, axis, angle)),
      axis_b_(axis.vector()),
      angle_(angle),
      duration_(duration) {}

Quaternion TurnAnimation::attitudeAt(double elapsed) const {
  if (finishedAt(elapsed)) return target_;
  if (elapsed <= 0.0) return start_;
  double fraction = 0.0, rate = 0.0, acceleration = 0.0;
  TurnProfile().evaluate(elapsed / duration_, fraction, rate, acceleration);
  return (start_ * Quaternion(Eigen::AngleAxisd(angle_ * fraction, axis_b_))).normalized();
}

}  // namespace imucal::widgets
