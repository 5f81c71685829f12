#include "imucal/widgets/cube_view.h"

#include <algorithm>

#include <QPainter>

namespace imucal::widgets {

namespace {
constexpr int kFrameIntervalMs = 16;  // ~60 frames per second
}

CubeView::CubeView(QWidget* parent) : QWidget(parent) {
  frameTimer_.setInterval(kFrameIntervalMs);
  frameTimer_.setTimerType(Qt::PreciseTimer);
  connect(&frameTimer_, &QTimer::timeout, this, &CubeView::advanceFrame);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CubeView::setAttitude(const Quaternion& q_nb) {
  frameTimer_.stop();
  endLive();
  scene_.attitude = q_nb.normalized();
  turnStart_ = scene_.attitude;
  scene_.nextTurn = turn_;
  update();
}

void CubeView::showNextTurn(const Turn& turn) { showNextTurn(turn.axis, turn.angle); }

void CubeView::showNextTurn(const SignedAxis& axis, double angle) {
  frameTimer_.stop();
  turn_ = TurnArrow{axis, angle};
  turnStart_ = scene_.attitude;
  scene_.nextTurn = turn_;
  update();
}

void CubeView::clearNextTurn() {
  frameTimer_.stop();
  turn_.reset();
  scene_.nextTurn.reset();
  update();
}

void CubeView::setInstruction(const QString& text) {
  scene_.instruction = text;
  update();
}

void CubeView::setAnimationDuration(int milliseconds) { durationMs_ = std::max(1, milliseconds); }

void CubeView::startAnimation() {
  if (!turn_) return;
  endLive();
  animation_ = TurnAnimation(turnStart_, turn_->axis, turn_->angle, 1e-3 * durationMs_);
  scene_.attitude = animation_.start();
  scene_.nextTurn = turn_;
  clock_.start();
  frameTimer_.start();
  update();
}

void CubeView::showLive(const Quaternion& measured_nb, const Quaternion& target_nb,
                        const std::optional<TurnProgress>& progress) {
  frameTimer_.stop();
  scene_.attitude = measured_nb.normalized();
  turnStart_ = scene_.attitude;
  scene_.nextTurn = turn_;
  scene_.outline = target_nb.normalized();
  scene_.progress = progress;
  update();
}

void CubeView::endLive() {
  scene_.outline.reset();
  scene_.progress.reset();
}

void CubeView::advanceFrame() {
  const double elapsed = 1e-9 * static_cast<double>(clock_.nsecsElapsed());
  scene_.attitude = animation_.attitudeAt(elapsed);
  if (animation_.finishedAt(elapsed)) {
    frameTimer_.stop();
    scene_.nextTurn.reset();
    update();
    emit animationFinished();
    return;
  }
  update();
}

QSize CubeView::sizeHint() const { return {420, 460}; }
QSize CubeView::minimumSizeHint() const { return {160, 180}; }

void CubeView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base));
  paintCube(painter, QRectF(rect()), scene_);
}

}  // namespace imucal::widgets
