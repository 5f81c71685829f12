// A real recorded session (mad-lab-fau/imucal's Ferraris example, /work/shared/data),
// read through the spec's log.columns: a sample counter, deg/s and m/s^2; its
// six-position calibration, and the whole calibration of the unit (coarse stage and
// filter passes) with its fixed point.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <cmath>
#include <optional>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/section_list_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/earth.h"
#include "imucal/model/units.h"
#include "imucal/discrete/six_position.h"
#include "imucal/calibration/unit_calibration.h"
#include "full_rate_check.h"
#include "shared_data.h"

using namespace imucal;
using namespace imucal::io;

namespace {

const QString kSessionDir = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/");
const std::string kSpecPath = IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json";
constexpr double kRate = 102.4;
constexpr double kGravity = 9.8;
/// The six still poses of the session list (the other three sections are turns).
const QStringList kStillPoses = {QStringLiteral("x_p"), QStringLiteral("x_a"),
                                 QStringLiteral("y_p"), QStringLiteral("y_a"),
                                 QStringLiteral("z_p"), QStringLiteral("z_a")};

struct Pose {
  QString name;
  int start = 0;  ///< first sample
  int end = 0;    ///< one past the last
};

/// The six still poses of the session list, in the list's order.
std::vector<Pose> stillPoses() {
  QFile file(kSessionDir + QStringLiteral("example_ferraris_session_list.json"));
  if (!file.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(file.fileName()));
  const QJsonObject sections = QJsonDocument::fromJson(file.readAll()).object();
  std::vector<Pose> poses;
  for (const QString& name : kStillPoses) {
    const QJsonObject range = sections.value(name).toObject();
    poses.push_back({name, range.value(QStringLiteral("start")).toInt(-1),
                     range.value(QStringLiteral("end")).toInt(-1)});
  }
  return poses;
}

/// RMS of |f| - g over the six poses of the list with the accelerometer compensated by
/// `terms`, and raw.
struct GravityFit {
  double raw = 0.0;
  double corrected = 0.0;
};
GravityFit gravityFit(const std::vector<ImuSample>& samples, const ErrorTerms& terms, double gravity) {
  GravityFit fit;
  for (const Pose& pose : stillPoses()) {
    Eigen::Vector3d raw = Eigen::Vector3d::Zero(), corrected = Eigen::Vector3d::Zero();
    for (int i = pose.start; i < pose.end; ++i) {
      raw += samples[static_cast<std::size_t>(i)].accel / (pose.end - pose.start);
      corrected += terms.compensateAccel(samples[static_cast<std::size_t>(i)].accel) / (pose.end - pose.start);
    }
    fit.raw += std::pow(raw.norm() - gravity, 2) / 6.0;
    fit.corrected += std::pow(corrected.norm() - gravity, 2) / 6.0;
  }
  fit.raw = std::sqrt(fit.raw);
  fit.corrected = std::sqrt(fit.corrected);
  return fit;
}

/// Data rows of the CSV, counted without the reader.
int csvRows(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(path));
  const QByteArray text = file.readAll();
  return static_cast<int>(text.count('\n')) - 1 +
         (text.endsWith('\n') ? 0 : 1);  // minus the header
}

}  // namespace

class TestFerrarisLog : public QObject {
  Q_OBJECT

 private:
  ImuLog log_;

  double meanAccelNorm(const Pose& pose) const {
    double sum = 0.0;
    for (int i = pose.start; i < pose.end; ++i)
      sum += log_.samples[static_cast<std::size_t>(i)].accel.norm();
    return sum / (pose.end - pose.start);
  }

 private slots:
  void initTestCase() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    log_ = readImuLog(
        QString(kSessionDir + QStringLiteral("example_ferraris_session.csv")).toStdString(),
        readSensorSpec(kSpecPath));
  }

  void readsEverySample() {
    const int rows = csvRows(kSessionDir + QStringLiteral("example_ferraris_session.csv"));
    QCOMPARE(static_cast<int>(log_.samples.size()), rows);
    QCOMPARE(log_.sampleRate, kRate);
    QCOMPARE(log_.samples.front().t, 0.0);
    QVERIFY(std::abs(log_.samples.back().t - (rows - 1) / kRate) < 1e-9);
    QVERIFY2(log_.warnings.empty(), log_.warnings.empty() ? "" : log_.warnings.front().c_str());
  }

  void stillPosesSeeGravity_data() {
    QTest::addColumn<int>("start");
    QTest::addColumn<int>("end");
    for (const Pose& pose : stillPoses())
      QTest::newRow(qPrintable(pose.name)) << pose.start << pose.end;
  }

  void stillPosesSeeGravity() {
    QFETCH(int, start);
    QFETCH(int, end);
    QVERIFY(0 <= start && start < end && end <= static_cast<int>(log_.samples.size()));
    const double norm = meanAccelNorm({QString(), start, end});
    // Uncalibrated: biases of about 0.6 m/s^2 and a z scale error of about 2 % move
    // single poses by up to 7 % (x_p 10.34, y_p 9.23, y_a 10.48 m/s^2).
    QVERIFY2(std::abs(norm - kGravity) < 0.08 * kGravity, qPrintable(QString::number(norm)));
  }

  void oppositePosesAverageToGravity() {
    // Up and down poses cancel the biases: the mean over all six is within 2 %.
    const std::vector<Pose> poses = stillPoses();
    QCOMPARE(poses.size(), std::size_t{6});
    double mean = 0.0;
    for (const Pose& pose : poses) mean += meanAccelNorm(pose) / 6.0;
    QVERIFY2(std::abs(mean - kGravity) < 0.02 * kGravity, qPrintable(QString::number(mean)));
  }

  void sixPositionCalibrationShrinksGravityError_data() {
    QTest::addColumn<bool>("fromSectionList");
    QTest::newRow("sections from the list") << true;
    QTest::newRow("found by the still detector") << false;
  }

  void sixPositionCalibrationShrinksGravityError() {
    // The test of a real calibration: |f| - g over the six poses of the list,
    // before and after applying the six-position terms.
    QFETCH(bool, fromSectionList);
    const SensorSpec spec = readSensorSpec(kSpecPath);
    std::optional<SixPositionSections> sections;
    if (fromSectionList)
      sections = readSectionList(
          QString(kSessionDir + QStringLiteral("example_ferraris_session_list.json")).toStdString());
    const SixPositionResult result = sixPositionCalibration(log_.samples, spec, {}, sections);
    const GravityFit fit = gravityFit(log_.samples, ErrorTerms::fromVector(result.terms.value), result.gravity);
    qInfo("RMS of |f| - g over the six poses: %.4f m/s^2 raw, %.5f m/s^2 calibrated (%.0f times smaller)", fit.raw,
          fit.corrected, fit.raw / fit.corrected);
    QVERIFY(fit.raw > 5.0 * fit.corrected);
    // Each axis had its 360 deg turn, and repeated poses measured the placement spread.
    int used = 0;
    for (const DiscreteRotation& r : result.rotations) used += r.used ? 1 : 0;
    QCOMPARE(used, 3);
    QVERIFY(result.placementPairs > 0);
  }

  void systemCalibrationFitsGravity() {
    // The whole calibration of a real unit (DESIGN.md section 12): coarse stage on the six
    // faces, filter passes to the fixed point; applied, the poses' specific force is g to
    // within 0.01 m/s^2 (RMS over the six poses of the list).
    const SensorSpec spec = readSensorSpec(kSpecPath);
    const UnitCalibration c = calibrateUnit(log_.samples, spec);
    QVERIFY(!c.run.failed);
    QVERIFY(c.coarse && c.coarse->accelMethod == AccelCoarseMethod::FaceVectors);
    QVERIFY(c.converged);
    const GravityFit fit = gravityFit(log_.samples, ErrorTerms::fromVector(c.run.final.estimate),
                                      earth::normalGravity(spec.site.latitude, spec.site.height));
    qInfo("%zu passes, sigma inflation %.2f; RMS of |f| - g over the six poses %.4f m/s^2 raw, %.5f m/s^2 calibrated",
          c.passes.size(), c.check.inflation, fit.raw, fit.corrected);
    QVERIFY(fit.corrected <= 0.01);
  }

  void calibratedLogCalibratesToZero() {
    // The result is a fixed point: the log compensated with it calibrates to every term
    // within one sigma of zero, the filter's own sigma before any inflation.
    const SensorSpec spec = readSensorSpec(kSpecPath);
    const UnitCalibration first = calibrateUnit(log_.samples, spec);
    std::vector<ImuSample> corrected = log_.samples;
    const SampleCompensation compensate(ErrorTerms::fromVector(first.run.final.estimate), spec.gyro.range);
    for (ImuSample& s : corrected) s = compensate(s);
    const UnitCalibration again = calibrateUnit(corrected, spec);
    const TermVector sigma = again.run.final.sigma / again.check.inflation;
    const TermVector z = inSigmas(again.run.final.estimate, sigma);
    int worst = 0;
    z.cwiseAbs().maxCoeff(&worst);
    qInfo("the compensated log's largest term: %s at %.3f of its sigma", kTermNames[std::size_t(worst)].data(), z(worst));
    QVERIFY(z.cwiseAbs().maxCoeff() < 1.0);
  }

  void stillUpdatesAgreeWithFullRate_data() {
    QTest::addColumn<bool>("realUnitModel");
    QTest::newRow("the session's spec") << false;
    QTest::newRow("with G and a carry (the zero-rotation update)") << true;
  }

  void stillUpdatesAgreeWithFullRate() {
    // As test_unit_calibration's: within 0.1 sigma and 0.1 % of the calibration that makes
    // every zero-motion update, on a session carried by hand with violent flips.
    QFETCH(bool, realUnitModel);
    const SensorSpec spec = readSensorSpec(kSpecPath);
    const testing::FullRateDifference d =
        testing::differenceFromFullRate(log_.samples, realUnitModel ? testing::withRealUnitModel(spec) : spec);
    testing::verifyWithinFullRateBound(d);
  }

  void gSensitiveCarriedModelAgreesWithThePoses() {
    // The spec with both options of the real-unit model (README "Gyro g-sensitivity and a
    // unit carried between poses"): G 0.1 deg/s/g, carried 0.3 m. The filter's G agrees
    // with the coarse stage's, which regresses the poses' mean rates on their specific
    // force, within 3 of the coarse sigmas; the still poses fit no worse than without
    // G; gravity as in systemCalibrationFitsGravity. Before the zero-rotation update the
    // passes put Gxx, Gyy and Gzz at +2360, +720 and -2060 deg/h/g, and the still rates
    // 1057 deg/h off.
    const SensorSpec sessionSpec = readSensorSpec(kSpecPath);
    const SensorSpec spec = testing::withRealUnitModel(sessionSpec);
    const UnitCalibration without = calibrateUnit(log_.samples, sessionSpec);
    const UnitCalibration c = calibrateUnit(log_.samples, spec);
    QVERIFY(!c.run.failed && c.converged);
    QVERIFY(c.coarse.has_value());
    const ErrorTerms terms = ErrorTerms::fromVector(c.run.final.estimate);
    double worst = 0.0;
    for (int i = kGSensitivityOffset; i < kTermCount; ++i)
      worst = std::max(worst, std::abs(c.run.final.estimate(i) - c.coarse->terms.value(i)) / (*c.coarse->terms.sigma)(i));
    const double perG = units::kDegPerHour / units::kG;
    qInfo("largest G %.1f deg/h/g; largest difference from the coarse G %.2f coarse sigma; still rate residual "
          "%.1f deg/h (without G %.1f); inflation %.2f",
          terms.gSensitivity.cwiseAbs().maxCoeff() / perG, worst, c.check.stills.rateRms / units::kDegPerHour,
          without.check.stills.rateRms / units::kDegPerHour, c.check.inflation);
    QVERIFY(worst < 3.0);
    QVERIFY(c.check.stills.rateRms <= without.check.stills.rateRms);
    const GravityFit fit = gravityFit(log_.samples, terms, earth::normalGravity(spec.site.latitude, spec.site.height));
    QVERIFY(fit.corrected <= 0.01);
  }
};

QTEST_GUILESS_MAIN(TestFerrarisLog)
#include "test_ferraris_log.moc"
