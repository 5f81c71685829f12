// The six-position discrete calibration against truth on simulated sessions of both
// forms (a rate table, and hand turns as in the Ferraris procedure), its frame change,
// and its refusals: missing poses, turns of the wrong angle.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/discrete/six_position.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

SensorSpec tableOneSpec() {
  return io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
}

std::vector<ImuSample> simulate(const SensorSpec& spec, const RotationSequence& path, const ErrorTerms& truth,
                                std::uint64_t seed, bool noise) {
  return testing::simulateSession(spec, path, truth, seed, noise);
}

/// A hand that turns unevenly but keeps the face on the table (the turn axis is the
/// vertical, as in the Ferraris procedure).
SensorSpec handSpec() {
  SensorSpec spec = tableOneSpec();
  spec.handMotion.rateUnevenness = 0.3;
  return spec;
}

/// A named session: the unit on a rate table (even rate), or in a hand (uneven).
struct Session {
  SensorSpec spec;
  RotationSequence path;
  SixPositionOptions options;
};
Session session(const QString& name) {
  const bool table = name == QStringLiteral("six-position-turntable");
  Session s{table ? tableOneSpec() : handSpec(), {}, {}};
  s.path = namedPath(name.toStdString(), s.spec);
  if (table) s.options.rateTableRate = s.spec.plan.rotationRate;
  return s;
}

/// The named session simulated with truths drawn from the prior, and its calibration.
struct Calibrated {
  ErrorTerms truth;
  SixPositionResult result;
};
Calibrated calibrate(const QString& name, std::uint64_t seed, bool noise) {
  const Session s = session(name);
  const ErrorTerms truth = drawTrueErrors(s.spec, seed);
  return {truth, sixPositionCalibration(simulate(s.spec, s.path, truth, seed, noise), s.spec, s.options)};
}

/// Ba (states 12-14) and dKa (24-29) in term order (DESIGN.md section 4).
bool isAccelTerm(int i) { return (i >= 3 && i < 6) || i >= 15; }

}  // namespace

class TestSixPosition : public QObject {
  Q_OBJECT
 private slots:
  void lowerTriangularFormIsExact();
  void noiseFreeSessionRecoversTruth_data();
  void noiseFreeSessionRecoversTruth();
  void noisySessionIsWithinThreeSigma_data();
  void noisySessionIsWithinThreeSigma();
  void sigmaIsHonestOverSeeds_data();
  void sigmaIsHonestOverSeeds();
  void missingPosesAreNamed();
  void turnOfWrongAngleIsReportedNotUsed();
  void rotatedMountingIsExpressedInTheAccelerometerFrame();
};

void TestSixPosition::lowerTriangularFormIsExact() {
  // A full matrix: a lower-triangular error times a rotation of about 500 arcsec.
  Eigen::Matrix3d lower;
  lower << 1.002, 0, 0, 0.0013, 0.9985, 0, -0.0021, 0.0017, 1.0011;
  const Eigen::Matrix3d rotation =
      rotationVectorToQuaternion(Eigen::Vector3d(1.1e-3, -2.3e-3, 0.7e-3)).toRotationMatrix();
  const Eigen::Matrix3d full = lower * rotation;
  const LowerTriangularForm form = lowerTriangularForm(full);
  QVERIFY((form.lower - lower).cwiseAbs().maxCoeff() < 1e-15);
  QVERIFY((form.rotation - rotation).cwiseAbs().maxCoeff() < 1e-15);
  QVERIFY(std::abs(form.rotation.determinant() - 1.0) < 1e-15);
  // DESIGN.md section 8's first-order form: yx = S_yx + S_xy, ..., to second order.
  const Eigen::Matrix3d s = full - Eigen::Matrix3d::Identity();
  QVERIFY(std::abs(form.lower(1, 0) - (s(1, 0) + s(0, 1))) < 1e-5);
  QVERIFY(std::abs(form.lower(2, 0) - (s(2, 0) + s(0, 2))) < 1e-5);
  QVERIFY(std::abs(form.lower(2, 1) - (s(2, 1) + s(1, 2))) < 1e-5);
}

void TestSixPosition::noiseFreeSessionRecoversTruth_data() {
  QTest::addColumn<QString>("path");
  QTest::newRow("rate table") << QStringLiteral("six-position-turntable");
  QTest::newRow("hand turns") << QStringLiteral("six-position-hand");
}

void TestSixPosition::noiseFreeSessionRecoversTruth() {
  QFETCH(QString, path);
  const auto [truth, result] = calibrate(path, 11, false);
  const TermVector error = result.terms.value - truth.toVector();
  for (int i = 0; i < kBaseTermCount; ++i) {
    const double e = std::abs(error(i));
    if (isAccelTerm(i)) {
      QVERIFY2(e < 1e-9, qPrintable(QStringLiteral("%1 off by %2").arg(QLatin1String(kTermNames[i].data())).arg(e)));
      QCOMPARE(result.earthRateBound(i), 0.0);
    } else {
      // What the method leaves: the horizontal Earth rate, which needs the heading.
      QVERIFY2(e <= result.earthRateBound(i) + 1e-12,
               qPrintable(QStringLiteral("%1 off by %2, bound %3")
                              .arg(QLatin1String(kTermNames[i].data()))
                              .arg(e)
                              .arg(result.earthRateBound(i))));
    }
  }
  qInfo("%s: worst gyro bias error %.3g deg/h (bound %.3g), worst gyro matrix error %.3g ppm (bound %.3g)",
        qPrintable(path), error.head<3>().cwiseAbs().maxCoeff() / units::kDegPerHour,
        result.earthRateBound.head<3>().maxCoeff() / units::kDegPerHour,
        error.segment<9>(6).cwiseAbs().maxCoeff() / units::kPpm,
        result.earthRateBound.segment<9>(6).maxCoeff() / units::kPpm);
}

void TestSixPosition::noisySessionIsWithinThreeSigma_data() { noiseFreeSessionRecoversTruth_data(); }

void TestSixPosition::noisySessionIsWithinThreeSigma() {
  QFETCH(QString, path);
  const auto [truth, result] = calibrate(path, 5, true);
  QVERIFY(result.terms.sigma.has_value());
  const TermVector z = inSigmas(result.terms.value - truth.toVector(), *result.terms.sigma);
  for (int i = 0; i < kBaseTermCount; ++i)
    QVERIFY2(std::abs(z(i)) < 3.0,
             qPrintable(QStringLiteral("%1 is %2 sigma off").arg(QLatin1String(kTermNames[i].data())).arg(z(i))));
  qInfo("%s: sum of squared normalized errors %.1f over 21 terms", qPrintable(path), z.squaredNorm());
}

void TestSixPosition::sigmaIsHonestOverSeeds_data() { noiseFreeSessionRecoversTruth_data(); }

void TestSixPosition::sigmaIsHonestOverSeeds() {
  // Sum over seeds and terms of the squared normalized error: chi-square with 21 N
  // degrees of freedom if sigma is right, less where the Earth-rate bound (a worst
  // case, taken as uniform) dominates. Sigma must not be optimistic (upper 99.9 %
  // quantile) nor grossly pessimistic (half the expectation).
  QFETCH(QString, path);
  constexpr int kSeeds = 8;
  double sum = 0.0;
  for (std::uint64_t seed = 100; seed < 100 + kSeeds; ++seed) {
    const auto [truth, result] = calibrate(path, seed, true);
    sum += inSigmas(result.terms.value - truth.toVector(), *result.terms.sigma).squaredNorm();
  }
  const double dof = kBaseTermCount * kSeeds;
  const double upper = dof * std::pow(1.0 - 2.0 / (9.0 * dof) + 3.09 * std::sqrt(2.0 / (9.0 * dof)), 3);
  qInfo("%s: %.1f over %g degrees of freedom (upper bound %.1f)", qPrintable(path), sum, dof, upper);
  QVERIFY(sum < upper);
  QVERIFY(sum > 0.5 * dof);
}

void TestSixPosition::missingPosesAreNamed() {
  SensorSpec spec = tableOneSpec();
  spec.plan.dwell = 30.0;
  // z up, y up, z down (poses 4, 2, 5): three of the six faces.
  const auto samples = simulate(spec, rotationsPath("+x,+x", spec), spec.termsAtSpecMagnitude(), 3, true);
  try {
    sixPositionCalibration(samples, spec);
    QFAIL("a log with three poses was calibrated");
  } catch (const SixPositionError& error) {
    const QString message = QString::fromStdString(error.what());
    const QString missing = message.section(QStringLiteral(" (still poses found"), 0, 0);
    for (int pose : {0, 1, 3})
      QVERIFY2(missing.contains(QString::fromStdString(poseName(pose))), qPrintable(message));
    for (int pose : {2, 4, 5})
      QVERIFY2(!missing.contains(QString::fromStdString(poseName(pose))), qPrintable(message));
  }
}

void TestSixPosition::turnOfWrongAngleIsReportedNotUsed() {
  const SensorSpec spec = handSpec();
  RotationSequence path = namedPath("six-position-hand", spec);
  const auto yTurn = std::find_if(path.turns.begin(), path.turns.end(),
                                  [](const Turn& t) { return t.axis.axis == 1 && t.angle > 3.0; });
  QVERIFY(yTurn != path.turns.end());
  yTurn->angle = 330.0 * units::kDeg;
  const auto yTurnIndex = yTurn - path.turns.begin();
  const auto samples = simulate(spec, path, spec.termsAtSpecMagnitude(), 4, true);
  try {
    sixPositionCalibration(samples, spec);
    QFAIL("a y turn of 330 deg was used as 360");
  } catch (const SixPositionError& error) {
    QVERIFY2(QString::fromStdString(error.what()).contains(QStringLiteral("about y")), error.what());
  }
  // With a good turn about y after it, the bad one is reported and the good one used.
  path.turns.insert(path.turns.begin() + yTurnIndex + 1,
                    {*parseSignedAxis("-y"), 360.0 * units::kDeg, spec.plan.rotationRate, 30.0});
  const auto more = simulate(spec, path, spec.termsAtSpecMagnitude(), 4, true);
  const SixPositionResult result = sixPositionCalibration(more, spec);
  int bad = 0, usedAboutY = 0;
  for (const DiscreteRotation& r : result.rotations) {
    if (r.axis.axis != 1) continue;
    if (r.used) ++usedAboutY;
    // 330 deg as the uncalibrated gyro measures it, within a degree.
    if (!r.used && std::abs(r.measured / units::kDeg - 330.0) < 1.5 &&
        QString::fromStdString(r.reason).contains(QStringLiteral("expected 360.0 deg")))
      ++bad;
  }
  QCOMPARE(bad, 1);
  QCOMPARE(usedAboutY, 1);
  bool noted = false;
  for (const std::string& note : result.notes) noted = noted || note.find("is not used: turned 33") != std::string::npos;
  QVERIFY(noted);
}

void TestSixPosition::rotatedMountingIsExpressedInTheAccelerometerFrame() {
  // The same unit in a housing turned by a small rotation R: the pose frame is the
  // housing's, the full matrices differ, and the lower-triangular terms agree.
  const SensorSpec spec = handSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 8);
  const Eigen::Matrix3d mount =
      rotationVectorToQuaternion(Eigen::Vector3d(2e-3, -1e-3, 3e-3)).toRotationMatrix();  // housing -> body
  ErrorTerms housed = truth;
  housed.accelMatrix = (Eigen::Matrix3d::Identity() + truth.accelMatrix) * mount - Eigen::Matrix3d::Identity();
  housed.gyroMatrix = (Eigen::Matrix3d::Identity() + truth.gyroMatrix) * mount - Eigen::Matrix3d::Identity();
  // The simulator applies full matrices as given: the housing is the body it moves.
  const auto samples = simulate(spec, namedPath("six-position-hand", spec), housed, 8, false);
  const SixPositionResult result = sixPositionCalibration(samples, spec);
  QVERIFY((result.frameRotation - mount).cwiseAbs().maxCoeff() < 1e-9);
  const TermVector error = result.terms.value - truth.toVector();
  for (int i = 0; i < kBaseTermCount; ++i)
    if (isAccelTerm(i)) QVERIFY2(std::abs(error(i)) < 1e-9, kTermNames[i].data());
}

QTEST_APPLESS_MAIN(TestSixPosition)
#include "test_six_position.moc"
