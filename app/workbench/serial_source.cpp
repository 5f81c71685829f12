#include "workbench/serial_source.h"

namespace imucal::workbench {

namespace {
constexpr int kStallCheckMs = 250;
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
  stallTimer_.setInterval(kStallCheckMs);
  connect(&stallTimer_, &QTimer::timeout, this, &SerialSource::checkStall);
}

void SerialSource::start() {
  if (port_.isOpen()) return;
  if (!port_.open(QIODevice::ReadOnly)) {
    emit failed(tr("cannot open the serial port %1: %2").arg(port_.portName(), port_.errorString()));
    return;
  }
  sinceSample_.start();
  stallTimer_.start();
}

void SerialSource::stop() {
  stallTimer_.stop();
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
    if (discarding_)
      discarding_ = false;  // the end of a line too long to read, counted already
    else
      parser_.parse(std::string_view(buffer_.constData() + start, static_cast<std::size_t>(end - start)), batch);
    start = end + 1;
  }
  buffer_.remove(0, start);
  if (buffer_.size() > kMaxLineLength) {  // no line ending for too long: one garbled line
    if (!discarding_) parser_.skipLine();
    discarding_ = true;
    buffer_.clear();
  }
  reportParser();
  const bool countsChanged = counters_.garbledLines != parser_.garbledLines() ||
                             counters_.samplesLost != parser_.samplesLost() ||
                             counters_.segments != static_cast<long long>(parser_.segments().size());
  counters_.garbledLines = parser_.garbledLines();
  counters_.samplesLost = parser_.samplesLost();
  counters_.segments = static_cast<long long>(parser_.segments().size());
  if (!batch.empty()) {
    sinceSample_.restart();
    counters_.stalledFor = 0.0;
    deliver(batch);
  } else if (countsChanged) {
    emit countersChanged(counters_);
  }
}

void SerialSource::reportParser() {
  const std::string& problem = parser_.headerProblem();
  if (!problem.empty() && problem != reportedHeaderProblem_)
    emit warning(tr("serial %1: %2; its rows are skipped until a header that reads")
                     .arg(port_.portName(), QString::fromStdString(problem)));
  reportedHeaderProblem_ = problem;
  const std::vector<StreamSegment>& segments = parser_.segments();
  for (; reportedSegments_ < segments.size(); ++reportedSegments_) {
    const StreamSegment& s = segments[reportedSegments_];
    const QString continues = tr("its samples continue at %1 s").arg(s.time, 0, 'f', 3);
    if (s.cause == StreamSegment::Cause::Header)
      emit warning(tr("serial %1: from line %2 on, a new segment: a new header, read in its own units (time %3, "
                      "gyro %4, accelerometer %5); %6")
                       .arg(port_.portName())
                       .arg(s.line)
                       .arg(s.timeColumn.empty() ? tr("row numbers") : QString::fromStdString(s.timeColumn))
                       .arg(s.units.gyroDegPerSecond ? QStringLiteral("deg/s") : QStringLiteral("rad/s"))
                       .arg(s.units.accelG ? QStringLiteral("g") : QStringLiteral("m/s²"))
                       .arg(continues));
    else
      emit warning(tr("serial %1: from line %2 on, a new segment: the unit's clock went back to %3 s after %4 s (a "
                      "reset); %5")
                       .arg(port_.portName())
                       .arg(s.line)
                       .arg(s.unitTime, 0, 'f', 3)
                       .arg(s.previousTime, 0, 'f', 3)
                       .arg(continues));
  }
}

void SerialSource::checkStall() {
  const double quiet = static_cast<double>(sinceSample_.elapsed()) / 1000.0;
  if (quiet <= kStallSeconds && counters_.stalledFor == 0.0) return;
  counters_.stalledFor = quiet > kStallSeconds ? quiet : 0.0;
  emit countersChanged(counters_);
}

void SerialSource::onError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::OpenError) return;  // open() reports its own
  if (error == QSerialPort::TimeoutError) return;
  // The port's errorString() after a lost device is often an older call's ("File exists").
  // A device that goes away is a ResourceError (USB) or a ReadError (a pseudo-terminal
  // whose other end closed); either way nothing more will come.
  const bool gone = error == QSerialPort::ResourceError || error == QSerialPort::ReadError;
  QString reason;
  switch (error) {
    case QSerialPort::ResourceError:
    case QSerialPort::ReadError: reason = tr("the port went away (unplugged?)"); break;
    case QSerialPort::PermissionError: reason = tr("no permission to use the port"); break;
    case QSerialPort::DeviceNotFoundError: reason = tr("there is no such port"); break;
    default: reason = port_.errorString(); break;
  }
  if (gone) stop();
  emit failed(tr("serial %1: %2").arg(port_.portName(), reason));
}

}  // namespace imucal::workbench
