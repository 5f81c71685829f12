#pragma once
// The cube view: the unit's current attitude, the next turn as a curved arrow, animated
// on request from the current attitude to the one after the turn (a preview), and the
// instruction of the moment. With live data the cube is the unit as measured, the
// attitude it should reach an outline, and a turn's progress and rate cue are written
// over it. Knows nothing of the session: the caller sets what it shows.

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/turn_animation.h"

namespace imucal::widgets {

class CubeView : public QWidget {
  Q_OBJECT

 public:
  explicit CubeView(QWidget* parent = nullptr);

  /// Shows the unit at q_nb; stops an animation and ends live data. A turn set before
  /// now starts here.
  void setAttitude(const Quaternion& q_nb);
  /// The attitude shown now (during an animation, the frame's).
  const Quaternion& attitude() const { return scene_.attitude; }

  /// Shows the next turn (about a body axis, from the current attitude) as an arrow.
  void showNextTurn(const Turn& turn);
  void showNextTurn(const SignedAxis& axis, double angle);
  void clearNextTurn();

  /// The line below the cube ("rotate +90 deg about +y", "hold still 23 s").
  void setInstruction(const QString& text);
  QString instruction() const { return scene_.instruction; }

  /// How long one animated turn lasts (ms, default 2000).
  void setAnimationDuration(int milliseconds);
  /// Animates the shown turn from its start attitude at 60 frames per second; restarts
  /// it from the beginning when it is running or has finished. At the end the attitude
  /// is exactly the target, the arrow goes, and animationFinished() is emitted.
  void startAnimation();
  bool isAnimating() const { return frameTimer_.isActive(); }

  /// Live data: the unit at its measured attitude, the attitude it should reach (after
  /// the turn under way, or the face it should rest on) as an outline, and the turn's
  /// progress when one is under way. Stops an animation; a turn shown stays as an arrow
  /// about the measured body axis. setAttitude() and startAnimation() end it.
  void showLive(const Quaternion& measured_nb, const Quaternion& target_nb,
                const std::optional<TurnProgress>& progress);
  bool isLive() const { return scene_.outline.has_value(); }

  /// What paintEvent() paints; paintCube(painter, rect, scene()) draws it elsewhere.
  const CubeScene& scene() const { return scene_; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void animationFinished();

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void advanceFrame();
  void endLive();

  CubeScene scene_;
  std::optional<TurnArrow> turn_;              ///< the turn shown, kept for a restart
  Quaternion turnStart_ = Quaternion::Identity();  ///< the attitude it starts from
  TurnAnimation animation_;
  QTimer frameTimer_;
  QElapsedTimer clock_;
  int durationMs_ = 2000;
};

}  // namespace imucal::widgets
