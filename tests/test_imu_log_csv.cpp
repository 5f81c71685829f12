// The IMU log CSV reader and writer (DESIGN.md sections 9 and 11).

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>
#include <limits>
#include <random>

#include "imucal/io/atomic_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_limits.h"
#include "imucal/model/units.h"
#include "test_support.h"

using imucal::ImuSample;
using imucal::SensorSpec;
using namespace imucal::io;
namespace units = imucal::units;

namespace {

const QByteArray kHeader = "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n";

/// A still row at time `t` (text, so that the test says exactly what the file holds).
QByteArray row(const char* t) { return QByteArray(t) + ",0.001,0.002,0.003,0.1,0.2,9.8\n"; }

QString warningsText(const ImuLog& log) {
  QStringList lines;
  for (const std::string& w : log.warnings) lines << QString::fromStdString(w);
  return lines.join(QLatin1Char('\n'));
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// A log read by streamImuLog, its visited samples gathered.
ImuLog streamed(const std::string& path, const SensorSpec& spec) {
  std::vector<ImuSample> samples;
  ImuLog log = streamImuLog(path, spec, [&samples](const ImuSample& s) { samples.push_back(s); });
  if (!log.samples.empty()) qFatal("a streamed log holds samples");
  log.samples = std::move(samples);
  return log;
}

/// `count` rows at 100 Hz with a time column or a counter, a gap after every
/// `gapEvery` rows and a saturated gyro sample (300 deg/s range) every 97.
QByteArray longLog(int count, int gapEvery, bool counter) {
  QByteArray content = counter ? "sample,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n"
                               : "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n";
  int k = 0;
  for (int i = 0; i < count; ++i, ++k) {
    if (i > 0 && i % gapEvery == 0) k += 2;
    content += counter ? QByteArray::number(k) : QByteArray::number(k * 0.01, 'g', 12);
    content += i % 97 == 5 ? ",299.9," : ",0.5,";
    content += QByteArray::number(0.01 * (i % 7)) + ",-0.3,0.001,0.002,1.0001\n";
  }
  return content;
}

}  // namespace

class TestImuLogCsv : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;


 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void rejectsMalformedLogs_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");

    const QByteArray rows = row("0") + row("0.01");
    QTest::newRow("missing column")
        << QByteArray("t_s,gx_rad_s,gy_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n0,0,0,0.1,0.2,9.8\n") << 1
        << ""
        << "missing column gz (gz_rad_s, gz_deg_s or gz_counts)";
    QTest::newRow("missing time column")
        << QByteArray("gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n0,0,0,0.1,0.2,9.8\n")
        << 1 << ""
        << "missing time column (t_s, t_ms, t_us or sample)";
    QTest::newRow("unknown gyro unit")
        << QByteArray("# a comment\nt_s,gx_furlong,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n")
        << 2 << "gx_furlong"
        << "unknown unit 'furlong' in column 'gx_furlong'; expected rad_s, deg_s or counts";
    QTest::newRow("unknown accel unit")
        << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_ft_s2,az_m_s2\n") << 1
        << "ay_ft_s2"
        << "unknown unit 'ft_s2' in column 'ay_ft_s2'; expected m_s2, g or counts";
    QTest::newRow("unknown time unit")
        << QByteArray("t_min,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n") << 1 << "t_min"
        << "unknown unit 'min' in column 't_min'; expected s, ms or us";
    QTest::newRow("two time columns")
        << QByteArray("t_s,sample,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n") << 1
        << "sample"
        << "a second time column: 't_s' and 'sample'";
    QTest::newRow("two gx columns")
        << QByteArray("t_s,gx_rad_s,gx_deg_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n") << 1
        << "gx_deg_s"
        << "a second gx column: 'gx_rad_s' and 'gx_deg_s'";
    QTest::newRow("NaN") << kHeader + row("0") + "0.01,0.001,nan,0.003,0.1,0.2,9.8\n"
                         << 3 << "gy_rad_s"
                         << "not a finite number: 'nan'";
    QTest::newRow("infinity") << kHeader + row("0") + "0.01,0.001,0.002,0.003,0.1,0.2,-inf\n"
                              << 3 << "az_m_s2"
                              << "not a finite number: '-inf'";
    QTest::newRow("text in a number") << kHeader + rows + "0.02,0.001,0.002,0.003,0.1,abc,9.8\n"
                                      << 4 << "ay_m_s2"
                                      << "not a number: 'abc'";
    QTest::newRow("text after a number")
        << kHeader + row("0") + "0.01,0.001,0.002,0.003,0.1,0.2,9.8 g\n"
        << 3 << "az_m_s2"
        << "not a number: '9.8 g'";
    QTest::newRow("number out of range") << kHeader + "0,1e999,0.002,0.003,0.1,0.2,9.8\n"
                                         << 2 << "gx_rad_s"
                                         << "number out of range: '1e999'";
    QTest::newRow("time jump of 1e17 s") << kHeader + rows + row("1e17") << 4 << "t_s"
                                         << "out of range: '1e17': the value must lie between -1e+12 and 1e+12 s";
    QTest::newRow("1e308 in a g column")
        << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_g,ay_g,az_g\n0,0,0,0,0,0,1\n0.01,0,0,0,0,0,1e308\n") << 3
        << "az_g"
        << "out of range: '1e308': the value must lie between -100000 and 100000 m/s^2";
    QTest::newRow("1e200 rad/s") << kHeader + "0,1e200,0.002,0.003,0.1,0.2,9.8\n" << 2 << "gx_rad_s"
                                 << "out of range: '1e200'";
    QTest::newRow("counter beyond the limit")
        << "sample,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n" + row("1") + row("4e15") << 3 << "sample"
        << "out of range: '4e15': the value must lie between -1e+12 and 1e+12 samples";
    QTest::newRow("sample rate beyond the limit") << kHeader + row("0") + row("1e-9") + row("2e-9") << 1 << "t_s"
                                                  << "a sample rate above the limit of 100000 Hz";
    QTest::newRow("too many columns") << "t_s," + QByteArray("x,").repeated(300) + "gx_rad_s\n" << 1 << ""
                                      << "302 columns, more than the limit of 256";
    QTest::newRow("a line over the limit") << kHeader + row("0") + "# " + QByteArray(70000, 'c') + "\n" + row("0.01")
                                           << 3 << ""
                                           << "line longer than 65536 bytes, the limit of a line";
    QTest::newRow("comments over the limit")
        << kHeader + row("0") + QByteArray("# " + QByteArray(60000, 'c') + "\n").repeated(18) + row("0.01") << 20 << ""
        << "more than 1048576 bytes of comments, the limit of a log";
    QTest::newRow("a last line over the limit") << kHeader + row("0") + QByteArray(70000, '1') << 3 << ""
                                                << "line longer than 65536 bytes";
    QTest::newRow("empty field") << kHeader + "0, ,0.002,0.003,0.1,0.2,9.8\n"
                                 << 2 << "gx_rad_s"
                                 << "empty field";
    QTest::newRow("backward timestamp")
        << kHeader + rows + row("0.005") << 4 << "t_s"
        << "timestamp goes backward: 0.005 s after 0.01 s on line 3";
    QTest::newRow("repeated timestamp") << kHeader + rows + row("0.01") << 4 << "t_s"
                                        << "repeated timestamp: 0.01 s as on line 3";
    const QByteArray counterHeader = "sample,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n";
    QTest::newRow("backward counter")
        << counterHeader + row("5") + row("6") + row("4") << 4 << "sample"
        << "sample counter goes backward: 4 after 6 on line 3";
    QTest::newRow("repeated counter")
        << counterHeader + row("5") + row("6") + row("6") << 4 << "sample"
        << "repeated sample counter: 6 as on line 3";
    QTest::newRow("fractional counter") << counterHeader + row("5") + row("5.5") << 3 << "sample"
                                        << "a sample counter must be a whole number";
    QTest::newRow("empty file") << QByteArray() << 0 << ""
                                << "empty file: no header";
    QTest::newRow("blank lines only") << QByteArray("\n  \n\r\n") << 0 << ""
                                      << "empty file: no header";
    QTest::newRow("comments only") << QByteArray("# one\n# two\n") << 0 << ""
                                   << "no header: the file holds only comments";
    QTest::newRow("header only") << "# one\n" + kHeader << 2 << ""
                                 << "no samples after the header";
    QTest::newRow("truncated last line") << kHeader + row("0") + "0.01,0.001,0.002,0.003" << 3 << ""
                                         << "truncated line: file ends after 4 of 7 fields";
    QTest::newRow("short line") << kHeader + "0,0.001,0.002,0.003\n" + row("0.01") << 2 << ""
                                << "wrong number of fields: 4, the header has 7";
    QTest::newRow("long line") << kHeader + row("0") + "0.01,1,2,3,4,5,6,7\n"
                               << 3 << ""
                               << "wrong number of fields: 8, the header has 7";
    QTest::newRow("gyro counts without raw scale")
        << QByteArray("t_s,gx_rad_s,gy_counts,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n") + rows << 1
        << "gy_counts"
        << "needs raw.gyro_deg_s_per_count (for axis y)";
    QTest::newRow("accel counts without raw scale")
        << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_counts,ay_m_s2,az_m_s2\n") + rows << 1
        << "ax_counts"
        << "needs raw.accel_mg_per_count (for axis x)";
    QTest::newRow("g in an m_s2 column")
        << "# c\n" + kHeader + "0,0,0,0,0.01,0.02,1.0\n0.01,0,0,0,0.01,0.02,0.99\n"
        << 2 << "ax_m_s2"
        << "accelerometer norm is about 1.0: column ax_m_s2 says m/s^2 but the values look like g";
    QTest::newRow("m_s2 in a g column")
        << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_g,ay_g,az_g\n0,0,0,0,0.1,0.2,9.79\n") << 1
        << "ax_g"
        << "accelerometer norm is about 9.8: column ax_g says g but the values look like m/s^2";
  }

  void rejectsMalformedLogs() {
    QFETCH(QByteArray, content);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const std::string path = dir_.write(QStringLiteral("malformed.csv"), content);
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(path, SensorSpec::defaults()), line, field, reason);
    IMUCAL_VERIFY_INPUT_ERROR(streamImuLog(path, SensorSpec::defaults(), [](const ImuSample&) {}), line, field, reason);
  }

  void readsALineAtTheLimit() {
    // 65536 bytes before the line break: CR LF, the last line, and the widest comment.
    const QByteArray comment = "#" + QByteArray(65535, 'c');
    const std::string path = dir_.write(QStringLiteral("at-limit.csv"),
                                        comment + "\r\n" + kHeader + row("0") + "0.01," + QByteArray(65506, '0') +
                                            "1,0.002,0.003,0.1,0.2,9.8");
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    QCOMPARE(log.comments.front().size(), std::size_t{65535});
    QCOMPARE(log.samples.size(), std::size_t{2});
    QCOMPARE(log.samples[1].gyro.x(), 1.0);
  }

  void refusesAHugeLineWithoutHoldingIt() {
    // 64 MiB without a line break: refused on line 1 after the first 64 KiB.
    QFile file(QString::fromStdString(dir_.path(QStringLiteral("one-line.csv"))));
    QVERIFY(file.open(QIODevice::WriteOnly));
    const QByteArray block(1 << 20, ',');
    for (int i = 0; i < 64; ++i) QCOMPARE(file.write(block), qint64(block.size()));
    file.close();
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(file.fileName().toStdString(), SensorSpec::defaults()), 1, "",
                              "line longer than 65536 bytes");
  }

  void ignoresAByteOrderMark_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<int>("comments");
    QTest::newRow("before a comment") << "\xEF\xBB\xBF# made by a spreadsheet\n" + kHeader + row("0") + row("0.01") << 1;
    QTest::newRow("before the header") << "\xEF\xBB\xBF" + kHeader + row("0") + row("0.01") << 0;
  }

  void ignoresAByteOrderMark() {
    QFETCH(QByteArray, content);
    QFETCH(int, comments);
    const ImuLog log = readImuLog(dir_.write(QStringLiteral("bom.csv"), content), SensorSpec::defaults());
    QCOMPARE(log.comments.size(), std::size_t(comments));
    if (comments > 0) QCOMPARE(QString::fromStdString(log.comments.front()), QStringLiteral("made by a spreadsheet"));
    QCOMPARE(log.samples.size(), std::size_t{2});
  }

  void rejectsACounterWithoutASampleRate() {
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 0.0;
    const std::string path =
        dir_.write(QStringLiteral("counter-no-rate.csv"),
                "sample,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n" + row("1"));
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(path, spec), 1, "sample",
                              "a sample counter needs the spec's sample_rate_hz");
  }

  void reportsTheFileInTheMessage() {
    const std::string path = dir_.write(QStringLiteral("nan.csv"), kHeader + "0,nan,0,0,0,0,9.8\n");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(path, SensorSpec::defaults()), 2, "gx_rad_s", "finite");
    try {
      readImuLog(path, SensorSpec::defaults());
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.what()),
               QString::fromStdString(path + ":2: gx_rad_s: not a finite number: 'nan'"));
    }
  }

  void rejectsAMissingFile() {
    IMUCAL_VERIFY_INPUT_ERROR(
        readImuLog(dir_.path(QStringLiteral("none.csv")), SensorSpec::defaults()),
        0, "", "cannot read");
  }

  void readsUnitsCommentsAndSpaces() {
    const std::string path =
        dir_.write(QStringLiteral("units.csv"),
                "# first comment\r\n#second\r\n"
                "t_s, gx_deg_s ,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g,temp_c\r\n"
                "0.5, 1.5 ,-2,+3,0.01,-0.02,1.0,25.1\r\n"
                "\r\n"
                "0.51,0,0,0,0,0,1,25.2");  // the last line without a line break is complete
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    QCOMPARE(log.file, path);
    QCOMPARE(log.comments, (std::vector<std::string>{"first comment", "second"}));
    QCOMPARE(log.samples.size(), std::size_t{2});
    QCOMPARE(log.samples[0].t, 0.5);
    QCOMPARE(log.samples[0].gyro, Eigen::Vector3d(1.5, -2.0, 3.0) * units::kDegPerSecond);
    QCOMPARE(log.samples[0].accel, Eigen::Vector3d(0.01, -0.02, 1.0) * units::kG);
    QCOMPARE(log.samples[1].t, 0.51);
    QVERIFY(std::abs(log.sampleRate - 100.0) < 1e-9);
    QCOMPARE(warningsText(log), QStringLiteral("line 3: ignored columns: 'temp_c'"));
  }

  void readsTimeInMillisecondsAndMicroseconds_data() {
    QTest::addColumn<QByteArray>("timeColumn");
    QTest::addColumn<QByteArray>("step");
    QTest::newRow("ms") << QByteArray("t_ms") << QByteArray("2.5");
    QTest::newRow("us") << QByteArray("t_us") << QByteArray("2500");
  }

  void readsTimeInMillisecondsAndMicroseconds() {
    QFETCH(QByteArray, timeColumn);
    QFETCH(QByteArray, step);
    const QByteArray header = timeColumn + kHeader.mid(3);
    const std::string path =
        dir_.write(QStringLiteral("time.csv"), header + row("0") + row(step.constData()));
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    QVERIFY(std::abs(log.samples[1].t - 0.0025) < 1e-15);
    QVERIFY(std::abs(log.sampleRate - 400.0) < 1e-9);
  }

  void readsASampleCounter() {
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 200.0;
    const QByteArray header = "sample,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n";
    const std::string path =
        dir_.write(QStringLiteral("counter.csv"), header + row("100") + row("101") + row("105"));
    const ImuLog log = readImuLog(path, spec);
    QCOMPARE(log.sampleRate, 200.0);
    QCOMPARE(log.samples.size(), std::size_t{3});
    QCOMPARE(log.samples[0].t, 0.0);
    QCOMPARE(log.samples[1].t, 0.005);
    QCOMPARE(log.samples[2].t, 0.025);
    QCOMPARE(warningsText(log), QStringLiteral("line 4: gap of 3 samples (0.015 s)"));
  }

  void readsAPreambleAndNumberedRows() {
    // A logger's metadata before the header, no time column: the rows at the spec's rate.
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 50.0;
    spec.log.preambleLines = 2;
    spec.log.timeFromRows = true;
    const QByteArray content = "Fs,50\nWaiting time,3\ngx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n"
                               "0.1,0,0,0,0,9.8\n0.2,0,0,0,0,9.8\n# a comment\n0.3,0,0,0,0,9.8\n";
    const ImuLog log = readImuLog(dir_.write(QStringLiteral("numbered.csv"), content), spec);
    QCOMPARE(log.samples.size(), std::size_t{3});
    QCOMPARE(log.samples[1].t, 0.02);
    QCOMPARE(log.samples[2].t, 0.04);
    QCOMPARE(log.samples[2].gyro.x(), 0.3);
    QCOMPARE(log.comments, (std::vector<std::string>{"Fs,50", "Waiting time,3", "a comment"}));
    QCOMPARE(log.sampleRate, 50.0);
  }

  void rejectsAMisfitPreambleOrTime() {
    SensorSpec spec = SensorSpec::defaults();
    spec.log.preambleLines = 3;
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(dir_.write(QStringLiteral("short-preamble.csv"), "Fs,100\n# only\n"), spec),
                              2, "", "the file ends within its 3 preamble lines (log.preamble_lines)");
    spec.log.preambleLines = 0;
    spec.log.timeFromRows = true;
    IMUCAL_VERIFY_INPUT_ERROR(
        readImuLog(dir_.write(QStringLiteral("rows-with-time.csv"),
                              "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n0,0,0,0,0,0,9.8\n"),
                   spec),
        1, "t_s", "a time column, where the spec's log.time is \"rows\"");
  }

  void readsRawCounts() {
    SensorSpec spec = SensorSpec::defaults();
    spec.raw.gyroScale = Eigen::Vector3d::Constant(0.01 * units::kDegPerSecond);
    spec.raw.gyroOffset = Eigen::Vector3d(10, 20, 30);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kMilliG);
    spec.raw.accelOffset = Eigen::Vector3d(0, 0, -5);
    const std::string path =
        dir_.write(QStringLiteral("counts.csv"),
                "t_s,gx_counts,gy_counts,gz_counts,ax_counts,ay_counts,az_counts\n"
                "0,110,20,-70,0,-500,995\n");
    const ImuLog log = readImuLog(path, spec);
    const double dps = units::kDegPerSecond;
    QCOMPARE(log.samples[0].gyro, Eigen::Vector3d(100 * 0.01 * dps, 0.0, -100 * 0.01 * dps));
    QCOMPARE(log.samples[0].accel,
             Eigen::Vector3d(0.0, -500 * units::kMilliG, 1000 * units::kMilliG));
  }

  void readsMotionCalRawRecords() {
    // An Arduino sketch for MotionCal: no header, "Raw:" records of whole counts
    // (accelerometer, gyro, magnetometer), its other records between them.
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 50.0;
    spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDegPerSecond / 16.0);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kG / 8192.0);
    const QByteArray content = "# from a serial monitor\nRaw:0,0,8192,16,-32,0,-312,45,870\n"
                               "Uni:0.00,0.00,9.81,0.0175,-0.0349,0.0000,-31.2,4.5,87.0\n"
                               "Raw: 1, -1 ,8190,0,0,48,-311,44,871\n";
    const ImuLog log = readImuLog(dir_.write(QStringLiteral("motioncal.txt"), content), spec);
    QCOMPARE(log.samples.size(), std::size_t{2});
    QCOMPARE(log.samples[1].t, 0.02);
    QCOMPARE(log.samples[0].accel, Eigen::Vector3d(0.0, 0.0, units::kG));
    QCOMPARE(log.samples[0].gyro, Eigen::Vector3d(units::kDegPerSecond, -2.0 * units::kDegPerSecond, 0.0));
    QCOMPARE(log.samples[1].accel.y(), -units::kG / 8192.0);
    QCOMPARE(log.samples[1].gyro.z(), 3.0 * units::kDegPerSecond);
    QCOMPARE(log.sampleRate, 50.0);
    QCOMPARE(warningsText(log), QStringLiteral("line 3: 1 record other than \"Raw:\" skipped (the first on this line)"));
  }

  void readsHeaderlessLinesInTheSpecsColumns_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("commas") << QByteArray("0,-10,4100,160,0,0\n-2,-12,4090,150,1,0\n");
    QTest::newRow("spaces and tabs") << QByteArray("  0 -10   4100\t160 0 0\n-2\t-12 4090 150 1 0  \n");
  }

  void readsHeaderlessLinesInTheSpecsColumns() {
    QFETCH(QByteArray, content);
    SensorSpec spec = SensorSpec::defaults();
    spec.log.header = "ax_counts,ay_counts,az_counts,gx_counts,gy_counts,gz_counts";
    spec.log.timeFromRows = true;
    spec.raw.gyroScale = Eigen::Vector3d::Constant(0.01 * units::kDegPerSecond);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kG / 4096.0);
    const ImuLog log = readImuLog(dir_.write(QStringLiteral("headerless.txt"), content), spec);
    QCOMPARE(log.samples.size(), std::size_t{2});
    QCOMPARE(log.samples[1].t, 0.01);
    QCOMPARE(log.samples[0].gyro.x(), 160 * 0.01 * units::kDegPerSecond);
    QCOMPARE(log.samples[1].accel, Eigen::Vector3d(-2.0, -12.0, 4090.0) * (units::kG / 4096.0));
    QVERIFY(log.warnings.empty());
  }

  void rejectsRawRecordsAndHeaderlessLinesThatDoNotFit() {
    SensorSpec spec = SensorSpec::defaults();
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(dir_.write(QStringLiteral("raw-no-scale.txt"), "\nRaw:0,0,8192,16,-32,0,1,2,3\n"), spec),
                              2, "ax_counts", "a column in counts needs raw.accel_mg_per_count (for axis x) in the spec");
    spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDegPerSecond / 16.0);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kG / 8192.0);
    IMUCAL_VERIFY_INPUT_ERROR(
        readImuLog(dir_.write(QStringLiteral("raw-short.txt"), "Raw:0,0,8192,16,-32,0,1,2,3\nRaw:0,0,8192,16,-32,0\n"), spec),
        2, "", "wrong number of fields: 6, a \"Raw:\" record has 9 (ax, ay, az, gx, gy, gz, mx, my, mz)");
    spec.log.header = "t_ms,gx_counts,gy_counts,gz_counts,ax_counts,ay_counts,az_counts";
    IMUCAL_VERIFY_INPUT_ERROR(
        readImuLog(dir_.write(QStringLiteral("headerless-short.txt"), "0 1 2 3 4 5 8192\n10 1 2 3 4 5\n"), spec), 2, "",
        "wrong number of fields: 6, the spec's log.header has 7");
    spec.log.header = "gx_counts,gy_counts,gz_counts,ax_counts,ay_counts,az_counts";
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(dir_.write(QStringLiteral("headerless-no-time.txt"), "1 2 3 4 5 8192\n"), spec), 0,
                              "log.header", "missing time column (t_s, t_ms, t_us or sample)");
  }

  void refusesCountsScaledToMetresPerSecondSquared() {
    // A raw scale ten times too large (m/s^2 per count taken for mg per count): the
    // norm is 10 g, which the log would be written back as and then refused.
    SensorSpec spec = SensorSpec::defaults();
    spec.raw.gyroScale = Eigen::Vector3d::Constant(0.01 * units::kDegPerSecond);
    spec.raw.accelScale = Eigen::Vector3d::Constant(10.0 * units::kMilliG);
    const std::string path = dir_.write(QStringLiteral("counts10.csv"),
                                        "t_s,gx_counts,gy_counts,gz_counts,ax_counts,ay_counts,az_counts\n"
                                        "0,0,0,0,0,0,981\n0.01,0,0,0,0,0,981\n");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLog(path, spec), 1, "ax_counts",
                              "accelerometer norm is about 9.8 g with raw.accel_mg_per_count: the scale gives m/s^2 "
                              "where it should give g");
  }

  void mapsTheSpecsColumnNames() {
    SensorSpec spec = SensorSpec::defaults();
    spec.log.columns = {{"Time", "t_s"},       {"GyroX", "gx_deg_s"}, {"GyroY", "gy_deg_s"},
                       {"GyroZ", "gz_deg_s"}, {"AccX", "ax_m_s2"},   {"AccY", "ay_m_s2"},
                       {"AccZ", "az_m_s2"}};
    const std::string path = dir_.write(QStringLiteral("mapped.csv"),
                                     "Time,GyroX,GyroY,GyroZ,AccX,AccY,AccZ,Status\n"
                                     "1.0,90,0,0,0,0,9.81,ok\n");
    const ImuLog log = readImuLog(path, spec);
    QCOMPARE(log.samples[0].gyro.x(), 90 * units::kDegPerSecond);
    QCOMPARE(log.samples[0].accel.z(), 9.81);
    QCOMPARE(warningsText(log), QStringLiteral("line 1: ignored columns: 'Status'"));
  }

  // The line-level API that readImuLog is built on (and the serial source uses).

  void headerLineMapsForeignNamesAndCounts() {
    SensorSpec spec = SensorSpec::defaults();
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kMilliG);
    spec.raw.accelOffset = Eigen::Vector3d(0, 0, -5);
    spec.log.columns = {{"Counter", "sample"}, {"AccX", "ax_counts"}, {"AccY", "ay_counts"},
                       {"AccZ", "az_counts"}};
    const LogLayout layout =
        parseLogHeader("Counter, Status ,gz_rad_s,gy_rad_s,gx_rad_s,AccX,AccY,AccZ", spec, "stream", 7);
    QCOMPARE(layout.headerLine, 7);
    QCOMPARE(layout.columns.size(), std::size_t(8));
    QCOMPARE(layout.time, 0);
    QVERIFY(layout.counter());
    QCOMPARE(layout.gyro, (std::array<int, 3>{4, 3, 2}));
    QCOMPARE(layout.accel, (std::array<int, 3>{5, 6, 7}));
    const LogColumn& az = layout.columns[7];
    QCOMPARE(az.name, std::string("AccZ"));
    QCOMPARE(az.canonical, std::string("az_counts"));
    QCOMPARE(az.quantity, LogQuantity::Accel);
    QCOMPARE(az.axis, 2);
    QCOMPARE(az.scale, units::kMilliG);
    QCOMPARE(az.offset, -5.0);
    QCOMPARE(layout.ignoredColumns(), std::vector<std::string>{"Status"});
    QVERIFY(!layout.units().gyroDegPerSecond);
    QVERIFY(layout.units().accelG);  // counts are in the raw scale's units

    const ImuSample sample = parseLogRow(layout, "42,ok,0.3,0.2,0.1,0,-500,995", "stream", 8);
    QCOMPARE(sample.t, 42.0);  // a counter as written
    QCOMPARE(sample.gyro, Eigen::Vector3d(0.1, 0.2, 0.3));
    QCOMPARE(sample.accel, Eigen::Vector3d(0.0, -500 * units::kMilliG, 1000 * units::kMilliG));
  }

  void headerLineErrorNamesFileLineAndColumn() {
    const SensorSpec spec = SensorSpec::defaults();  // no raw scale
    const auto error = imucal::io::testing::inputErrorOf(
        [&] { parseLogHeader("t_s,gx_counts,gy_rad_s,gz_rad_s,ax_g,ay_g,az_g", spec, "stream", 3); });
    QVERIFY(error);
    QCOMPARE(error->file(), std::string("stream"));
    QCOMPARE(error->line(), 3);
    QCOMPARE(error->field(), std::string("gx_counts"));
  }

  void garbledRowThrowsWithItsLine_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<bool>("endsFile");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("text in a number") << QByteArray("0.01,0.001,x2,0.003,0.1,0.2,9.8") << false << "gy_rad_s"
                                      << "not a number: 'x2'";
    QTest::newRow("not finite") << QByteArray("0.01,0.001,0.002,0.003,0.1,inf,9.8") << false << "ay_m_s2"
                                << "not a finite number: 'inf'";
    QTest::newRow("a field short") << QByteArray("0.01,0.001,0.002,0.003,0.1,0.2") << false << ""
                                   << "wrong number of fields: 6, the header has 7";
    QTest::newRow("cut off at the end of a file") << QByteArray("0.01,0.001,0.002") << true << ""
                                                  << "truncated line: file ends after 3 of 7 fields";
  }

  void garbledRowThrowsWithItsLine() {
    QFETCH(QByteArray, text);
    QFETCH(bool, endsFile);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const SensorSpec spec = SensorSpec::defaults();
    const LogLayout layout = parseLogHeader(kHeader.trimmed().toStdString(), spec, "log.csv", 1);
    const auto error = imucal::io::testing::inputErrorOf(
        [&] { parseLogRow(layout, text.toStdString(), "log.csv", 12, endsFile); });
    QVERIFY(error);
    QCOMPARE(error->line(), 12);
    QCOMPARE(QString::fromStdString(error->field()), field);
    QCOMPARE(QString::fromStdString(error->reason()), reason);
  }

  // streamImuLog gives what readImuLog does: every sample bit for bit, the comments, the
  // units, the rate and the warnings, for logs shorter and longer than its head.
  void streamingReadsAsTheWholeFile_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QByteArray>("specHeader");  // the spec's log.header; empty: none
    QTest::newRow("gaps") << kHeader + row("0") + row("0.01") + row("0.02") + row("0.09") + row("0.1") << QByteArray();
    QTest::newRow("longer than the head") << "# a comment\n" + longLog(10000, 900, false) << QByteArray();
    QTest::newRow("counter, longer than the head") << longLog(9000, 700, true) << QByteArray();
    QTest::newRow("many gaps") << longLog(3000, 11, false) << QByteArray();
    QTest::newRow("raw records") << QByteArray("Raw:1,2,8192,16,-16,0,5,6,7\nUni:1,2,3\nRaw:3,4,8190,17,-15,1,5,6,7\n")
                                 << QByteArray();
    QTest::newRow("headerless") << QByteArray("0 0.1 0.2 0.3 0 0 1\n0.01 0.1 0.2 0.3 0 0 1\n0.03 0.1 0.2 0.3 0 0 1\n")
                                << QByteArray("t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g");
  }

  void streamingReadsAsTheWholeFile() {
    QFETCH(QByteArray, content);
    QFETCH(QByteArray, specHeader);
    SensorSpec spec = SensorSpec::defaults();
    spec.gyro.range = 300.0 * units::kDegPerSecond;
    spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDegPerSecond / 16.0);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kG / 8192.0);
    if (!specHeader.isEmpty()) spec.log.header = specHeader.toStdString();
    const std::string path = dir_.write(QStringLiteral("streamed.csv"), content);
    const ImuLog whole = readImuLog(path, spec), stream = streamed(path, spec);
    QCOMPARE(stream.samples.size(), whole.samples.size());
    for (std::size_t i = 0; i < whole.samples.size(); ++i) {
      const ImuSample &a = stream.samples[i], &b = whole.samples[i];
      QVERIFY(sameBits(a.t, b.t));
      for (int k = 0; k < 3; ++k) QVERIFY(sameBits(a.gyro(k), b.gyro(k)) && sameBits(a.accel(k), b.accel(k)));
    }
    QCOMPARE(stream.comments, whole.comments);
    QCOMPARE(stream.units.gyroDegPerSecond, whole.units.gyroDegPerSecond);
    QCOMPARE(stream.units.accelG, whole.units.accelG);
    QCOMPARE(stream.sampleRate, whole.sampleRate);
    QCOMPARE(warningsText(stream), warningsText(whole));
    QVERIFY(!whole.warnings.empty() || whole.samples.size() < 10);
  }

  // Past the head, the streamed samples reach the visitor as they are read: a row
  // refused there throws with its line, after the rows before it were seen.
  void streamingRefusesALateRowWithItsLine() {
    QByteArray content = longLog(5000, 100000, false);
    content += "49.99,0.5,0.1,-0.3,0.001,0.002\n";  // a field short, on line 5002
    const std::string path = dir_.write(QStringLiteral("late.csv"), content);
    std::size_t seen = 0;
    IMUCAL_VERIFY_INPUT_ERROR(streamImuLog(path, SensorSpec::defaults(), [&seen](const ImuSample&) { ++seen; }), 5002,
                              "", "wrong number of fields: 6, the header has 7");
    QCOMPARE(seen, std::size_t{5000});
  }

  void warnsAboutTimeGaps() {
    QByteArray content = kHeader;
    for (const char* t : {"0", "0.01", "0.02", "0.03", "0.09", "0.1", "0.11", "0.13"})
      content += row(t);
    const ImuLog log =
        readImuLog(dir_.write(QStringLiteral("gaps.csv"), content), SensorSpec::defaults());
    QCOMPARE(log.samples.size(), std::size_t{8});
    QCOMPARE(warningsText(log), QStringLiteral("line 6: gap of 5 samples (0.05 s)\n"
                                               "line 9: gap of 1 sample (0.01 s)"));
  }

  void summarisesManyGaps() {
    QByteArray content = kHeader;
    for (int i = 0; i < 62; ++i)  // every fourth sample missing: 15 gaps
      if (i % 4 != 3) content += row(QByteArray::number(i * 0.01).constData());
    const ImuLog log =
        readImuLog(dir_.write(QStringLiteral("many-gaps.csv"), content), SensorSpec::defaults());
    QCOMPARE(log.warnings.size(), std::size_t{11});
    QCOMPARE(QString::fromStdString(log.warnings.front()),
             QStringLiteral("line 5: gap of 1 sample (0.01 s)"));
    QCOMPARE(QString::fromStdString(log.warnings.back()),
             QStringLiteral("line 35: 5 more gaps not listed, the first on this line; 15 samples "
                            "missing in all"));
  }

  void warnsAboutSaturation() {
    SensorSpec spec = SensorSpec::defaults();
    spec.gyro.range = 300.0 * units::kDegPerSecond;
    spec.accel.range = 2.0 * units::kG;
    QByteArray content = "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n";
    const char* rows[] = {"0,1,2,3,0,0,1",     "0.01,1,2,3,0,0,1",    "0.02,299.8,2,3,0,0,1",
                          "0.03,1,2,3,0,-2,1", "0.04,1,-300,3,0,0,1", "0.05,1,2,3,0,0,1.99"};
    for (const char* r : rows) content += QByteArray(r) + '\n';
    const ImuLog log = readImuLog(dir_.write(QStringLiteral("saturated.csv"), content), spec);
    QCOMPARE(
        warningsText(log),
        QStringLiteral("line 4: 2 gyro samples at or beyond 99.9 % of the range of 300 deg/s "
                       "(the first on this line)\n"
                       "line 5: 1 accelerometer sample at or beyond 99.9 % of the range of 2 g "
                       "(the first on this line)"));
  }

  void roundTripsBitExactly() {
    std::mt19937 random(20240601);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-12, 3);
    std::vector<ImuSample> samples(2000);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t = 12.5 + static_cast<double>(i) / 400.0 + 1e-7 * uniform(random);
      for (int k = 0; k < 3; ++k) {
        samples[i].gyro(k) = uniform(random) * std::pow(10.0, exponent(random));
        samples[i].accel(k) = (k == 2 ? 9.8 : 0.0) + uniform(random) * 0.3;
      }
    }
    samples[7].gyro = Eigen::Vector3d(-0.0, std::numeric_limits<double>::denorm_min(), 0.1);
    samples[8].gyro = Eigen::Vector3d(limits::kGyroRadPerSecond, 1.0 / 3.0, -1e-300);  // the largest it reads
    const std::vector<std::string> comments = {"simulated, seed 20240601", "", "#two hashes"};
    const std::string path = dir_.path(QStringLiteral("roundtrip.csv"));
    writeImuLog(path, samples, comments);
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    QCOMPARE(log.comments, comments);
    QVERIFY(log.warnings.empty());
    QCOMPARE(log.samples.size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      QVERIFY(sameBits(log.samples[i].t, samples[i].t));
      for (int k = 0; k < 3; ++k) {
        QVERIFY2(sameBits(log.samples[i].gyro(k), samples[i].gyro(k)),
                 qPrintable(QString::number(i)));
        QVERIFY(sameBits(log.samples[i].accel(k), samples[i].accel(k)));
      }
    }
  }

  void writesDegreesPerSecondAndG() {
    ImuSample sample;
    sample.gyro = Eigen::Vector3d(10, -20, 30) * units::kDegPerSecond;
    sample.accel = Eigen::Vector3d(0.1, 0.2, 1.0) * units::kG;
    const std::string path = dir_.path(QStringLiteral("deg-g.csv"));
    writeImuLog(path, {sample}, {"units"}, LogUnits{true, true});
    QFile file(QString::fromStdString(path));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(
        file.readAll().startsWith("# units\nt_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n0,10,"));
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    QVERIFY((log.samples[0].gyro - sample.gyro).norm() < 1e-15);
    QVERIFY((log.samples[0].accel - sample.accel).norm() < 1e-14);
  }

  void failedWriteLeavesNoFile() {
    const std::string path = dir_.path(QStringLiteral("no-such-dir/log.csv"));
    try {  // not bad input: the job failed
      writeImuLog(path, {ImuSample{}}, {});
      QFAIL("written into a folder that does not exist");
    } catch (const WriteError& e) {
      QCOMPARE(QString::fromStdString(e.what()),
               QStringLiteral("cannot write %1: no such file or directory").arg(QString::fromStdString(path)));
    }
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
    ImuSample bad;
    bad.gyro.x() = std::numeric_limits<double>::quiet_NaN();
    const std::string badPath = dir_.path(QStringLiteral("nan-out.csv"));
    IMUCAL_VERIFY_INPUT_ERROR(writeImuLog(badPath, {ImuSample{}, bad}, {}), 0, "",
                              "sample 1 is not finite");
    QVERIFY(!QFile::exists(QString::fromStdString(badPath)));
  }

  void readsAnHourAt400HzQuickly() {
    std::vector<ImuSample> samples(3600 * 400);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      samples[i].t = static_cast<double>(i) / 400.0;
      samples[i].gyro =
          Eigen::Vector3d(1e-3, -2e-4, 7.3e-5) * std::sin(0.001 * static_cast<double>(i));
      samples[i].accel = Eigen::Vector3d(0.01, -0.02, 9.80665);
    }
    const std::string path = dir_.path(QStringLiteral("hour.csv"));
    QElapsedTimer timer;
    timer.start();
    writeImuLog(path, samples, {"one hour at 400 Hz"});
    const qint64 writeMs = timer.restart();
    const ImuLog log = readImuLog(path, SensorSpec::defaults());
    const qint64 readMs = timer.elapsed();
    qInfo("1.44 M samples: written in %lld ms, read in %lld ms", writeMs, readMs);
    QCOMPARE(log.samples.size(), samples.size());
    QVERIFY(std::abs(log.sampleRate - 400.0) < 1e-6);
    QVERIFY(log.warnings.empty());
  }
};

QTEST_GUILESS_MAIN(TestImuLogCsv)
#include "test_imu_log_csv.moc"
