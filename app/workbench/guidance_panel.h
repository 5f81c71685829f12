#pragma once
// What the operator looks at: the cube, what to do now in large type below it (a label
// that wraps, rather than the cube's own instruction line, which does not fit a narrow
// panel), the step, the progress over the whole plan, and the plan's steps beside it
// (done, now, next), or a replayed log's own turns. Before the session runs the cube
// previews the turn due with an animation; once live data comes (showLive) it shows the unit as measured, the
// attitude it should reach as an outline, and a turn's progress and rate. When the end
// of the session offers extra turns, two buttons take the operator's answer.

#include <QWidget>

#include "imucal/widgets/cube_view.h"
#include "imucal/widgets/step_list.h"
#include "workbench/session.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace imucal::workbench {

class GuidancePanel : public QWidget {
  Q_OBJECT

 public:
  explicit GuidancePanel(QWidget* parent = nullptr);

  /// Shows the session's guidance and steps; the cube follows its attitude and the turn
  /// due (animated while it waits, unless live data came since the session started).
  void show(const Session& session);
  /// Live data while the session runs (ignored otherwise): the unit's measured attitude
  /// q_nb, and for the turn due the angle turned so far about its axis (rad) and the
  /// rate about it (rad/s), as AttitudeTracker measures them.
  void showLive(const Quaternion& measured_nb, double turned, double rate);
  QString instruction() const;
  /// The line under it: "step 3 of 9 · rotate", the still periods started again.
  QString stepText() const;
  /// The step list beside the cube.
  const widgets::StepList& stepList() const { return *steps_; }
  /// What the cube shows now (live or the preview).
  const widgets::CubeView& cube() const { return *cube_; }
  /// The extra-turns buttons: make them, finish now (shown while they are offered).
  QPushButton& acceptExtraTurnsButton() const { return *accept_; }
  QPushButton& declineExtraTurnsButton() const { return *decline_; }

 signals:
  void extraTurnsAccepted();
  void extraTurnsDeclined();

 private:
  void replayTurn();

  widgets::CubeView* cube_;
  widgets::StepList* steps_;
  QLabel* instruction_;
  QLabel* step_;
  QProgressBar* progress_;
  QWidget* offer_;
  QPushButton* accept_;
  QPushButton* decline_;
  std::optional<Turn> shownTurn_;   ///< the turn the cube shows as an arrow
  std::optional<Turn> targetTurn_;  ///< the turn under way, whose end the outline is
  Quaternion targetAttitude_ = Quaternion::Identity();  ///< where it ends
  bool turnMeasured_ = false;  ///< the tracker measures the turn about its axis
  Quaternion shownAttitude_ = Quaternion::Identity();
  int shownStep_ = -1;
  bool running_ = false;  ///< the session runs: live data is taken
  bool live_ = false;     ///< live data came since the session started
};

}  // namespace imucal::workbench
