#pragma once
// Importing a log written by other software (PlotJuggler's CSV import is the model): the
// file's first lines as they are, which case the log is (a header line, found and
// changeable by the user; no header line, the columns by position; MotionCal's "Raw:"
// records, whose roles and units are fixed), each column with its first values and what
// it is guessed to be, the unit of each kind and the sample rate with where it came
// from; every guess can be corrected, and a line says whether the log then reads and how
// many samples it holds. Accept gives the spec with its `log` section, rate and count
// scales (log_import.h): the preset box then says "custom". Knows nothing of the app.

#include <QDialog>
#include <vector>

#include "imucal/model/sensor_spec.h"
#include "imucal/widgets/log_import.h"

class QComboBox;
class QPushButton;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;
class QTableWidget;

namespace imucal::widgets {

class LogImportDialog : public QDialog {
  Q_OBJECT

 public:
  /// Reads the first lines of `path` and shows the guess for `spec`.
  LogImportDialog(const QString& path, const SensorSpec& spec, QWidget* parent = nullptr);

  /// The import as the dialog shows it now.
  const LogImport& import() const { return import_; }
  /// The spec with the import (withLogImport).
  SensorSpec spec() const;
  /// What the check of the log says: "reads: 10,376 samples, 101.3 s" or the reader's error.
  QString checkText() const;
  /// Whether the log reads with spec().
  bool reads() const { return reads_; }
  /// Which case the log is: "Header line: line 5 names the columns." and the like.
  QString layoutText() const;

  /// The role of column `column` (as the user would choose it in its box).
  void setRole(int column, LogImport::Role role);
  void setSampleRate(double hz);
  void setCountScales(double gyroDegPerCount, double accelMgPerCount);

 private:
  void showImport();
  void readControls();
  void check();

  QString path_;
  SensorSpec spec_;
  LogImport import_;
  bool reads_ = false;
  bool updating_ = false;
  QPlainTextEdit* lines_;
  QLabel* layout_;
  QSpinBox* header_;
  QTableWidget* columns_;
  std::vector<QComboBox*> roleBoxes_;
  QComboBox* timeUnit_;
  QComboBox* gyroUnit_;
  QComboBox* accelUnit_;
  QLineEdit* gyroScale_;
  QLineEdit* accelScale_;
  QDoubleSpinBox* rate_;
  QLabel* rateSource_;
  QLabel* check_;
  QPushButton* ok_ = nullptr;
};

}  // namespace imucal::widgets
