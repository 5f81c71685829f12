#include "imucal/signal/turn_detector.h"

#include "imucal/filter/error_state_model.h"

namespace imucal {

bool TurnDetector::push(double t, double rate) {
  const bool turningNow = isTurning(rate, turning_, threshold_);
  if (turning_) angle_ += rate * (t - lastTime_);
  if (turningNow && !turning_) {
    mayBeSettle_ = !turns_.empty() && t - turns_.back().second <= kSettleGap;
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
