// A real consumer unit (an MPU-6050 of tomisuarez2/ImuCalibration, /work/shared/data):
// raw counts, four lines of a logger's metadata before the header, no time column,
// nine free poses held by hand for 2-4 s. Read as it is, and calibrated in stages: the
// gravity-norm fit of the free poses, filter passes to the fixed point, and the model
// options its log decides (its noise, the hand's rotation during the holds).
#include <QtTest>
#include <cmath>

#include "imucal/model/earth.h"
#include "imucal/signal/held_poses.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/calibration/unit_calibration.h"
#include "full_rate_check.h"
#include "shared_data.h"

using namespace imucal;

namespace {

const std::string kLogPath = IMUCAL_SHARED_DATA_DIR "/mpu6050-free-poses/example_data_calibration.csv";
const std::string kSpecPath = IMUCAL_TEST_DATA_DIR "/mpu6050-session-spec.json";

/// RMS of |f| - g over the log's held poses, with the accelerometer compensated by `terms`.
double gravityRms(const std::vector<ImuSample>& samples, const SensorSpec& spec, const ErrorTerms& terms) {
  const MultiPositionOptions options;
  const std::vector<HeldPose> poses = findHeldPoses(samples, spec, options.minPoseDuration, options.poseMargin);
  const double g = earth::normalGravity(spec.site.latitude, spec.site.height);
  double sum = 0.0;
  for (const HeldPose& p : poses) sum += std::pow(terms.compensateAccel(p.meanAccel).norm() - g, 2);
  return std::sqrt(sum / static_cast<double>(poses.size()));
}

}  // namespace

class TestMpu6050Log : public QObject {
  Q_OBJECT

 private:
  SensorSpec spec_;
  io::ImuLog log_;

 private slots:
  void initTestCase() {
    IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    spec_ = io::readSensorSpec(kSpecPath);
    log_ = io::readImuLog(kLogPath, spec_);
  }

  void readsTheFileAsItIs() {
    // 10,250 lines: 4 of metadata, the header, 10,245 rows at 100 Hz from t = 0.
    QCOMPARE(log_.samples.size(), std::size_t(10245));
    QCOMPARE(log_.samples[1].t, 0.01);
    QCOMPARE(log_.samples.back().t, 102.44);
    QCOMPARE(log_.comments.size(), std::size_t(4));
    QCOMPARE(log_.comments.front(), std::string("Fs,100"));
    // The first row, -12,-812,15032,-447,156,-86 in counts.
    QCOMPARE(log_.samples.front().accel.z(), 15032 * 0.06103515625 * units::kMilliG);
    QCOMPARE(log_.samples.front().gyro.x(), -447 * spec_.raw.gyroScale.x());
  }

  void calibrationFitsGravityAndTheHand() {
    const UnitCalibration c = calibrateUnit(log_.samples, spec_);
    QVERIFY(!c.run.failed);
    QVERIFY(c.converged);
    QVERIFY(c.coarse && c.coarse->accelMethod == AccelCoarseMethod::GravityNorm);
    const double raw = gravityRms(log_.samples, spec_, ErrorTerms{});
    const double corrected = gravityRms(log_.samples, spec_, ErrorTerms::fromVector(c.run.final.estimate));
    qInfo("%zu passes, inflation %.2f; |f| - g RMS over the held poses %.4f m/s^2 raw, %.4f calibrated",
          c.passes.size(), c.check.inflation, raw, corrected);
    QVERIFY(corrected <= 0.01);
    // A hand session, carried (the spec says no fixed centre): the hand's jerks that the
    // model cannot follow are set aside, each named, and cost their own seconds only.
    double setAside = 0.0;
    for (const auto& [from, to] : c.run.setAside) {
      qInfo("set aside: %.2f-%.2f s", from, to);
      setAside += to - from;
    }
    int named = 0;
    for (const FilterEvent& e : c.run.events) named += e.message.find("set aside") != std::string::npos ? 1 : 0;
    QCOMPARE(named, int(c.run.setAside.size()));
    QVERIFY2(setAside < 0.1 * (log_.samples.back().t - log_.samples.front().t), qPrintable(QString::number(setAside)));
    // The spec leaves every model option to the log (DESIGN.md section 13): this unit's
    // noise is not its datasheet's and the hand turns it during its holds, while its
    // pose means do not support G (10 poses) and its few motions close.
    const auto decided = [&](const std::string& key) {
      for (const ModelDecision& d : c.decisions)
        if (d.key == key) {
          qInfo("%s", d.text().c_str());
          return d.automatic && d.on;
        }
      qFatal("no decision on %s", key.c_str());
      return false;
    };
    QVERIFY(decided("filter.noise"));
    QVERIFY(decided("hand_motion.hold_rate_deg_s"));
    QVERIFY(!decided("gyro.g_sensitivity_deg_s_g"));
    QVERIFY(!decided("filter.turn_closure_deg"));
    // With them, the model fits: the Calibrated verdict, no inflation.
    QVERIFY2(!c.check.mismatch(), c.check.findings.empty() ? "" : c.check.findings.front().c_str());
    QVERIFY(c.check.inflation <= 1.5);
  }

  void calibratedLogCalibratesToZero() {
    const UnitCalibration first = calibrateUnit(log_.samples, spec_);
    std::vector<ImuSample> corrected = log_.samples;
    const SampleCompensation compensate(ErrorTerms::fromVector(first.run.final.estimate), spec_.gyro.range);
    for (ImuSample& s : corrected) s = compensate(s);
    const UnitCalibration again = calibrateUnit(corrected, spec_);
    const TermVector z = inSigmas(again.run.final.estimate, again.run.final.sigma / again.check.inflation);
    int worst = 0;
    z.cwiseAbs().maxCoeff(&worst);
    qInfo("the compensated log's largest term: %s at %.3f of its sigma", kTermNames[std::size_t(worst)].data(), z(worst));
    // Every term within 1 sigma of zero (Kgyy at 0.85 the largest). Before the robust
    // updates (three hand jerks set aside: calibration_filter.h) Kgxx and Kgxz moved by 2
    // sigma here.
    QVERIFY(z.cwiseAbs().maxCoeff() < 1.0);
  }

  void stillUpdatesAgreeWithFullRate_data() {
    QTest::addColumn<bool>("realUnitModel");
    QTest::newRow("the session's spec") << false;
    QTest::newRow("with G and a carry (the zero-rotation update)") << true;
  }

  void stillUpdatesAgreeWithFullRate() {
    // As test_unit_calibration's: within 0.1 sigma and 0.1 % of the calibration that makes
    // every zero-motion update, here where the hand turns the unit while it holds it.
    QFETCH(bool, realUnitModel);
    const testing::FullRateDifference d =
        testing::differenceFromFullRate(log_.samples, realUnitModel ? testing::withRealUnitModel(spec_) : spec_);
    testing::verifyWithinFullRateBound(d);
  }
};

QTEST_GUILESS_MAIN(TestMpu6050Log)
#include "test_mpu6050_log.moc"
