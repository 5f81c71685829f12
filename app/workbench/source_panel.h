#pragma once
// Where the next session's samples come from: the simulated unit (seed, speed), a log
// file to replay (with an import of a log that other software wrote), or a serial port
// (port, baud); and where session folders go, as the user chose. Kept between runs in
// QSettings.

#include <QString>
#include <QWidget>

class QButtonGroup;
class QComboBox;
class QLineEdit;
class QSettings;
class QSpinBox;

namespace imucal::workbench {

struct SourceChoice {
  enum class Kind { Simulated, Replay, Serial };
  Kind kind = Kind::Simulated;
  double speed = 1.0;   ///< simulated and replay: times real time; 0 as fast as possible
  quint64 seed = 1;
  QString logPath;
  QString port;
  qint32 baud = 115200;
};

class SourcePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SourcePanel(QWidget* parent = nullptr);

  SourceChoice choice() const;
  void setChoice(const SourceChoice& choice);
  void load(const QSettings& settings);
  void save(QSettings& settings) const;

  /// The folder each session's own folder is made in.
  QString sessionRoot() const;
  void setSessionRoot(const QString& folder);
  /// Where session folders go until the user chooses: "imucal sessions" in Documents.
  static QString defaultSessionRoot();

 signals:
  /// The user wants the log at `path` read with an import (its columns, units, rate).
  void importRequested(const QString& path);
  void sessionRootChanged(const QString& folder);

 private:
  void refreshPorts();
  void browseLog();
  void updateEnabled();

  QButtonGroup* kinds_;
  QComboBox* speed_;
  QSpinBox* seed_;
  QLineEdit* logPath_;
  QLineEdit* sessionRoot_;
  QComboBox* port_;
  QComboBox* baud_;
};

}  // namespace imucal::workbench
