// The import of logs without a header line (log_import.h): rows of numbers whose columns
// are guessed by position from their values, and MotionCal's "Raw:" records. Each log is
// written by the test from a hand turn; its guess, through withLogImport, must make
// io::readImuLog read the samples of the CSV with a header that io::writeImuLog writes of
// the same turn. Bad input says what is wrong and on which line.
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/io/imu_log_csv.h"
#include "imucal/model/units.h"
#include "imucal/widgets/log_import.h"
#include "log_import_support.h"

using namespace imucal;
using namespace imucal::widgets;
using namespace imucal::log_import_support;
using Role = LogImport::Role;

namespace {

constexpr int kSamples = 600;

std::vector<int> asInts(const std::vector<Role>& roles) {
  std::vector<int> values;
  for (const Role r : roles) values.push_back(int(r));
  return values;
}

}  // namespace

class TestLogImport : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  QString write(const QString& name, const QString& text) {
    const QString path = dir_.filePath(name);
    if (!writeText(path, text)) qFatal("cannot write %s", qPrintable(path));
    return path;
  }

  /// The log the import of `path` reads, against the samples' CSV.
  void readsAsTheCsv(const QString& path, const LogImport& guess, const SensorSpec& spec,
                     const std::vector<ImuSample>& samples) {
    QVERIFY2(guess.problem.isEmpty(), qPrintable(guess.problem));
    const io::ImuLog imported = io::readImuLog(path.toStdString(), withLogImport(spec, guess));
    compareLogs(imported, readAsCsv(dir_.filePath(QStringLiteral("expected.csv")), samples));
  }

 private slots:
  void spacedRowsWithTimeReadAsTheCsv() {
    // Time in ms, the accelerometer in g, the gyro in deg/s, between spaces and tabs.
    const std::vector<ImuSample> samples = handTurn(kSamples, 100.0);
    std::vector<std::vector<double>> rows;
    for (const ImuSample& s : samples) {
      const Eigen::Vector3d a = s.accel / units::kG, g = s.gyro / units::kDegPerSecond;
      rows.push_back({1000.0 * s.t, a.x(), a.y(), a.z(), g.x(), g.y(), g.z()});
    }
    const QString path = write(QStringLiteral("spaced.txt"), QStringLiteral("# logged by a sketch\n") +
                                                                  rowsText(rows, QStringLiteral(" \t ")));
    const LogImport guess = guessLogImport(path, SensorSpec::defaults());
    QCOMPARE(int(guess.layout), int(LogImport::Layout::Positions));
    QCOMPARE(guess.headerLine, 1);
    QCOMPARE(guess.preambleLines, 0);
    QCOMPARE(int(guess.columns.size()), 7);
    QCOMPARE(guess.columns.front(), QStringLiteral("column 1"));
    QCOMPARE(asInts(guess.roles), asInts({Role::Time, Role::AccelX, Role::AccelY, Role::AccelZ, Role::GyroX,
                                          Role::GyroY, Role::GyroZ}));
    QCOMPARE(int(guess.timeUnit), int(LogImport::TimeUnit::Milliseconds));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::G));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::DegPerSecond));
    QCOMPARE(int(guess.rateSource), int(LogImport::RateSource::TimeColumn));
    QVERIFY(std::abs(guess.sampleRate - 100.0) < 1e-9);
    const SensorSpec spec = withLogImport(SensorSpec::defaults(), guess);
    QCOMPARE(spec.log.header, std::string("t_ms,ax_g,ay_g,az_g,gx_deg_s,gy_deg_s,gz_deg_s"));
    QVERIFY(spec.log.columns.empty());
    QVERIFY(!spec.log.timeFromRows);
    readsAsTheCsv(path, guess, SensorSpec::defaults(), samples);
  }

  void commaRowsWithoutTimeReadAtTheSpecsRate() {
    // The gyro in rad/s first, the accelerometer in m/s^2, a temperature; a line of the
    // logger's own before the rows; no time: the rows come at the spec's 200 Hz.
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 200.0;
    const std::vector<ImuSample> samples = handTurn(kSamples, spec.sampleRate);
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const ImuSample& s = samples[k];
      rows.push_back({s.gyro.x(), s.gyro.y(), s.gyro.z(), s.accel.x(), s.accel.y(), s.accel.z(),
                      24.0 + 0.1 * std::sin(double(k))});
    }
    const QString path = write(QStringLiteral("comma.csv"), QStringLiteral("IMU logger v2\n# started\n") +
                                                                 rowsText(rows, QStringLiteral(", ")));
    const LogImport guess = guessLogImport(path, spec);
    QCOMPARE(int(guess.layout), int(LogImport::Layout::Positions));
    QCOMPARE(guess.headerLine, 2);
    QCOMPARE(guess.preambleLines, 1);
    QCOMPARE(asInts(guess.roles), asInts({Role::GyroX, Role::GyroY, Role::GyroZ, Role::AccelX, Role::AccelY,
                                          Role::AccelZ, Role::Ignored}));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::RadPerSecond));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::MetrePerSecond2));
    QCOMPARE(int(guess.rateSource), int(LogImport::RateSource::Spec));
    QCOMPARE(guess.sampleRate, 200.0);
    const SensorSpec imported = withLogImport(spec, guess);
    QCOMPARE(imported.log.header, std::string("gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2,column 7"));
    QVERIFY(imported.log.timeFromRows);
    QCOMPARE(imported.log.preambleLines, 1);
    readsAsTheCsv(path, guess, spec, samples);
  }

  void countsWithACounterReadAsTheCsv() {
    // A sample counter from 500, the gyro at 131 counts per deg/s (the spec's), the
    // accelerometer at 16384 per g (the power of two nearest to gravity).
    SensorSpec spec = SensorSpec::defaults();
    spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDegPerSecond / 131.0);
    const Counts counts = countsOf(handTurn(kSamples, spec.sampleRate), units::kDegPerSecond / 131.0,
                                   units::kG / 16384.0);
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < counts.gyro.size(); ++k) {
      const Eigen::Vector3d& g = counts.gyro[k];
      const Eigen::Vector3d& a = counts.accel[k];
      rows.push_back({500.0 + double(k), g.x(), g.y(), g.z(), a.x(), a.y(), a.z()});
    }
    const QString path = write(QStringLiteral("counts.csv"), rowsText(rows, QStringLiteral(",")));
    const LogImport guess = guessLogImport(path, spec);
    QCOMPARE(asInts(guess.roles), asInts({Role::Counter, Role::GyroX, Role::GyroY, Role::GyroZ, Role::AccelX,
                                          Role::AccelY, Role::AccelZ}));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::Counts));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::Counts));
    QCOMPARE(guess.accelMgPerCount, 1000.0 / 16384.0);
    QVERIFY(std::abs(guess.gyroDegPerCount - 1.0 / 131.0) < 1e-15);
    QCOMPARE(withLogImport(spec, guess).log.header,
             std::string("sample,gx_counts,gy_counts,gz_counts,ax_counts,ay_counts,az_counts"));
    readsAsTheCsv(path, guess, spec, counts.samples);
  }

  void rawRecordsReadAsTheCsv() {
    const Counts counts = countsOf(handTurn(kSamples, 100.0), kMotionCalGyroScale, kMotionCalAccelScale);
    const QString path = write(QStringLiteral("motioncal.txt"), rawRecordsText(counts));
    const LogImport guess = guessLogImport(path, SensorSpec::defaults());
    QCOMPARE(int(guess.layout), int(LogImport::Layout::RawRecords));
    QCOMPARE(guess.headerLine, 1);  // after the sketch's "MPU6050 ready"
    QCOMPARE(guess.preambleLines, 1);
    QCOMPARE(guess.columns.join(QLatin1Char(',')).toStdString(), std::string(io::kRawRecordHeader));
    QCOMPARE(asInts(guess.roles), asInts({Role::AccelX, Role::AccelY, Role::AccelZ, Role::GyroX, Role::GyroY,
                                          Role::GyroZ, Role::Ignored, Role::Ignored, Role::Ignored}));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::Counts));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::Counts));
    QCOMPARE(guess.gyroDegPerCount, 0.0625);  // MotionCal's, the spec having none
    QCOMPARE(guess.accelMgPerCount, 0.1220703125);
    QCOMPARE(int(guess.rateSource), int(LogImport::RateSource::Spec));
    const SensorSpec spec = withLogImport(SensorSpec::defaults(), guess);
    QVERIFY(spec.log.header.empty());  // the reader knows "Raw:" records by themselves
    QVERIFY(spec.log.columns.empty());
    readsAsTheCsv(path, guess, SensorSpec::defaults(), counts.samples);
  }

  void rawRecordsTakeTheSpecsScales() {
    SensorSpec spec = SensorSpec::defaults();
    spec.raw.gyroScale = Eigen::Vector3d::Constant(units::kDegPerSecond / 131.0);
    spec.raw.accelScale = Eigen::Vector3d::Constant(units::kMilliG * 0.061);
    spec.sampleRate = 250.0;
    const Counts counts = countsOf(handTurn(kSamples, spec.sampleRate), units::kDegPerSecond / 131.0,
                                   units::kMilliG * 0.061);
    const QString path = write(QStringLiteral("scaled.txt"), rawRecordsText(counts));
    const LogImport guess = guessLogImport(path, spec);
    QVERIFY(std::abs(guess.gyroDegPerCount - 1.0 / 131.0) < 1e-15);
    QVERIFY(std::abs(guess.accelMgPerCount - 0.061) < 1e-15);
    QCOMPARE(guess.sampleRate, 250.0);
    readsAsTheCsv(path, guess, spec, counts.samples);
  }

  void aLineOfOtherNumbersBeforeTheHeaderIsMetadata() {
    const QStringList lines = {QStringLiteral("100,6"), QStringLiteral("t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g"),
                               QStringLiteral("0,1,2,3,0,0,1"), QStringLiteral("0.01,1,2,3,0,0,1")};
    const LogImport guess = guessLogImport(lines, SensorSpec::defaults());
    QCOMPARE(int(guess.layout), int(LogImport::Layout::HeaderLine));
    QCOMPARE(guess.headerLine, 1);
    QCOMPARE(guess.preambleLines, 1);
    QVERIFY2(guess.problem.isEmpty(), qPrintable(guess.problem));
  }

  void badInputNamesTheLine_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no numbers") << QStringLiteral("# a note\nhello world\nno numbers, here\n")
                                << QStringLiteral("from line 2 (\"hello world\") on, no line is numbers");
    QTest::newRow("only comments") << QStringLiteral("# a\n\n# b\n") << QStringLiteral("only blank lines and comments");
    QTest::newRow("ragged rows") << QStringLiteral("1 2 3 4 5 6 7\n2 2 3 4 5 6 7\n3 2 3 4 5 6 7\n4 2 3 4 5 6\n")
                                 << QStringLiteral("line 4 (\"4 2 3 4 5 6\") has 6 fields, where there are 7 columns");
    QTest::newRow("text among rows") << QStringLiteral("1,2,3,4,5,6,7\n2,2,3,4,5,6,7\n3,2,x,4,5,6,7\n")
                                     << QStringLiteral("line 3 (\"3,2,x,4,5,6,7\") is not a row of numbers");
    QTest::newRow("short record") << QStringLiteral("Raw:1,2,8192,0,0,0,1,2,3\nUni:1,2\nRaw:1,2,3\n")
                                  << QStringLiteral("line 3 (\"Raw:1,2,3\") has 3 fields, where there are 9 columns");
    QTest::newRow("ragged below a header")
        << QStringLiteral("t_s,gx,gy,gz,ax,ay,az\n0,1,2,3,4,5,6\n0.01,1,2,3\n")
        << QStringLiteral("line 3 (\"0.01,1,2,3\") has 4 fields, where there are 7 columns");
  }

  void badInputNamesTheLine() {
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const LogImport guess = guessLogImport(text.split(QLatin1Char('\n')), SensorSpec::defaults());
    QVERIFY2(guess.problem.contains(expected), qPrintable(guess.problem));
  }
};

QTEST_GUILESS_MAIN(TestLogImport)
#include "test_log_import.moc"
