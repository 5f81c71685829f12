#pragma once
// The turns a unit makes, from its rate relative to the local level frame, sample by
// sample. A turn starts when the rate rises above the threshold and ends when it falls
// below half of it (isTurning, the hysteresis the filter and the planner share).
//
// Where a span rate below half the threshold is given, a turn that turns kSpanAngle or
// more, and a settling motion, spans every sample about it above the span rate: it ends
// only when its rate falls below the span, and it starts where its rate rose above it,
// for a caller that looks ahead and tells push() so (spanAngleAt says what it must see).
// A hand's jolt in a hold that reaches the threshold (a drop, a grip: a degree or two)
// keeps the hysteresis above.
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

  static constexpr double kSpanAngle = 10.0 * units::kDeg;     ///< rad

  /// `threshold`: the rate (rad/s) a turn reaches; `span`: the rate above which a turn
  /// of kSpanAngle goes on (at most the threshold).
  TurnDetector(double threshold, double span) : threshold_(threshold), span_(span) {}
  explicit TurnDetector(double threshold) : TurnDetector(threshold, 0.5 * threshold) {}

  /// Adds the rate (rad/s) at time t (s, increasing); `turnAhead`: this sample starts a
  /// turn of kSpanAngle (the caller saw the samples after it). Returns whether the unit
  /// is turning now.
  bool push(double t, double rate, bool turnAhead = false);
  double threshold() const { return threshold_; }
  double span() const { return span_; }
  bool turning() const { return turning_; }
  /// Whether the span reaches below the hysteresis (half the threshold): only then do
  /// turns start where the caller sees them coming.
  bool spansBelowHysteresis() const { return span_ < 0.5 * threshold_; }
  /// Whether a sample at `rate` starts a turn only if the caller tells push() it does
  /// (turnAhead): what the caller needs to look ahead for.
  bool mayStartAhead(double rate) const {
    return spansBelowHysteresis() && !turning_ && rate > span_ && rate <= threshold_;
  }

  /// The angle a motion starting at `t` must turn to span down to the span rate:
  /// kSpanAngle, or none for a settling motion (within kSettleGap of a turn's end).
  double spanAngleAt(double t) const { return settlesAt(t) ? 0.0 : kSpanAngle; }

  /// Closes an open turn at `t`, the time of the last sample.
  void finish(double t);

  /// Start and end times of the turns so far (s).
  const std::vector<std::pair<double, double>>& turns() const { return turns_; }

 private:
  bool settlesAt(double t) const { return !turns_.empty() && t - turns_.back().second <= kSettleGap; }
  /// Ends the current motion at `t`; a settling motion joins the turn before it.
  void endMotion(double t);

  double threshold_;
  double span_;
  bool turning_ = false;
  std::vector<std::pair<double, double>> turns_;
  double lastTime_ = 0.0;
  double angle_ = 0.0;        ///< turned in the current motion (rad)
  bool mayBeSettle_ = false;  ///< the current motion began soon after a turn ended
  bool spans_ = false;        ///< the current motion goes on down to the span rate
};

}  // namespace imucal
