#pragma once
// A live IMU on a serial port (DESIGN.md sections 10, 11): lines in the log CSV form
// (log_line_parser.h), header first. Garbled and dropped lines are skipped and counted;
// the session goes on. A port that cannot be opened or goes away is reported through
// failed().

#include <QByteArray>
#include <QSerialPort>

#include "workbench/data_source.h"
#include "workbench/log_line_parser.h"

namespace imucal::workbench {

class SerialSource : public DataSource {
  Q_OBJECT

 public:
  /// `portName`: a name from QSerialPortInfo ("ttyUSB0") or a device path ("/dev/pts/3");
  /// `spec`: the unit's; its sample rate counts what is lost (and times a sample
  /// counter), its raw scale and log.columns read the header as the file reader does.
  SerialSource(const QString& portName, qint32 baudRate, const SensorSpec& spec, QObject* parent = nullptr);

  void start() override;
  void stop() override;
  QString description() const override;

 private:
  void readLines();
  void onError(QSerialPort::SerialPortError error);

  QSerialPort port_;
  LogLineParser parser_;
  QByteArray buffer_;  ///< the part of a line received so far
  bool headerReported_ = false;
};

}  // namespace imucal::workbench
