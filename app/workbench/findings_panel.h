#pragma once
// The Findings tab (DESIGN.md section 13, rule 3): every finding of the run, one card
// each with its time, severity and what was found, in the user's words; a model
// mismatch that a spec option explains also says what to try, with a button that
// calibrates the same log again with that change. While the filter runs it lists the
// live filter's warnings; at the end, the calibration's findings replace them. Knows
// nothing of the session: the window gives the findings and acts on the button.

#include <QWidget>
#include <vector>

#include "workbench/findings.h"

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace imucal::workbench {

class FindingsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FindingsPanel(QWidget* parent = nullptr);

  void setFindings(std::vector<Finding> findings);
  const std::vector<Finding>& findings() const { return findings_; }
  /// The line above the cards: how many of each severity, how many with a change to try.
  QString summary() const;
  /// "Findings (13)" for the tab; the count of warnings and errors.
  QString tabTitle() const;
  /// The buttons of the findings with an action, in order.
  std::vector<QPushButton*> actionButtons() const { return buttons_; }
  /// The buttons act only while no session runs.
  void setActionsEnabled(bool enabled);

 signals:
  /// "Calibrate again with this change": the changes of a finding's action.
  void changeRequested(const std::vector<imucal::workbench::SpecChange>& changes);

 private:
  QWidget* makeCard(const Finding& finding);

  std::vector<Finding> findings_;
  std::vector<QPushButton*> buttons_;
  QLabel* summary_;
  QVBoxLayout* cards_;
  bool actionsEnabled_ = true;
};

}  // namespace imucal::workbench
