#pragma once
// A live IMU on a serial port (DESIGN.md sections 10, 11): lines in the log CSV form
// (log_line_parser.h), header first. Garbled and dropped lines are skipped and counted,
// a line too long to be a sample once; a new header or a reset of the unit's clock
// begins a new segment, said in warning(); the session goes on. No sample for more than
// kStallSeconds shows in the counters (stalledFor). A port that cannot be opened or goes
// away is reported through failed().

#include <QByteArray>
#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>

#include "workbench/data_source.h"
#include "workbench/log_line_parser.h"

namespace imucal::workbench {

class SerialSource : public DataSource {
  Q_OBJECT

 public:
  /// A line longer than this (bytes) without a line ending is noise, not a sample.
  static constexpr int kMaxLineLength = 4096;
  /// No sample for longer than this (s) is a stall, shown in the counters.
  static constexpr double kStallSeconds = 2.0;

  /// `portName`: a name from QSerialPortInfo ("ttyUSB0") or a device path ("/dev/pts/3");
  /// `spec`: the unit's; its sample rate counts what is lost (and times a sample
  /// counter), its raw scale and log.columns read the header as the file reader does.
  SerialSource(const QString& portName, qint32 baudRate, const SensorSpec& spec, QObject* parent = nullptr);

  void start() override;
  void stop() override;
  QString description() const override;

 private:
  void readLines();
  /// Says what the parser found since the last call: header problems, new segments.
  void reportParser();
  void checkStall();
  void onError(QSerialPort::SerialPortError error);

  QSerialPort port_;
  LogLineParser parser_;
  QByteArray buffer_;        ///< the part of a line received so far
  bool discarding_ = false;  ///< the rest of a line too long to read comes
  std::string reportedHeaderProblem_;
  std::size_t reportedSegments_ = 0;
  QTimer stallTimer_;
  QElapsedTimer sinceSample_;
};

}  // namespace imucal::workbench
