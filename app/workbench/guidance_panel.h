#pragma once
// What the operator looks at: the cube with the next turn animated, what to do now in
// large type below it (a label that wraps, rather than the cube's own instruction line,
// which does not fit a narrow panel), the step, and the progress over the whole plan.

#include <QWidget>

#include "imucal/widgets/cube_view.h"
#include "workbench/session.h"

class QLabel;
class QProgressBar;

namespace imucal::workbench {

class GuidancePanel : public QWidget {
  Q_OBJECT

 public:
  explicit GuidancePanel(QWidget* parent = nullptr);

  /// Shows the session's guidance; the cube follows its attitude and the turn due.
  void show(const Session& session);
  QString instruction() const;

 private:
  void replayTurn();

  widgets::CubeView* cube_;
  QLabel* instruction_;
  QLabel* step_;
  QProgressBar* progress_;
  std::optional<Turn> shownTurn_;
  Quaternion shownAttitude_ = Quaternion::Identity();
  int shownStep_ = -1;
};

}  // namespace imucal::workbench
