// The import of a log written by other software (log_import.h, LogImportDialog): its
// guess of the header, the columns, their units and the rate, and the spec it gives,
// which must read the log exactly as the hand-written spec does: the real Ferraris and
// MPU-6050 sessions with their tests/data specs, and the Ferraris samples written with
// other column names and units (time in ms, gyro in rad/s, accelerometer in g).
#include <QFile>
#include <QLocale>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <set>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/log_import_dialog.h"
#include "../shared_data.h"

using namespace imucal;
using namespace imucal::widgets;

namespace {

const QString kFerrarisLog = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session.csv");
const std::string kFerrarisSpec = IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json";
const QString kMpuLog = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/mpu6050-free-poses/example_data_calibration.csv");
const std::string kMpuSpec = IMUCAL_TEST_DATA_DIR "/mpu6050-session-spec.json";

std::set<std::pair<std::string, std::string>> columnsOf(const SensorSpec& spec) {
  return {spec.log.columns.begin(), spec.log.columns.end()};
}

/// Both specs read the log to the same samples, bit for bit.
void compareSamples(const QString& log, const SensorSpec& imported, const SensorSpec& byHand) {
  const io::ImuLog a = io::readImuLog(log.toStdString(), imported);
  const io::ImuLog b = io::readImuLog(log.toStdString(), byHand);
  QCOMPARE(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    QCOMPARE(a.samples[k].t, b.samples[k].t);
    QVERIFY(a.samples[k].gyro == b.samples[k].gyro);
    QVERIFY(a.samples[k].accel == b.samples[k].accel);
  }
}

}  // namespace

class TestLogImportDialog : public QObject {
  Q_OBJECT

 private slots:
  void theFerrarisLogReadsAsItsHandWrittenSpec() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    const SensorSpec byHand = io::readSensorSpec(kFerrarisSpec);
    LogImportDialog dialog(kFerrarisLog, SensorSpec::defaults());
    const LogImport& guess = dialog.import();
    QCOMPARE(guess.headerLine, 0);
    QCOMPARE(guess.preambleLines, 0);
    QCOMPARE(int(guess.roles[0]), int(LogImport::Role::Counter));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::DegPerSecond));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::MetrePerSecond2));
    // A counter says nothing of the rate: the user gives the log's.
    QCOMPARE(int(guess.rateSource), int(LogImport::RateSource::Spec));
    dialog.setSampleRate(102.4);
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    // In the user's locale ("10,376" in English, "10376" in C).
    QVERIFY2(dialog.checkText().contains(QLocale().toString(10376) + QStringLiteral(" samples")),
             qPrintable(dialog.checkText()));
    const SensorSpec imported = dialog.spec();
    QVERIFY(columnsOf(imported) == columnsOf(byHand));
    QCOMPARE(imported.sampleRate, byHand.sampleRate);
    QCOMPARE(imported.log.timeFromRows, byHand.log.timeFromRows);
    compareSamples(kFerrarisLog, imported, byHand);
  }

  void theMpuLogReadsAsItsHandWrittenSpec() {
    IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    const SensorSpec byHand = io::readSensorSpec(kMpuSpec);
    LogImportDialog dialog(kMpuLog, SensorSpec::defaults());
    const LogImport& guess = dialog.import();
    QCOMPARE(guess.preambleLines, 4);  // Fs, Logging Type, Initialization time, Waiting time
    QCOMPARE(guess.sampleRate, 100.0);  // from "Fs,100"
    QCOMPARE(int(guess.rateSource), int(LogImport::RateSource::Metadata));
    QCOMPARE(int(guess.gyroUnit), int(LogImport::GyroUnit::Counts));
    QCOMPARE(int(guess.accelUnit), int(LogImport::AccelUnit::Counts));
    QCOMPARE(guess.accelMgPerCount, 1000.0 / 16384.0);  // the power of two of counts per g nearest to gravity
    QVERIFY(!dialog.reads());  // the gyro's scale is in no file
    QVERIFY2(dialog.checkText().contains(QStringLiteral("gyro")), qPrintable(dialog.checkText()));
    dialog.setCountScales(0.00763358778625954, 0.06103515625);  // as the hand-written spec has them
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    const SensorSpec imported = dialog.spec();
    QVERIFY(columnsOf(imported) == columnsOf(byHand));
    QVERIFY(imported.log.timeFromRows && byHand.log.timeFromRows);
    QCOMPARE(imported.log.preambleLines, byHand.log.preambleLines);
    compareSamples(kMpuLog, imported, byHand);
  }

  void otherNamesAndUnitsReadAsTheHandWrittenSpec() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    // The Ferraris samples as another logger writes them.
    const SensorSpec ferraris = io::readSensorSpec(kFerrarisSpec);
    const io::ImuLog source = io::readImuLog(kFerrarisLog.toStdString(), ferraris);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("other.csv"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    QTextStream out(&file);
    out << "# exported by another logger\n";
    out << "Timestamp [ms],GyroX (rad/s),GyroY (rad/s),GyroZ (rad/s),AccX,AccY,AccZ\n";
    const double g = units::kG;
    for (const ImuSample& s : source.samples)
      out << QString::number(1000.0 * s.t, 'g', 17) << ',' << QString::number(s.gyro.x(), 'g', 17) << ','
          << QString::number(s.gyro.y(), 'g', 17) << ',' << QString::number(s.gyro.z(), 'g', 17) << ','
          << QString::number(s.accel.x() / g, 'g', 17) << ',' << QString::number(s.accel.y() / g, 'g', 17) << ','
          << QString::number(s.accel.z() / g, 'g', 17) << '\n';
    file.close();
    SensorSpec byHand = SensorSpec::defaults();
    byHand.log.columns = {{"Timestamp [ms]", "t_ms"}, {"GyroX (rad/s)", "gx_rad_s"}, {"GyroY (rad/s)", "gy_rad_s"},
                          {"GyroZ (rad/s)", "gz_rad_s"}, {"AccX", "ax_g"}, {"AccY", "ay_g"}, {"AccZ", "az_g"}};
    LogImportDialog dialog(path, SensorSpec::defaults());
    QCOMPARE(dialog.import().headerLine, 1);  // after the comment
    QCOMPARE(dialog.import().preambleLines, 0);
    QCOMPARE(int(dialog.import().timeUnit), int(LogImport::TimeUnit::Milliseconds));
    QCOMPARE(int(dialog.import().rateSource), int(LogImport::RateSource::TimeColumn));
    QVERIFY(std::abs(dialog.import().sampleRate - 102.4) < 1e-9);
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    QVERIFY(columnsOf(dialog.spec()) == columnsOf(byHand));
    compareSamples(path, dialog.spec(), byHand);
  }

  void aCorrectedRoleIsTaken() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    LogImportDialog dialog(kFerrarisLog, SensorSpec::defaults());
    dialog.setSampleRate(102.4);
    QVERIFY(dialog.reads());
    dialog.setRole(1, LogImport::Role::Ignored);  // gyr_x not used: the log no longer reads
    QVERIFY(!dialog.reads());
    QVERIFY2(dialog.checkText().startsWith(QStringLiteral("Does not read yet")), qPrintable(dialog.checkText()));
    dialog.setRole(1, LogImport::Role::GyroX);
    QVERIFY(dialog.reads());
  }
};

QTEST_MAIN(TestLogImportDialog)
#include "test_log_import_dialog.moc"
