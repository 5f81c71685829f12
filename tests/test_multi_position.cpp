// The coarse stage (multi_position.h) against truth: face poses and free poses without
// noise (exact but for the horizontal Earth rate, which needs the heading), its
// Jacobians against central differences, its sigmas against the scatter of a Monte
// Carlo, and what it says of logs that lack poses.
#include <QtTest>
#include <cmath>
#include <random>

#include "imucal/coarse/accel_pose_fit.h"
#include "imucal/model/earth.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/plan/path_planner.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

SensorSpec consumerSpec() { return testing::presetSpec("consumer-mems-raw.json"); }

/// The horizontal Earth rate at the spec's site: what the stills cannot tell from a bias.
double horizontalEarthRate(const SensorSpec& spec) { return earth::earthRateNav(spec.site.latitude).y(); }

/// A session of free poses: a still start, then turns about random body axes by 50 to
/// 130 deg, each followed by a 4 s hold.
std::vector<ImuSample> freePoseSession(const SensorSpec& spec, const ErrorTerms& truth, std::uint64_t seed,
                                       bool noise) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(50.0 * units::kDeg, 130.0 * units::kDeg);
  Trajectory trajectory(siteOf(spec), levelAttitude(spec.site.heading));
  trajectory.addStill(30.0);
  for (int k = 0; k < 14; ++k) {
    const Eigen::Vector3d axis(n(rng), n(rng), n(rng));
    const double a = angle(rng);
    trajectory.addTurn(axis, a, a / (45.0 * units::kDeg) + 1.0, nominalTurnProfile(a / (45.0 * units::kDeg) + 1.0));
    trajectory.addStill(4.0);
  }
  trajectory.addStill(26.0);
  SimulationOptions options;
  options.seed = seed;
  options.whiteNoise = options.biasDrift = options.quantization = noise;
  return ImuSimulator(trajectory, spec, truth, options).remaining();
}

std::vector<ImuSample> planSession(const SensorSpec& spec, const ErrorTerms& truth, std::uint64_t seed, bool noise) {
  return testing::simulateSession(spec, planPath(spec).sequence, truth, seed, noise);
}

/// Accelerometer terms of a term vector: Ba and dKa.
Eigen::Matrix<double, 9, 1> accelPart(const TermVector& v) {
  Eigen::Matrix<double, 9, 1> a;
  a << v.segment<3>(3), v.segment<6>(15);
  return a;
}

/// A motion between two free poses of the consumer preset (noisy, seed 6), with
/// PoseCompensation's accelerometer terms the true ones, and the spec with G (0.1
/// deg/s/g): the case the gyro fit's Jacobian tests work on.
struct MotionCase {
  SensorSpec withG;
  std::vector<ImuSample> samples;
  SampleRange motion;
  PoseCompensation accelTerms;
};
MotionCase motionBetweenPoses() {
  MotionCase c;
  const SensorSpec spec = consumerSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 6);
  c.samples = freePoseSession(spec, truth, 6, true);
  const std::vector<HeldPose> poses = findHeldPoses(c.samples, spec, 1.0, 0.25);
  if (poses.size() < 3) qFatal("the free-pose session has %zu poses", poses.size());
  c.motion = SampleRange{poses[1].samples.last, poses[2].samples.first};
  c.withG = spec;
  c.withG.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  c.accelTerms.accelBias = truth.accelBias;
  c.accelTerms.accelMatrix = truth.accelMatrix;
  return c;
}

}  // namespace

class TestMultiPosition : public QObject {
  Q_OBJECT

 private slots:
  void facePosesWithoutNoise();
  void freePosesWithoutNoise();
  void gSensitivityFromThePoses();
  void gyroJacobianMatchesCentralDifferences();
  void linearizedTurnMatchesTheIntegratedOne();
  void gravityNormJacobianMatchesCentralDifferences();
  void sigmasMatchTheScatterOfAMonteCarlo();
  void aLogWithTooFewPosesIsRefused();
  void missingFacesAreNamed();
};

void TestMultiPosition::facePosesWithoutNoise() {
  // The consumer preset's own plan visits every face: the face-vector solution.
  const SensorSpec spec = consumerSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 4);
  const MultiPositionResult r = multiPositionCalibration(planSession(spec, truth, 4, false), spec);
  QVERIFY(r.accelMethod == AccelCoarseMethod::FaceVectors);
  const TermVector error = r.terms.value - truth.toVector();
  qInfo("face poses: %zu poses, %zu motions; largest errors: accelerometer %.3g, gyro bias %.3g deg/h, gyro "
        "matrix %.3g ppm",
        r.poses.size(), r.motions.size(), accelPart(error).cwiseAbs().maxCoeff(),
        error.head<3>().cwiseAbs().maxCoeff() / units::kDegPerHour, error.segment<9>(6).cwiseAbs().maxCoeff() / units::kPpm);
  // The accelerometer solution is exact on faces.
  QVERIFY(accelPart(error).cwiseAbs().maxCoeff() < 1e-9);
  // The gyro bias cannot tell the horizontal Earth rate from a bias without the heading.
  // Five turns do not determine all nine gyro matrix terms (the free poses below do; the
  // Monte Carlo checks what the plan's are worth).
  QVERIFY(error.head<3>().cwiseAbs().maxCoeff() < horizontalEarthRate(spec));
  QVERIFY(!r.undeterminedTerms(3.0).empty());
  QVERIFY(r.gravityNormRms < 1e-9);
}

void TestMultiPosition::freePosesWithoutNoise() {
  // Free poses spread over the sphere: the gravity-norm fit determines all nine terms.
  const SensorSpec spec = consumerSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 5);
  const MultiPositionResult r = multiPositionCalibration(freePoseSession(spec, truth, 5, false), spec);
  QCOMPARE(r.poses.size(), std::size_t(15));  // the last hold runs into the final still
  QVERIFY(r.accelMethod == AccelCoarseMethod::GravityNorm);
  const TermVector error = r.terms.value - truth.toVector();
  qInfo("free poses: largest errors: accelerometer %.3g, gyro bias %.3g deg/h, gyro matrix %.3g ppm; direction "
        "misfit %.3g deg",
        accelPart(error).cwiseAbs().maxCoeff(), error.head<3>().cwiseAbs().maxCoeff() / units::kDegPerHour,
        error.segment<9>(6).cwiseAbs().maxCoeff() / units::kPpm, r.directionRms / units::kDeg);
  QVERIFY(accelPart(error).cwiseAbs().maxCoeff() < 1e-9);
  QVERIFY(error.head<3>().cwiseAbs().maxCoeff() < horizontalEarthRate(spec));
  // Each motion turns about 2 s, where the Earth turns by about 1e-4 rad.
  QVERIFY(error.segment<9>(6).cwiseAbs().maxCoeff() < 200.0 * units::kPpm);
  QVERIFY(r.undeterminedTerms(3.0).empty());
}

void TestMultiPosition::gSensitivityFromThePoses() {
  // A g-sensitive gyro (0.1 deg/s/g) on free poses: each pose's mean rate holds G f,
  // different on every face, beside the bias. Without noise the fit leaves what the
  // horizontal Earth rate (unknown without the heading) can hide, about 11 deg/h over g
  // per entry; every G term is determined.
  SensorSpec spec = consumerSpec();
  spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  const ErrorTerms truth = drawTrueErrors(spec, 9);
  const MultiPositionResult r = multiPositionCalibration(freePoseSession(spec, truth, 9, false), spec);
  QCOMPARE(r.termCount, 30);
  const TermVector error = r.terms.value - truth.toVector();
  const double worst = error.segment<9>(kGSensitivityOffset).cwiseAbs().maxCoeff();
  qInfo("G: largest error %.4f deg/s/g of a prior of 0.1; smallest determination %.1f",
        worst / (units::kDegPerSecond / units::kG), r.determination.segment<9>(kGSensitivityOffset).minCoeff());
  QVERIFY(worst < horizontalEarthRate(spec) / units::kG);
  QVERIFY(r.undeterminedTerms(3.0).empty());
  // Without the option G stays at 0 and is not counted.
  const MultiPositionResult without = multiPositionCalibration(freePoseSession(consumerSpec(), truth, 9, false),
                                                               consumerSpec());
  QCOMPARE(without.termCount, 21);
  QVERIFY(without.terms.value.segment<9>(kGSensitivityOffset).isZero(0.0));
}

void TestMultiPosition::gyroJacobianMatchesCentralDifferences() {
  // All 21 gyro terms, G (0.1 deg/s/g) included, at a point away from the origin with
  // mixed signs, with the true accelerometer terms compensating the f that G multiplies.
  const MotionCase c = motionBetweenPoses();
  const std::vector<ImuSample>& samples = c.samples;
  const SampleRange& motion = c.motion;
  PoseCompensation x = c.accelTerms;
  x.gyro = gyroPrior(c.withG);
  x.gyro(3) *= -1.0;
  x.gyro(14) *= -1.0;
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  Eigen::Matrix<double, 3, kGyroTermCount> J;
  turnThroughMotion(samples, motion, x, u, &J);
  double worst = 0.0;
  for (int i = 0; i < kGyroTermCount; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x.gyro(i)) * 1e3) * (i < 3 ? 1e-3 : 1.0);
    PoseCompensation up = x, down = x;
    up.gyro(i) += h;
    down.gyro(i) -= h;
    const Eigen::Vector3d numeric =
        (turnThroughMotion(samples, motion, up, u) - turnThroughMotion(samples, motion, down, u)) / (2.0 * h);
    worst = std::max(worst, (numeric - J.col(i)).norm() / std::max(1e-3, J.col(i).norm()));
  }
  qInfo("largest relative difference from central differences: %.3g", worst);
  QVERIFY(worst < 1e-6);
}

void TestMultiPosition::linearizedTurnMatchesTheIntegratedOne() {
  // The fit works on each motion's turn linearized at x0 between integrations
  // (MotionTurn): at x0 it is the integrated turn; away from it, it misses the integrated
  // turn by the second order of the step (a step half as long, a quarter of the miss);
  // and its own Jacobian is its central differences.
  const MotionCase c = motionBetweenPoses();
  const std::vector<ImuSample>& samples = c.samples;
  const SampleRange& motion = c.motion;
  PoseCompensation x0 = c.accelTerms;
  x0.gyro = 0.5 * gyroPrior(c.withG);
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const MotionTurn turn = integrateMotionTurn(samples, motion, x0, true);
  QVERIFY((turn.turnAt(GyroTermVector::Zero(), u) - turnThroughMotion(samples, motion, x0, u)).norm() < 1e-14);

  GyroTermVector step = gyroPrior(c.withG);
  step(4) *= -1.0;
  step(13) *= -1.0;
  const auto miss = [&](double share) {
    PoseCompensation x = x0;
    x.gyro += share * step;
    return (turn.turnAt(share * step, u) - turnThroughMotion(samples, motion, x, u)).norm();
  };
  const double full = miss(0.2), half = miss(0.1);
  qInfo("miss of the linearized turn at a fifth of the prior: %.3g rad; at a tenth: %.3g rad", full, half);
  QVERIFY(full > 1e-9);  // the step turns the motion by degrees: the first order does not hold exactly
  QVERIFY2(std::abs(full / half - 4.0) < 0.4, qPrintable(QString::number(full / half)));

  const GyroTermVector dx = 0.2 * step;
  Eigen::Matrix<double, 3, kGyroTermCount> J;
  turn.turnAt(dx, u, &J);
  double worst = 0.0;
  for (int i = 0; i < kGyroTermCount; ++i) {
    const double h = 1e-4 * std::max(step.cwiseAbs().maxCoeff() * 1e-3, std::abs(step(i)));
    GyroTermVector up = dx, down = dx;
    up(i) += h;
    down(i) -= h;
    const Eigen::Vector3d numeric = (turn.turnAt(up, u) - turn.turnAt(down, u)) / (2.0 * h);
    worst = std::max(worst, (numeric - J.col(i)).norm() / std::max(1e-3, J.col(i).norm()));
  }
  qInfo("largest relative difference of its Jacobian from central differences: %.3g", worst);
  QVERIFY(worst < 1e-6);
}

void TestMultiPosition::gravityNormJacobianMatchesCentralDifferences() {
  const SensorSpec spec = consumerSpec();
  const std::vector<ImuSample> samples = freePoseSession(spec, drawTrueErrors(spec, 7), 7, true);
  const std::vector<HeldPose> poses = findHeldPoses(samples, spec, 1.0, 0.25);
  const double g = earth::normalGravity(spec.site.latitude, spec.site.height);
  AccelTermVector x = accelPrior(spec);
  x(1) *= -1.0;
  Eigen::MatrixXd J;
  gravityNormResiduals(poses, g, x, &J);
  double worst = 0.0;
  for (int i = 0; i < kAccelTermCount; ++i) {
    const double h = 1e-7;
    AccelTermVector up = x, down = x;
    up(i) += h;
    down(i) -= h;
    const Eigen::VectorXd numeric = (gravityNormResiduals(poses, g, up) - gravityNormResiduals(poses, g, down)) / (2.0 * h);
    worst = std::max(worst, (numeric - J.col(i)).norm() / J.col(i).norm());
  }
  qInfo("largest relative difference from central differences: %.3g", worst);
  QVERIFY(worst < 1e-5);
}

void TestMultiPosition::sigmasMatchTheScatterOfAMonteCarlo() {
  // 20 seeds of the consumer plan with noise and truths from the prior: the squared
  // errors in sigmas sum to a chi-square of 180 degrees of freedom over the nine
  // accelerometer terms and of 240 over the twelve gyro terms where the sigmas are
  // honest; the 99.8 % bands (Wilson-Hilferty) are [127, 245] and [178, 314].
  const SensorSpec spec = consumerSpec();
  const RotationSequence path = planPath(spec).sequence;
  double accelSum = 0.0, gyroSum = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, seed);
    const MultiPositionResult r = multiPositionCalibration(testing::simulateSession(spec, path, truth, seed), spec);
    const TermVector z = inSigmas(r.terms.value - truth.toVector(), *r.terms.sigma);
    accelSum += accelPart(z).squaredNorm();
    gyroSum += z.head<3>().squaredNorm() + z.segment<9>(6).squaredNorm();
  }
  qInfo("sum of squared errors in sigmas over 20 seeds: accelerometer %.1f (180 expected), gyro %.1f (240 expected)",
        accelSum, gyroSum);
  QVERIFY(accelSum > 127.0 && accelSum < 245.0);
  QVERIFY(gyroSum > 178.0 && gyroSum < 314.0);
}

void TestMultiPosition::aLogWithTooFewPosesIsRefused() {
  // The Table 1 plan turns without a dwell: a still at each end, nothing between.
  const SensorSpec spec = testing::presetSpec("mems-paper-table1.json");
  const std::vector<ImuSample> samples = planSession(spec, drawTrueErrors(spec, 8), 8, true);
  try {
    multiPositionCalibration(samples, spec);
    QFAIL("no error for a log of two still poses");
  } catch (const MultiPositionError& e) {
    const QString message = QString::fromStdString(e.what());
    QVERIFY2(message.contains(QStringLiteral("the log holds 2 still poses of at least 1.0 s")) &&
                 message.contains(QStringLiteral("a pose on every face, or at least 9 poses spread over the sphere")),
             qPrintable(message));
  }
}

void TestMultiPosition::missingFacesAreNamed() {
  // Turns about x only never put x up or down: the accelerometer terms along x are left
  // undetermined, and the notes say what the log lacks.
  const SensorSpec spec = consumerSpec();
  const RotationSequence path = rotationsPath("+x,+x,+x", spec);
  const MultiPositionResult r =
      multiPositionCalibration(testing::simulateSession(spec, path, drawTrueErrors(spec, 9), 9), spec);
  QString notes;
  for (const std::string& note : r.notes) notes += QString::fromStdString(note) + QLatin1Char('\n');
  QVERIFY2(notes.contains(QStringLiteral("none with x up, x down")) &&
               notes.contains(QStringLiteral("the coarse stage needs a pose on every face")),
           qPrintable(notes));
  QVERIFY2(notes.contains(QStringLiteral("not determined by the poses and motions")) &&
               notes.contains(QStringLiteral("Kaxx")),
           qPrintable(notes));
}

QTEST_GUILESS_MAIN(TestMultiPosition)
#include "test_multi_position.moc"
