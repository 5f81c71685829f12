// The import of a log written by other software (log_import.h, LogImportDialog): its
// guess of the header, the columns, their units and the rate, and the spec it gives,
// which must read the log exactly as the hand-written spec does: the real Ferraris and
// MPU-6050 sessions with their tests/data specs, and the Ferraris samples written with
// other column names and units (time in ms, gyro in rad/s, accelerometer in g); and what
// the dialog shows of a log without a header line and of MotionCal's "Raw:" records.
#include <QComboBox>
#include <QFile>
#include <QLocale>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <set>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/log_import_dialog.h"
#include "../shared_data.h"
#include "log_import_support.h"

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

/// What the dialog's table shows in column `column` of each row: the column's name, its
/// first values or its role (with whether the user may change it).
QStringList shown(const LogImportDialog& dialog, int column) {
  const auto* table = dialog.findChild<QTableWidget*>(QStringLiteral("columns"));
  QStringList texts;
  for (int row = 0; table && row < table->rowCount(); ++row) {
    const auto* box = qobject_cast<QComboBox*>(table->cellWidget(row, column));
    texts << (box ? box->currentText() + (box->isEnabled() ? QString() : QStringLiteral(" (fixed)"))
                  : table->item(row, column)->text());
  }
  return texts;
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

  void aLogWithoutAHeaderShowsItsColumnsByPosition() {
    // Time in ms, the gyro in deg/s, the accelerometer in g, between spaces.
    const std::vector<ImuSample> samples = log_import_support::handTurn(600, 100.0);
    std::vector<std::vector<double>> rows;
    for (const ImuSample& s : samples) {
      const Eigen::Vector3d g = s.gyro / units::kDegPerSecond, a = s.accel / units::kG;
      rows.push_back({1000.0 * s.t, g.x(), g.y(), g.z(), a.x(), a.y(), a.z()});
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("headerless.txt"));
    QVERIFY(log_import_support::writeText(path, log_import_support::rowsText(rows, QStringLiteral(" "))));
    LogImportDialog dialog(path, SensorSpec::defaults());
    QCOMPARE(dialog.layoutText(),
             QStringLiteral("No header line: the columns are taken by position, the rows from line 1 on."));
    QCOMPARE(shown(dialog, 0), QStringList({QStringLiteral("column 1"), QStringLiteral("column 2"),
                                            QStringLiteral("column 3"), QStringLiteral("column 4"),
                                            QStringLiteral("column 5"), QStringLiteral("column 6"),
                                            QStringLiteral("column 7")}));
    QCOMPARE(shown(dialog, 1).at(0), QStringLiteral("0, 10, 20"));
    QCOMPARE(shown(dialog, 2), QStringList({QStringLiteral("time"), QStringLiteral("gyro x"), QStringLiteral("gyro y"),
                                            QStringLiteral("gyro z"), QStringLiteral("accelerometer x"),
                                            QStringLiteral("accelerometer y"), QStringLiteral("accelerometer z")}));
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    QCOMPARE(dialog.spec().log.header, std::string("t_ms,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g"));
    QVERIFY(!dialog.spec().log.timeFromRows);
    // Without the time column the rows come at the rate given.
    dialog.setRole(0, LogImport::Role::Ignored);
    dialog.setSampleRate(50.0);
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    const SensorSpec spec = dialog.spec();
    QCOMPARE(spec.log.header, std::string("column 1,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g"));
    QVERIFY(spec.log.timeFromRows);
    QCOMPARE(spec.sampleRate, 50.0);
    const io::ImuLog log = io::readImuLog(path.toStdString(), spec);
    QCOMPARE(log.samples.back().t, 599.0 / 50.0);
  }

  void motionCalRecordsShowTheirFixedFields() {
    const log_import_support::Counts counts = log_import_support::countsOf(
        log_import_support::handTurn(600, 100.0), log_import_support::kMotionCalGyroScale,
        log_import_support::kMotionCalAccelScale);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("motioncal.txt"));
    QVERIFY(log_import_support::writeText(path, log_import_support::rawRecordsText(counts)));
    LogImportDialog dialog(path, SensorSpec::defaults());
    QVERIFY2(dialog.layoutText().startsWith(QStringLiteral("MotionCal \"Raw:\" records from line 2 on")),
             qPrintable(dialog.layoutText()));
    QCOMPARE(shown(dialog, 0).join(QLatin1Char(',')).toStdString(), std::string(io::kRawRecordHeader));
    const QString unused = QStringLiteral("(not used) (fixed)");
    QCOMPARE(shown(dialog, 2),
             QStringList({QStringLiteral("accelerometer x (fixed)"), QStringLiteral("accelerometer y (fixed)"),
                          QStringLiteral("accelerometer z (fixed)"), QStringLiteral("gyro x (fixed)"),
                          QStringLiteral("gyro y (fixed)"), QStringLiteral("gyro z (fixed)"), unused, unused, unused}));
    QCOMPARE(dialog.import().gyroDegPerCount, 0.0625);
    QCOMPARE(dialog.import().accelMgPerCount, 0.1220703125);
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    // The user's scales and rate.
    dialog.setCountScales(1.0 / 131.0, 0.061);
    dialog.setSampleRate(250.0);
    QVERIFY2(dialog.reads(), qPrintable(dialog.checkText()));
    const SensorSpec spec = dialog.spec();
    QVERIFY(spec.log.header.empty() && spec.log.columns.empty());
    QCOMPARE(spec.log.preambleLines, 1);  // "MPU6050 ready"
    QCOMPARE(spec.sampleRate, 250.0);
    QVERIFY(std::abs(spec.raw.gyroScale.x() - units::kDegPerSecond / 131.0) < 1e-18);
    QVERIFY(std::abs(spec.raw.accelScale.z() - units::kMilliG * 0.061) < 1e-15);
    const io::ImuLog log = io::readImuLog(path.toStdString(), spec);
    QCOMPARE(log.samples.size(), counts.samples.size());
    QVERIFY(std::abs(log.samples[10].accel.z() - counts.accel[10].z() * units::kMilliG * 0.061) < 1e-12);
  }
};

QTEST_MAIN(TestLogImportDialog)
#include "test_log_import_dialog.moc"
