#pragma once
// The verdict on the results in one line of large type, coloured by how it stands:
// neutral while the filter runs, green calibrated, amber a model that does not fit
// (model_check.h) or terms beyond 3 sigma of the truth, red not calibrated. Which terms
// reached their target is the report's verdict (report_verdict.h), read from the table.

#include <QLabel>

#include "imucal/calibration/unit_calibration.h"

namespace imucal::workbench {

class ResultTableModel;

class VerdictBanner : public QLabel {
  Q_OBJECT

 public:
  enum class Tone { Neutral, Good, Warning, Bad };

  explicit VerdictBanner(QWidget* parent = nullptr);

  /// No estimates yet.
  void showEmpty();
  /// The live estimates `table` shows.
  void showLive(const ResultTableModel& table);
  /// The final `calibration`, as `table` shows it; `partial`: of a session stopped early.
  void showResult(const ResultTableModel& table, const UnitCalibration& calibration, bool partial = false);

  Tone tone() const { return tone_; }
  /// The verdict without its clauses ("Not calibrated: 1 of 21 terms below target,
  /// weakest Kgyy"), for the status bar.
  const QString& headline() const { return headline_; }

 private:
  /// `clauses` joined after the headline; `details` in the tooltip.
  void display(Tone tone, QString text, const QStringList& clauses, const QString& details = {});

  Tone tone_ = Tone::Neutral;
  QString headline_;
};

}  // namespace imucal::workbench
