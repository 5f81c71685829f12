#pragma once
// The turns a unit makes, from its rate relative to the local level frame, sample by
// sample. A turn starts when the rate rises above the threshold and ends when it falls
// below half of it (isTurning, the hysteresis the filter and the planner share).
//
// A hand does not end a turn cleanly: it stops, then sets the unit straight on its face
// with a small second motion (the simulator's hand motion does the same: a tilted turn,
// then a settling turn of a few degrees). A motion that starts within kSettleGap s of
// the end of a turn and turns less than kSettleAngle in all belongs to that turn. The
// next planned turn, even with no dwell between, turns far more and stays a turn.

#include <utility>
#include <vector>

#include "imucal/model/units.h"

namespace imucal {

class TurnDetector {
 public:
  static constexpr double kSettleGap = 0.5;                     ///< s
  static constexpr double kSettleAngle = 30.0 * units::kDeg;  ///< rad

  /// `threshold`: the rate (rad/s) above which the unit counts as turning.
  explicit TurnDetector(double threshold) : threshold_(threshold) {}

  /// Adds the rate (rad/s) at time t (s, increasing); returns whether the unit is
  /// turning now.
  bool push(double t, double rate);
  bool turning() const { return turning_; }

  /// Closes an open turn at `t`, the time of the last sample.
  void finish(double t);

  /// Start and end times of the turns so far (s).
  const std::vector<std::pair<double, double>>& turns() const { return turns_; }

 private:
  /// Ends the current motion at `t`; a settling motion joins the turn before it.
  void endMotion(double t);

  double threshold_;
  bool turning_ = false;
  std::vector<std::pair<double, double>> turns_;
  double lastTime_ = 0.0;
  double angle_ = 0.0;        ///< turned in the current motion (rad)
  bool mayBeSettle_ = false;  ///< the current motion began soon after a turn ended
};

}  // namespace imucal
