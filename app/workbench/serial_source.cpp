#include "workbench/serial_source.h"

namespace imucal::workbench {

namespace {
/// A line longer than this without a line ending is noise, not a sample.
constexpr int kMaxLineLength = 4096;

}  // namespace

SerialSource::SerialSource(const QString& portName, qint32 baudRate, const SensorSpec& spec, QObject* parent)
    : DataSource(parent), parser_(spec) {
  port_.setPortName(portName);
  port_.setBaudRate(baudRate);
  port_.setDataBits(QSerialPort::Data8);
  port_.setParity(QSerialPort::NoParity);
  port_.setStopBits(QSerialPort::OneStop);
  port_.setFlowControl(QSerialPort::NoFlowControl);
  connect(&port_, &QSerialPort::readyRead, this, &SerialSource::readLines);
  connect(&port_, &QSerialPort::errorOccurred, this, &SerialSource::onError);
}

void SerialSource::start() {
  if (port_.isOpen()) return;
  if (!port_.open(QIODevice::ReadOnly))
    emit failed(tr("cannot open the serial port %1: %2").arg(port_.portName(), port_.errorString()));
}

void SerialSource::stop() {
  if (port_.isOpen()) port_.close();
}

QString SerialSource::description() const {
  return tr("serial %1 at %2 Bd").arg(port_.portName()).arg(port_.baudRate());
}

void SerialSource::readLines() {
  buffer_ += port_.readAll();
  SampleBatch batch;
  // QByteArray's index type: int in Qt 5, qsizetype in Qt 6.
  using Index = decltype(buffer_.size());
  Index start = 0;
  for (Index end = buffer_.indexOf('\n'); end >= 0; end = buffer_.indexOf('\n', start)) {
    const std::string_view line(buffer_.constData() + start, static_cast<std::size_t>(end - start));
    if (std::optional<ImuSample> sample = parser_.parse(line)) batch.push_back(*sample);
    start = end + 1;
  }
  buffer_.remove(0, start);
  if (buffer_.size() > kMaxLineLength) {  // no line ending for too long: count it and move on
    parser_.parse(std::string_view(buffer_.constData(), static_cast<std::size_t>(buffer_.size())));
    buffer_.clear();
  }
  if (!headerReported_ && !parser_.headerProblem().empty()) {
    headerReported_ = true;
    emit warning(tr("serial %1: %2").arg(port_.portName(), QString::fromStdString(parser_.headerProblem())));
  }
  const bool countsChanged = counters_.garbledLines != parser_.garbledLines() ||
                             counters_.samplesLost != parser_.samplesLost();
  counters_.garbledLines = parser_.garbledLines();
  counters_.samplesLost = parser_.samplesLost();
  if (!batch.empty())
    deliver(batch);
  else if (countsChanged)
    emit countersChanged(counters_);
}

void SerialSource::onError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::OpenError) return;  // open() reports its own
  if (error == QSerialPort::TimeoutError) return;
  emit failed(tr("serial %1: %2").arg(port_.portName(), port_.errorString()));
  if (error == QSerialPort::ResourceError) port_.close();
}

}  // namespace imucal::workbench
