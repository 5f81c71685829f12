// The serial source's line parser on its own (garbled lines, lost samples, a counter,
// raw counts, foreign column names, header problems), then the source through a
// pseudo-terminal pair: a planned session's log, written line by line into the master
// side, with 5 % of the lines dropped, cut short or garbled. The session must complete,
// and the counts it shows must be what was injected.
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cerrno>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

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
/// period, with faulty lines.
Stream faultyStream(const SensorSpec& spec, const Plan& plan) {
  RotationSequence script = plan.sequence;
  script.initialStill += 3.0;
  for (Turn& turn : script.turns) turn.dwell += 3.0;
  script.finalStill += 5.0;
  const Trajectory trajectory = buildTrajectory(script, spec, 7);
  SimulationOptions options;
  options.seed = 7;
  ImuSimulator simulator(trajectory, spec, drawTrueErrors(spec, 7), options);
  const double faultsUntil = trajectory.duration() - script.finalStill;
  Stream stream;
  std::string text = "# a unit on a serial line\n" + logHeaderLine();
  std::size_t k = 0;
  ImuSample sample;
  while (simulator.next(sample)) {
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

}  // namespace

class TestSerialSource : public QObject {
  Q_OBJECT

 private slots:
  void parserCountsWhatIsWrong() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    QVERIFY(!parser.parse("# comment"));
    QVERIFY(!parser.parse("t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g"));
    QVERIFY(parser.hasHeader());
    const auto first = parser.parse("0.00,1,0,0,0,0,1\r");
    QVERIFY(first);
    QCOMPARE(first->accel.z(), 9.80665);
    QVERIFY(!parser.parse("0.01,1,0,0,0,0"));    // a field short
    QVERIFY(!parser.parse("0.02,1,0,x,0,0,1"));  // text in a number
    QVERIFY(!parser.parse("0.00,1,0,0,0,0,1"));  // time not after the last
    QVERIFY(parser.parse("0.05,1,0,0,0,0,1"));   // 0.01 .. 0.04 missing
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
    QVERIFY(!parser.parse("Counter,GyrX,GyrY,GyrZ,ax_g,ay_g,az_g,temperature"));
    QVERIFY2(parser.hasHeader(), parser.headerProblem().c_str());
    const auto first = parser.parse("1000,100,0,-50,0,0,1,21.5");
    QVERIFY(first);
    QCOMPARE(first->t, 0.0);
    QVERIFY(std::abs(first->gyro.x() - units::kDeg) < 1e-15);  // 100 counts: 1 deg/s
    QVERIFY(std::abs(first->gyro.z() + 0.5 * units::kDeg) < 1e-15);
    const auto next = parser.parse("1001,0,0,0,0,0,1,21.5");
    QVERIFY(next);
    QCOMPARE(next->t, 1.0 / 200.0);
    QVERIFY(!parser.parse("1001,0,0,0,0,0,1,21.5"));  // the same count again
    QVERIFY(!parser.parse("1002.5,0,0,0,0,0,1,21.5"));  // not a whole count
    const auto later = parser.parse("1005,0,0,0,0,0,1,21.5");  // 1002 .. 1004 missing
    QVERIFY(later);
    QCOMPARE(later->t, 5.0 / 200.0);
    QCOMPARE(parser.garbledLines(), 2LL);
    QCOMPARE(parser.samplesLost(), 3LL);
  }

  void parserSaysWhatIsWrongWithTheHeader() {
    SensorSpec spec;
    spec.sampleRate = 100.0;
    LogLineParser parser(spec);
    QVERIFY(!parser.parse("t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g"));
    QVERIFY(!parser.hasHeader());
    QCOMPARE(QString::fromStdString(parser.headerProblem()), QStringLiteral("missing column az (az_m_s2, az_g or az_counts)"));
    QCOMPARE(parser.garbledLines(), 1LL);
    QVERIFY(!parser.parse("t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g"));  // a later one is taken
    QVERIFY(parser.hasHeader() && parser.headerProblem().empty());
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
};

QTEST_GUILESS_MAIN(TestSerialSource)
#include "test_serial_source.moc"
