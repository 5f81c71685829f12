// The serial source's line parser on its own (garbled lines, lost samples, a counter,
// raw counts, foreign column names, header problems, a new header and a clock reset as
// new segments, garbled times), then the source through a pseudo-terminal pair: a
// planned session's log, written line by line into the master side, with 5 % of the
// lines dropped, cut short or garbled (the session must complete, and the counts it
// shows must be what was injected); a unit that restarts with another header and resets
// its clock (every sample in its own units, the folder replays to the same result); a
// port that goes away (the partial result); a stall, rejected lines and a long line in
// the status bar; MotionCal's "Raw:" records and headerless lines in the parser, and a
// session of "Raw:" records that calibrates as its equivalent CSV does.
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QTimer>
#include <QtTest>
#include <cerrno>
#include <cstdio>
#include <limits>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "imucal/io/imu_log_csv.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "workbench/log_line_parser.h"
#include "workbench/log_stream_writer.h"
#include "workbench/serial_source.h"
#include "workbench/session_controller.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

struct Stream {
  QByteArray bytes;
  long long dropped = 0;
  long long garbled = 0;
};

/// Every kFaultPeriod-th line up to the final still period is faulty: dropped, cut in
/// half, or with a character garbled (the final still is left whole, so that the session
/// has read every fault when it completes).
constexpr std::size_t kFaultPeriod = 16;

/// The log of an operator following `plan` with a few seconds to spare at each still
/// period; `finalStill`: the length of its final still period.
std::vector<ImuSample> operatorLog(const SensorSpec& spec, const Plan& plan, double& finalStill) {
  RotationSequence script = plan.sequence;
  script.initialStill += 3.0;
  for (Turn& turn : script.turns) turn.dwell += 3.0;
  script.finalStill += 5.0;
  finalStill = script.finalStill;
  const Trajectory trajectory = buildTrajectory(script, spec, 7);
  SimulationOptions options;
  options.seed = 7;
  return ImuSimulator(trajectory, spec, drawTrueErrors(spec, 7), options).remaining();
}

/// The operator's log with faulty lines.
Stream faultyStream(const SensorSpec& spec, const Plan& plan) {
  double finalStill = 0.0;
  const std::vector<ImuSample> samples = operatorLog(spec, plan, finalStill);
  const double faultsUntil = samples.back().t - finalStill;
  Stream stream;
  std::string text = "# a unit on a serial line\n" + logHeaderLine();
  std::size_t k = 0;
  for (const ImuSample& sample : samples) {
    std::string line;
    appendLogLine(line, sample);
    if (++k % kFaultPeriod == 0 && sample.t < faultsUntil) {
      switch ((k / kFaultPeriod) % 3) {
        case 0: ++stream.dropped; continue;
        case 1: line = line.substr(0, line.size() / 2) + "\n"; break;  // cut short
        default: line[line.size() / 3] = '#'; break;                    // a character garbled
      }
      ++stream.garbled;
    }
    text += line;
  }
  stream.bytes = QByteArray::fromStdString(text);
  return stream;
}

/// A sample as a unit in ms, deg/s and g writes it, its clock started at `zero` (s).
std::string unitLine(const ImuSample& s, double zero) {
  char line[256];
  std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", (s.t - zero) * 1000.0,
                s.gyro.x() / units::kDeg, s.gyro.y() / units::kDeg, s.gyro.z() / units::kDeg, s.accel.x() / 9.80665,
                s.accel.y() / 9.80665, s.accel.z() / 9.80665);
  return line;
}

/// A pseudo-terminal pair in raw mode; the test writes the master side without blocking.
class Pty {
 public:
  Pty() {
    char path[256] = {};
    if (openpty(&master_, &slave_, path, nullptr, nullptr) != 0) return;
    name_ = QString::fromLatin1(path);
    termios raw{};
    tcgetattr(slave_, &raw);
    cfmakeraw(&raw);
    tcsetattr(slave_, TCSANOW, &raw);
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  }
  ~Pty() {
    closeMaster();
    if (slave_ >= 0) ::close(slave_);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  bool isOpen() const { return master_ >= 0; }
  const QString& name() const { return name_; }
  /// Writes what the terminal takes of `bytes` from `offset`; returns the new offset.
  qint64 feed(const QByteArray& bytes, qint64 offset) const {
    const qint64 chunk = std::min<qint64>(4096, bytes.size() - offset);
    const ssize_t n = ::write(master_, bytes.constData() + offset, static_cast<std::size_t>(chunk));
    return n > 0 ? offset + n : offset;
  }
  /// The unit goes away (unplugged).
  void closeMaster() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }

 private:
  int master_ = -1, slave_ = -1;
  QString name_;
};

/// Feeds `bytes` into `pty` from the event loop, as fast as the terminal takes them,
/// up to `until` bytes.
class Feeder {
 public:
  Feeder(const Pty& pty, QByteArray bytes) : pty_(pty), bytes_(std::move(bytes)), until_(bytes_.size()) {
    timer_.setInterval(0);
    QObject::connect(&timer_, &QTimer::timeout, [this]() {
      written_ = pty_.feed(bytes_, written_);
      if (written_ >= until_) timer_.stop();
    });
  }
  void start(qint64 until) {
    until_ = std::min<qint64>(until, bytes_.size());
    timer_.start();
  }
  bool done() const { return written_ >= until_; }

 private:
  const Pty& pty_;
  QByteArray bytes_;
  qint64 until_;
  qint64 written_ = 0;
  QTimer timer_;
};

/// MotionCal's scales: 16 counts per deg/s, 8192 per g (raw.gyro_deg_s_per_count
/// 0.0625, raw.accel_mg_per_count 0.1220703125).
void setMotionCalScales(SensorSpec& spec) {
  spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDeg / 16.0);
  spec.raw.accelScale = Eigen::Vector3d::Constant(units::kG / 8192.0);
}

/// The whole counts nearest to a sample, in the order of a "Raw:" record (accelerometer
/// first), the magnetometer after them.
std::string rawRecord(const ImuSample& s, const SensorSpec& spec) {
  char line[256];
  const auto counts = [](double value, double scale) { return static_cast<long>(std::lround(value / scale)); };
  std::snprintf(line, sizeof line, "Raw:%ld,%ld,%ld,%ld,%ld,%ld,-312,45,870\n", counts(s.accel.x(), spec.raw.accelScale.x()),
                counts(s.accel.y(), spec.raw.accelScale.y()), counts(s.accel.z(), spec.raw.accelScale.z()),
                counts(s.gyro.x(), spec.raw.gyroScale.x()), counts(s.gyro.y(), spec.raw.gyroScale.y()),
                counts(s.gyro.z(), spec.raw.gyroScale.z()));
  return line;
}

/// The samples one line completes.
std::vector<ImuSample> parsed(LogLineParser& parser, std::string_view line) {
  std::vector<ImuSample> out;
  parser.parse(line, out);
  return out;
}

}  // namespace

class TestSerialSource : public QObject {
  Q_OBJECT

 private slots:
  void parserCountsWhatIsWrong() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    QVERIFY(parsed(parser, "# comment").empty());
    QVERIFY(parsed(parser, "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g").empty());
    QVERIFY(parser.hasHeader());
    const auto first = parsed(parser, "0.00,1,0,0,0,0,1\r");
    QCOMPARE(first.size(), std::size_t{1});
    QCOMPARE(first[0].accel.z(), 9.80665);
    QVERIFY(parsed(parser, "0.01,1,0,0,0,0").empty());    // a field short
    QVERIFY(parsed(parser, "0.02,1,0,x,0,0,1").empty());  // text in a number
    QVERIFY(parsed(parser, "0.00,1,0,0,0,0,1").empty());  // time not after the last
    QCOMPARE(parsed(parser, "0.05,1,0,0,0,0,1").size(), std::size_t{1});  // 0.01 .. 0.04 missing
    QCOMPARE(parser.garbledLines(), 3LL);
    QCOMPARE(parser.samplesLost(), 4LL);
  }

  void parserReadsACounterCountsAndForeignNames() {
    // What the file reader takes: a sample counter at the spec's rate, raw counts, and
    // other software's column names through log.columns.
    SensorSpec spec;
    spec.sampleRate = 200.0;
    spec.raw.gyroScale = Eigen::Vector3d::Constant(0.01 * units::kDeg);  // 0.01 deg/s per count
    spec.log.columns = {{"Counter", "sample"}, {"GyrX", "gx_counts"}, {"GyrY", "gy_counts"},
                       {"GyrZ", "gz_counts"}};
    LogLineParser parser(spec);
    QVERIFY(parsed(parser, "Counter,GyrX,GyrY,GyrZ,ax_g,ay_g,az_g,temperature").empty());
    QVERIFY2(parser.hasHeader(), parser.headerProblem().c_str());
    const auto first = parsed(parser, "1000,100,0,-50,0,0,1,21.5");
    QCOMPARE(first.size(), std::size_t{1});
    QCOMPARE(first[0].t, 0.0);
    QVERIFY(std::abs(first[0].gyro.x() - units::kDeg) < 1e-15);  // 100 counts: 1 deg/s
    QVERIFY(std::abs(first[0].gyro.z() + 0.5 * units::kDeg) < 1e-15);
    const auto next = parsed(parser, "1001,0,0,0,0,0,1,21.5");
    QCOMPARE(next.size(), std::size_t{1});
    QCOMPARE(next[0].t, 1.0 / 200.0);
    QVERIFY(parsed(parser, "1001,0,0,0,0,0,1,21.5").empty());    // the same count again
    QVERIFY(parsed(parser, "1002.5,0,0,0,0,0,1,21.5").empty());  // not a whole count
    const auto later = parsed(parser, "1005,0,0,0,0,0,1,21.5");  // 1002 .. 1004 missing
    QCOMPARE(later.size(), std::size_t{1});
    QCOMPARE(later[0].t, 5.0 / 200.0);
    QCOMPARE(parser.garbledLines(), 2LL);
    QCOMPARE(parser.samplesLost(), 3LL);
  }

  void parserSaysWhatIsWrongWithTheHeader() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    QVERIFY(parsed(parser, "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g").empty());
    QVERIFY(!parser.hasHeader());
    QCOMPARE(QString::fromStdString(parser.headerProblem()), QStringLiteral("missing column az (az_m_s2, az_g or az_counts)"));
    QCOMPARE(parser.garbledLines(), 1LL);
    QVERIFY(parsed(parser, "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g").empty());  // a later one is taken
    QVERIFY(parser.hasHeader() && parser.headerProblem().empty());
  }

  void parserReadsRawRecords() {
    // MotionCal's records: counts in the order ax..az, gx..gz, then the magnetometer
    // (ignored), no time (rows at the spec's rate); the sketch's "Uni:" records skipped.
    SensorSpec spec;
    spec.sampleRate = 100.0;
    setMotionCalScales(spec);
    LogLineParser parser(spec);
    const auto first = parsed(parser, "Raw:0,-8192,0,16,0,-32,100,-200,300\r");
    QVERIFY2(parser.hasHeader(), parser.headerProblem().c_str());
    QCOMPARE(first.size(), std::size_t{1});
    QCOMPARE(first[0].t, 0.0);
    QCOMPARE(first[0].accel.y(), -units::kG);
    QCOMPARE(first[0].gyro.x(), units::kDeg);
    QCOMPARE(first[0].gyro.z(), -2.0 * units::kDeg);
    QVERIFY(parsed(parser, "Uni:0.00,-9.81,0.00,0.0175,0.0,-0.0349,10.0,-20.0,30.0").empty());
    QVERIFY(parsed(parser, "Raw:0,-8192,0,16,0,-32").empty());  // a record short
    const auto next = parsed(parser, "Raw:0,-8192,0,16,0,-32,100,-200,300");
    QCOMPARE(next.size(), std::size_t{1});
    QCOMPARE(next[0].t, 0.02);  // the short record was a sample: the next is two periods on
    QCOMPARE(parser.garbledLines(), 1LL);
    QCOMPARE(parser.samplesLost(), 1LL);
  }

  void parserSaysWhatRawRecordsLack() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    QVERIFY(parsed(parser, "Raw:0,-8192,0,16,0,-32,100,-200,300").empty());
    QVERIFY(!parser.hasHeader());
    const QString problem = QString::fromStdString(parser.headerProblem());
    QVERIFY2(problem.contains(QStringLiteral("raw.accel_mg_per_count")) && problem.contains(QStringLiteral("MotionCal")),
             qPrintable(problem));
  }

  void parserReadsHeaderlessLinesInTheSpecsColumns() {
    // No header: the spec's log.header gives the columns; fields apart by spaces or commas.
    SensorSpec spec;
    spec.sampleRate = 100.0;
    spec.log.header = "t_ms,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g";
    LogLineParser parser(spec);
    const auto first = parsed(parser, "  0   1 0 0\t0 0 1");
    QVERIFY2(parser.hasHeader(), parser.headerProblem().c_str());
    QCOMPARE(first.size(), std::size_t{1});
    QCOMPARE(first[0].gyro.x(), units::kDeg);
    QCOMPARE(first[0].accel.z(), units::kG);
    QCOMPARE(parsed(parser, "10,0,0,1,0,0,1").size(), std::size_t{1});
    QVERIFY(parsed(parser, "20 0 0 1 0 0").empty());  // a column short
    QCOMPARE(parser.garbledLines(), 1LL);
  }

  void aNewHeaderIsReadInItsOwnUnits() {
    // A unit that restarts with another header: its rows are read with it (ms, deg/s,
    // g), never with the old one (s, rad/s, m/s^2), and its clock continues the stream's.
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    std::vector<ImuSample> out;
    parser.parse("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2", out);
    parser.parse("10.00,0.01,0,0,0,0,9.8", out);
    parser.parse("10.01,0.01,0,0,0,0,9.8", out);
    parser.parse("t_ms,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g", out);
    parser.parse("0,2,0,0,0,0,1", out);
    parser.parse("10,2,0,0,0,0,1", out);
    QCOMPARE(out.size(), std::size_t{4});
    QCOMPARE(out[2].t, 10.02);  // one period after the last, not 0
    QVERIFY(std::abs(out[3].t - 10.03) < 1e-12);
    QVERIFY(std::abs(out[2].gyro.x() - 2.0 * units::kDeg) < 1e-15);
    QCOMPARE(out[2].accel.z(), 9.80665);
    QCOMPARE(parser.garbledLines(), 0LL);
    QCOMPARE(parser.samplesLost(), 0LL);
    QCOMPARE(parser.segments().size(), std::size_t{1});
    const StreamSegment& segment = parser.segments().front();
    QCOMPARE(int(segment.cause), int(StreamSegment::Cause::Header));
    QCOMPARE(segment.line, 5);
    QCOMPARE(segment.timeColumn, std::string("t_ms"));
    QVERIFY(segment.units.gyroDegPerSecond && segment.units.accelG);
  }

  void aHeaderThatDoesNotReadStopsTheRows() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    std::vector<ImuSample> out;
    parser.parse("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2", out);
    parser.parse("0.00,0.01,0,0,0,0,9.8", out);
    parser.parse("t_s,gx_dps,gy_dps,gz_dps,ax_g,ay_g,az_g", out);  // a unit the reader does not know
    parser.parse("0.01,2,0,0,0,0,1", out);                        // rows of unknown units
    parser.parse("0.02,2,0,0,0,0,1", out);
    QCOMPARE(out.size(), std::size_t{1});
    QVERIFY(!parser.hasHeader());
    QVERIFY2(!parser.headerProblem().empty(), "no header problem");
    QCOMPARE(parser.garbledLines(), 3LL);
    // Noise that is no header does not stop the rows.
    LogLineParser noisy(spec);
    out.clear();
    noisy.parse("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2", out);
    noisy.parse("0.00,0.01,0,0,0,0,9.8", out);
    noisy.parse("\x01\x7f garbage, on the line", out);
    noisy.parse("0.01,0.01,0,0,0,0,9.8", out);
    QCOMPARE(out.size(), std::size_t{2});
    QCOMPARE(noisy.garbledLines(), 1LL);
  }

  void aClockResetIsANewSegment() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    std::vector<ImuSample> out;
    parser.parse("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2", out);
    parser.parse("100.00,0,0,0,0,0,9.8", out);
    parser.parse("100.01,0,0,0,0,0,9.8", out);
    parser.parse("0.00,0,0,0,0,0,9.8", out);  // held: which clock is right?
    QCOMPARE(out.size(), std::size_t{2});
    parser.parse("0.01,0,0,0,0,0,9.8", out);  // the new one
    QCOMPARE(out.size(), std::size_t{4});
    QCOMPARE(out[2].t, 100.02);
    QVERIFY(std::abs(out[3].t - 100.03) < 1e-12);
    QCOMPARE(parser.garbledLines(), 0LL);
    QCOMPARE(parser.samplesLost(), 0LL);
    QCOMPARE(parser.segments().size(), std::size_t{1});
    QCOMPARE(int(parser.segments().front().cause), int(StreamSegment::Cause::ClockReset));
    QCOMPARE(parser.segments().front().unitTime, 0.0);
  }

  void aGarbledTimeIsNeitherAResetNorAGap() {
    // One time garbled far back or far ahead, the next row on the old clock: one
    // garbled line, no segment, no millions of samples lost (the window said "lost
    // 42,962,999 samples").
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    std::vector<ImuSample> out;
    parser.parse("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2", out);
    parser.parse("500.00,0,0,0,0,0,9.8", out);
    parser.parse("50.01,0,0,0,0,0,9.8", out);
    parser.parse("500.02,0,0,0,0,0,9.8", out);
    parser.parse("500030.03,0,0,0,0,0,9.8", out);
    parser.parse("500.04,0,0,0,0,0,9.8", out);
    QCOMPARE(out.size(), std::size_t{3});
    QCOMPARE(parser.garbledLines(), 2LL);
    QCOMPARE(parser.samplesLost(), 2LL);  // 500.01 and 500.03
    QVERIFY(parser.segments().empty());
    // A real gap, confirmed by the row after it, counts what it lost.
    parser.parse("505.04,0,0,0,0,0,9.8", out);
    parser.parse("505.05,0,0,0,0,0,9.8", out);
    QCOMPARE(out.size(), std::size_t{5});
    QCOMPARE(parser.samplesLost(), 2LL + 499LL);
  }

  void sessionSurvivesAFaultyLine() {
    int master = -1, slave = -1;
    char name[256] = {};
    QVERIFY(openpty(&master, &slave, name, nullptr, nullptr) == 0);
    termios raw{};
    QVERIFY(tcgetattr(slave, &raw) == 0);
    cfmakeraw(&raw);
    QVERIFY(tcsetattr(slave, TCSANOW, &raw) == 0);
    QVERIFY(fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK) == 0);

    const SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    QTemporaryDir dir;
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(spec);
    QVERIFY(controller.plan());
    const Stream stream = faultyStream(spec, *controller.session().plan());
    const long long lines = stream.bytes.count('\n') - 2 + stream.dropped;
    qInfo("%lld sample lines: %lld dropped, %lld garbled (%.1f %%)", lines, stream.dropped, stream.garbled,
          100.0 * static_cast<double>(stream.dropped + stream.garbled) / static_cast<double>(lines));

    QVERIFY(controller.start(std::make_unique<SerialSource>(QString::fromLatin1(name), 115200, spec),
                             std::nullopt));
    // Feed the master side as fast as the terminal takes it, without blocking.
    qint64 written = 0;
    QTimer feeder;
    feeder.setInterval(0);
    connect(&feeder, &QTimer::timeout, [&]() {
      const qint64 chunk = std::min<qint64>(4096, stream.bytes.size() - written);
      const ssize_t n = ::write(master, stream.bytes.constData() + written, static_cast<std::size_t>(chunk));
      if (n > 0) written += n;
      if (written >= stream.bytes.size()) feeder.stop();
    });
    feeder.start();

    QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, 120000);
    QVERIFY(controller.result() && !controller.result()->run.failed);
    QCOMPARE(controller.session().rotationTimes().size(), controller.session().plan()->steps.size());
    const SourceCounters counters = controller.status().counters;
    qInfo("shown: %s", qPrintable(lostText(controller.status())));
    QCOMPARE(counters.garbledLines, stream.garbled);
    QCOMPARE(counters.samplesLost, stream.garbled + stream.dropped);
    QCOMPARE(lostText(controller.status()), QStringLiteral("lost %1 samples (%2 garbled lines)")
                                                .arg(stream.garbled + stream.dropped)
                                                .arg(stream.garbled));
    ::close(master);
    ::close(slave);
  }

  void aRestartedUnitIsReadInItsOwnUnitsAndReplays() {
    // Mid-session the unit restarts with another header (ms, deg/s, g) and its clock at
    // 0; later its clock resets again. Every sample must come in its own units at its
    // time, and the folder replay to the live result. Before, the rows after the new
    // header were read as s, rad/s and m/s^2 (the filter diverged at t = 360000 s).
    Pty pty;
    QVERIFY(pty.isOpen());
    const SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    QTemporaryDir dir;
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(spec);
    QVERIFY(controller.plan());
    double finalStill = 0.0;
    const std::vector<ImuSample> samples = operatorLog(spec, *controller.session().plan(), finalStill);
    const std::size_t restart = samples.size() * 2 / 5, reset = samples.size() * 7 / 10;
    std::string text = logHeaderLine();
    for (std::size_t k = 0; k < restart; ++k) appendLogLine(text, samples[k]);
    text += "t_ms,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n";
    for (std::size_t k = restart; k < reset; ++k) text += unitLine(samples[k], samples[restart].t);
    for (std::size_t k = reset; k < samples.size(); ++k) text += unitLine(samples[k], samples[reset].t);
    QStringList problems;
    connect(&controller, &SessionController::problem, [&](const QString& m) { problems << m; });

    QVERIFY(controller.start(std::make_unique<SerialSource>(pty.name(), 115200, spec), std::nullopt));
    Feeder feeder(pty, QByteArray::fromStdString(text));
    feeder.start(std::numeric_limits<qint64>::max());
    QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, 120000);
    const SourceCounters counters = controller.status().counters;
    qInfo("shown: %s; %s", qPrintable(lostText(controller.status())), qPrintable(problems.join(QStringLiteral(" | "))));
    QCOMPARE(counters.segments, 2LL);
    QCOMPARE(counters.garbledLines, 0LL);
    QCOMPARE(counters.samplesLost, 0LL);
    QVERIFY(problems.filter(QStringLiteral("from line %1 on, a new segment: a new header").arg(restart + 3)).size() == 1);
    QVERIFY(problems.filter(QStringLiteral("clock went back")).size() == 1);

    const SavedSession saved = openSessionFolder(controller.folder());
    QVERIFY(saved.samples.size() > reset && saved.samples.size() <= samples.size());
    double worstTime = 0.0, worstValue = 0.0;
    for (std::size_t k = 0; k < saved.samples.size(); ++k) {
      worstTime = std::max(worstTime, std::abs(saved.samples[k].t - samples[k].t));
      worstValue = std::max({worstValue, (saved.samples[k].gyro - samples[k].gyro).cwiseAbs().maxCoeff() / units::kDeg,
                             (saved.samples[k].accel - samples[k].accel).cwiseAbs().maxCoeff()});
    }
    qInfo("imu.csv: %zu samples; largest difference from the unit's: %.3g s, %.3g (deg/s or m/s^2)",
          saved.samples.size(), worstTime, worstValue);
    QVERIFY(worstTime < 1e-9);
    QVERIFY(worstValue < 1e-12);

    SessionController replay;
    QVERIFY(replay.openSaved(controller.folder(), 0.0));
    QTRY_VERIFY_WITH_TIMEOUT(replay.result().has_value(), 120000);
    const CalibrationRun& live = controller.result()->run;
    const CalibrationRun& again = replay.result()->run;
    QVERIFY(!live.failed);
    const double moved = (again.final.estimate - live.final.estimate).cwiseQuotient(live.final.sigma).cwiseAbs().maxCoeff();
    qInfo("the replay's estimates differ from the live ones by %.3g sigma at most", moved);
    QVERIFY(moved < 1e-9);
  }

  void rawRecordsCalibrateAsTheirCsv() {
    // A MotionCal sketch's stream on the port: "Raw:" records in whole counts with its
    // "Uni:" records between them, no header and no time. The session's samples must be
    // those of the equivalent CSV, and its result that of a replay of the CSV.
    Pty pty;
    QVERIFY(pty.isOpen());
    SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    setMotionCalScales(spec);
    QTemporaryDir dir;
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(spec);
    QVERIFY(controller.plan());
    double finalStill = 0.0;
    const std::vector<ImuSample> samples = operatorLog(spec, *controller.session().plan(), finalStill);
    std::string text = "MotionCal sketch starting\n";
    std::vector<ImuSample> counted;  // the samples as the records give them
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::string record = rawRecord(samples[k], spec);
      text += record + "Uni:0.00,0.00,9.81,0.0000,0.0000,0.0000,-31.2,4.5,87.0\n";
      long a[3], g[3];
      QCOMPARE(std::sscanf(record.c_str(), "Raw:%ld,%ld,%ld,%ld,%ld,%ld", &a[0], &a[1], &a[2], &g[0], &g[1], &g[2]), 6);
      ImuSample s;
      s.t = static_cast<double>(k) / spec.sampleRate;
      for (int i = 0; i < 3; ++i) {
        s.accel(i) = static_cast<double>(a[i]) * spec.raw.accelScale(i);
        s.gyro(i) = static_cast<double>(g[i]) * spec.raw.gyroScale(i);
      }
      counted.push_back(s);
    }
    const QString csv = dir.filePath(QStringLiteral("equivalent.csv"));
    io::writeImuLog(csv.toStdString(), counted, {});

    QVERIFY(controller.start(std::make_unique<SerialSource>(pty.name(), 115200, spec), std::nullopt));
    Feeder feeder(pty, QByteArray::fromStdString(text));
    feeder.start(std::numeric_limits<qint64>::max());
    QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, 120000);
    // The first line, the sketch's greeting, is read as a header that does not read.
    QCOMPARE(controller.status().counters.garbledLines, 1LL);
    QCOMPARE(controller.status().counters.samplesLost, 0LL);

    const SavedSession saved = openSessionFolder(controller.folder());
    const io::ImuLog equivalent = io::readImuLog(csv.toStdString(), spec);
    QVERIFY(saved.samples.size() > samples.size() / 2 && saved.samples.size() <= equivalent.samples.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < saved.samples.size(); ++k)
      worst = std::max({worst, std::abs(saved.samples[k].t - equivalent.samples[k].t),
                        (saved.samples[k].gyro - equivalent.samples[k].gyro).cwiseAbs().maxCoeff(),
                        (saved.samples[k].accel - equivalent.samples[k].accel).cwiseAbs().maxCoeff()});
    qInfo("%zu samples from the port; largest difference from the CSV's: %.3g", saved.samples.size(), worst);
    QVERIFY(worst < 1e-12);

    SessionController replay;
    replay.setSessionRoot(dir.path());
    replay.newSession(spec);
    SampleBatch taken(equivalent.samples.begin(), equivalent.samples.begin() + static_cast<std::ptrdiff_t>(saved.samples.size()));
    QVERIFY(replay.startReplay(std::move(taken), equivalent.sampleRate, 0.0, QStringLiteral("equivalent.csv"), false));
    QTRY_VERIFY_WITH_TIMEOUT(replay.result().has_value(), 120000);
    const CalibrationRun& live = controller.result()->run;
    const CalibrationRun& fromCsv = replay.result()->run;
    QVERIFY(!live.failed);
    const double moved = (fromCsv.final.estimate - live.final.estimate).cwiseQuotient(live.final.sigma).cwiseAbs().maxCoeff();
    qInfo("the CSV's estimates differ from the \"Raw:\" session's by %.3g sigma at most", moved);
    QVERIFY(moved < 1e-9);
  }

  void aLostPortKeepsTheDataAndGivesThePartialResult() {
    // The unit is unplugged 60 % into the session: the samples so far stay in the
    // folder, and the result on them comes, marked partial. Before, the session ended
    // with neither, and said "File exists".
    Pty pty;
    QVERIFY(pty.isOpen());
    const SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    QTemporaryDir dir;
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(spec);
    QVERIFY(controller.plan());
    double finalStill = 0.0;
    const std::vector<ImuSample> samples = operatorLog(spec, *controller.session().plan(), finalStill);
    const long long sent = static_cast<long long>(samples.size() * 3 / 5);
    std::string text = logHeaderLine();
    for (long long k = 0; k < sent; ++k) appendLogLine(text, samples[std::size_t(k)]);
    QStringList problems;
    connect(&controller, &SessionController::problem, [&](const QString& m) { problems << m; });
    QVERIFY(controller.start(std::make_unique<SerialSource>(pty.name(), 115200, spec), std::nullopt));
    Feeder feeder(pty, QByteArray::fromStdString(text));
    feeder.start(std::numeric_limits<qint64>::max());
    QTRY_COMPARE_WITH_TIMEOUT(controller.status().counters.samples, sent, 60000);
    pty.closeMaster();
    QTRY_VERIFY_WITH_TIMEOUT(controller.result().has_value(), 60000);
    QCOMPARE(controller.session().state(), SessionState::Stopped);
    QVERIFY(controller.resultIsPartial());
    QVERIFY(!controller.result()->run.failed);
    QVERIFY(QFile::exists(sessionFile(controller.folder(), session_files::kPartialResult)));
    qInfo("%s", qPrintable(problems.join(QStringLiteral(" | "))));
    QVERIFY(problems.filter(QStringLiteral("the port went away")).size() == 1);
    QVERIFY(problems.filter(QStringLiteral("File exists")).isEmpty());
    const SavedSession saved = openSessionFolder(controller.folder());
    QCOMPARE(static_cast<long long>(saved.samples.size()), sent);
  }

  void stallsRejectedLinesAndLongLinesShowInTheStatus() {
    Pty pty;
    QVERIFY(pty.isOpen());
    const SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    QTemporaryDir dir;
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(spec);
    QVERIFY(controller.plan());
    double finalStill = 0.0;
    const std::vector<ImuSample> samples = operatorLog(spec, *controller.session().plan(), finalStill);
    std::string text = logHeaderLine();
    for (std::size_t k = 0; k < 200; ++k) appendLogLine(text, samples[k]);
    QVERIFY(controller.start(std::make_unique<SerialSource>(pty.name(), 115200, spec), std::nullopt));
    Feeder good(pty, QByteArray::fromStdString(text));
    good.start(std::numeric_limits<qint64>::max());
    QTRY_COMPARE_WITH_TIMEOUT(controller.status().counters.samples, 200LL, 30000);

    // Nothing comes: after 2 s the status says so.
    QTRY_VERIFY_WITH_TIMEOUT(controller.status().counters.stalledFor > SerialSource::kStallSeconds, 10000);
    QVERIFY2(lostText(controller.status()).contains(QStringLiteral("; no samples for ")),
             qPrintable(lostText(controller.status())));

    // Only lines that are rejected: the status follows every one (it stopped updating).
    QSignalSpy shown(&controller, &SessionController::statusChanged);
    Feeder rejected(pty, QByteArray("garbage,1,2\n").repeated(50));
    rejected.start(std::numeric_limits<qint64>::max());
    QTRY_COMPARE_WITH_TIMEOUT(controller.status().counters.garbledLines, 50LL, 30000);
    QVERIFY(shown.count() >= 1);
    QCOMPARE(shown.last().first().value<SessionStatus>().counters.garbledLines, 50LL);

    // A line of 1 MB is one garbled line, not 256 (one per 4 kB chunk).
    Feeder longLine(pty, QByteArray(1 << 20, 'x') + "\n");
    longLine.start(std::numeric_limits<qint64>::max());
    QTRY_VERIFY_WITH_TIMEOUT(longLine.done(), 30000);
    QTRY_COMPARE_WITH_TIMEOUT(controller.status().counters.garbledLines, 51LL, 30000);
    QTest::qWait(200);
    QCOMPARE(controller.status().counters.garbledLines, 51LL);
    QCOMPARE(controller.status().counters.samples, 200LL);
    controller.stop();
  }
};

QTEST_GUILESS_MAIN(TestSerialSource)
#include "test_serial_source.moc"
