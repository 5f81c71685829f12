#pragma once
// The window's problem message: a bar above the panels that stays until the user
// dismisses it or a later action succeeds (a status-bar message vanished after 15 s and
// could stand over a later success).

#include <QFrame>

class QLabel;
class QToolButton;

namespace imucal::workbench {

class ProblemBar : public QFrame {
  Q_OBJECT

 public:
  explicit ProblemBar(QWidget* parent = nullptr);

  /// Shows `message`, replacing the one shown.
  void showProblem(const QString& message);
  /// Hides the message (a later action succeeded).
  void clear();
  /// The message shown; empty when there is none.
  QString message() const;

 private:
  QLabel* label_;
  QToolButton* dismiss_;
};

}  // namespace imucal::workbench
