#pragma once
// The results tab (DESIGN.md section 10): the verdict banner over the result table,
// live while the filter runs and final at the end. The table's rows are compact and
// its columns as wide as their contents, so that all 21 terms (30 with G) and every
// column fit a pane of about 900 x 700 px at the default font.

#include <QWidget>
#include <optional>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/plan/path_planner.h"

class QTableView;

namespace imucal::workbench {

class ResultTableModel;
class VerdictBanner;

class ResultsPane : public QWidget {
  Q_OBJECT

 public:
  explicit ResultsPane(QWidget* parent = nullptr);

  /// The plan made for `spec`: the predicted sigmas and the targets of what follows.
  void setPlan(const Plan& plan, const SensorSpec& spec);
  /// The filter's latest estimates while it runs; `truth` when known.
  void showLive(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth);
  /// The final result; `partial`: of a session stopped early.
  void showResult(const UnitCalibration& calibration, const std::optional<TermVector>& truth, bool partial = false);
  /// No estimates (the plan stays).
  void clear();
  /// The verdict the banner shows, and its headline for the status bar: one verdict
  /// everywhere.
  QString verdict() const;
  QString verdictHeadline() const;

 private:
  ResultTableModel* model_;
  VerdictBanner* banner_;
  QTableView* table_;
};

}  // namespace imucal::workbench
