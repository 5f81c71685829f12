#include "imucal/signal/turn_detector.h"

#include <algorithm>

#include "imucal/filter/error_state_model.h"

namespace imucal {

bool TurnDetector::push(double t, double rate, bool turnAhead) {
  if (turning_) angle_ += rate * (t - lastTime_);
  spans_ = spans_ || angle_ >= kSpanAngle;
  const bool startsAhead = turnAhead && mayStartAhead(rate);
  const double end = spans_ ? span_ : std::max(span_, 0.5 * threshold_);
  const bool turningNow = turning_ ? rate > end : isTurning(rate, false, threshold_) || startsAhead;
  if (turningNow && !turning_) {
    mayBeSettle_ = settlesAt(t);
    spans_ = startsAhead || mayBeSettle_;  // the caller saw it turn kSpanAngle, or it settles a turn
    angle_ = 0.0;
    turns_.emplace_back(t, t);
  } else if (!turningNow && turning_) {
    endMotion(t);
  }
  turning_ = turningNow;
  lastTime_ = t;
  return turningNow;
}

void TurnDetector::finish(double t) {
  if (!turning_) return;
  endMotion(t);
  turning_ = false;
}

void TurnDetector::endMotion(double t) {
  turns_.back().second = t;
  if (!mayBeSettle_ || angle_ >= kSettleAngle) return;
  turns_[turns_.size() - 2].second = t;
  turns_.pop_back();
}

}  // namespace imucal
