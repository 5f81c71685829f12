// The calibration filter on simulated sessions against truth: the paper's Table 1
// scenario, a Monte Carlo NEES check of the printed sigma, unobservable terms, bad
// starts, and the zero-velocity innovation test.
#include <QtTest>

#include "imucal/model/chi_square.h"
#include "heavy_test.h"
#include "simulation_support.h"
#include <cmath>

#include "imucal/filter/calibration_filter.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/plan/path_planner.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

std::vector<ImuSample> simulate(const SensorSpec& spec, const RotationSequence& path, const ErrorTerms& truth,
                                std::uint64_t seed) {
  return testing::simulateSession(spec, path, truth, seed);
}

/// sum over the 21 terms of ((estimate - truth) / sigma)^2.
double normalizedError(const CalibrationSnapshot& s, const ErrorTerms& truth) {
  return inSigmas(s.estimate - truth.toVector(), s.sigma).squaredNorm();
}

/// Twelve turns visiting every face, 10 s still after each: 600 s.
RotationSequence twelveTurns(SensorSpec& spec) {
  spec.plan.dwell = 10.0;
  return rotationsPath("+x,+y,-z,-x,+z,-y,+y,+x,-y,+z,-x,-z", spec);
}

}  // namespace

class TestCalibrationFilter : public QObject {
  Q_OBJECT
 private slots:
  void paperTableOneScenario_data();
  void paperTableOneScenario();
  void denseReferenceGivesTheSameFilter();
  void monteCarloNeesIsInsideItsBand_data();
  void monteCarloNeesIsInsideItsBand();
  void stillLogLeavesScaleFactorsUnobserved();
  void logThatStartsMovingIsRejected();
  void logTooShortIsRejected();
  void clippedGyroLetsTheAttitudeGo();
  void bumpDuringStillIsReported();
  void knockDuringStillIsSetAside();
  void spikeThatTurnsTheAttitudeIsLevelledAgain();
  void divergenceGoesBackToTheLastStill();
  void tacticalGradeGyrocompasses();
  void gSensitiveModelMeasuresTheStillRate();
};

void TestCalibrationFilter::paperTableOneScenario_data() {
  QTest::addColumn<bool>("planned");
  QTest::newRow("classic-19-position") << false;
  QTest::newRow("greedy plan") << true;
}

void TestCalibrationFilter::paperTableOneScenario() {
  // Paper Table 1 spec, Table 2 truth (every term at its spec value, positive), at
  // 3 deg/s along the classic 19-position path and along the greedy plan: each
  // estimate within 3 sigma of the truth.
  QFETCH(bool, planned);
  const SensorSpec spec = SensorSpec::defaults();
  const ErrorTerms truth = spec.termsAtSpecMagnitude();
  const RotationSequence path = planned ? planPath(spec).sequence : namedPath("classic-19-position", spec);
  const auto samples = simulate(spec, path, truth, 1);
  const CalibrationRun run = calibrateLog(samples, spec);
  QVERIFY(!run.failed);
  const TermVector t = truth.toVector();
  for (int i = 0; i < kBaseTermCount; ++i) {
    const double z = (run.final.estimate(i) - t(i)) / run.final.sigma(i);
    QVERIFY2(std::abs(z) < 3.0, qPrintable(QStringLiteral("%1: %2 sigma").arg(QLatin1String(kTermNames[i].data(), int(kTermNames[i].size()))).arg(z)));
  }
  // The history is at about 10 Hz over the whole log, and the filter saw every turn.
  QVERIFY(std::abs(double(run.history.size()) - 10.0 * path.totalTime()) < 5.0);
  QCOMPARE(run.turns.size(), path.turns.size());
  // Along the plan every term is observable: the planned target is reached.
  if (planned) QVERIFY(run.final.observability.head(spec.termCount()).minCoeff() >= spec.plan.targetObservability);
}

void TestCalibrationFilter::denseReferenceGivesTheSameFilter() {
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.initialStill = spec.plan.finalStill = 20.0;
  const ErrorTerms truth = drawTrueErrors(spec, 4);
  const auto samples = simulate(spec, rotationsPath("+x,+y", spec), truth, 4);
  const CalibrationRun structured = calibrateLog(samples, spec);
  const CalibrationRun dense = calibrateLog(samples, spec, CalibrationFilter::Covariance::DenseReference);
  for (int i = 0; i < kBaseTermCount; ++i) {
    QVERIFY(std::abs(structured.final.sigma(i) / dense.final.sigma(i) - 1.0) < 1e-6);
    QVERIFY(std::abs(structured.final.estimate(i) - dense.final.estimate(i)) < 1e-6 * dense.final.sigma(i));
  }
}

void TestCalibrationFilter::monteCarloNeesIsInsideItsBand_data() {
  QTest::addColumn<double>("updateRate");
  QTest::addColumn<double>("zuptSigma");
  QTest::addColumn<bool>("consistent");
  // A simulated unit at rest is exactly still: with updates at 10 Hz (so the trapezoid
  // rule's sample-to-sample noise correlation does not matter) and a zero-motion sigma
  // that says so, the model is the simulation's and the NEES must be in its band. The
  // paper's 0.01 m/s and 0.01 m at every sample claim less than the data holds: the
  // sigma is then conservative (never overconfident).
  QTest::newRow("model matches the simulation: 10 Hz, 1e-5") << 10.0 << 1e-5 << true;
  QTest::newRow("paper: 100 Hz, 0.01 m/s, 0.01 m") << 100.0 << 0.01 << false;
}

void TestCalibrationFilter::monteCarloNeesIsInsideItsBand() {
  IMUCAL_HEAVY_TEST();
  QFETCH(double, updateRate);
  QFETCH(double, zuptSigma);
  QFETCH(bool, consistent);
  SensorSpec spec = SensorSpec::defaults();
  spec.filter.updateRate = updateRate;
  spec.filter.zuptSigma = spec.filter.positionSigma = zuptSigma;
  const RotationSequence path = twelveTurns(spec);
  const int runs = 20;
  double sum = 0.0;
  for (int seed = 1; seed <= runs; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, 1000 + seed);  // from the prior, random signs
    const CalibrationRun run = calibrateLog(simulate(spec, path, truth, std::uint64_t(seed)), spec);
    sum += normalizedError(run.final, truth);
  }
  const double mean = sum / runs;
  const double dof = 21.0 * runs;
  const double low = chiSquareQuantile(dof, -kNormal975) / runs, high = chiSquareQuantile(dof, kNormal975) / runs;
  qInfo("mean NEES %.2f, 95 %% band [%.2f, %.2f]", mean, low, high);
  QVERIFY2(mean < high, qPrintable(QString::number(mean)));
  if (consistent) QVERIFY2(mean > low, qPrintable(QString::number(mean)));
}

void TestCalibrationFilter::stillLogLeavesScaleFactorsUnobserved() {
  // Two minutes still: the biases of the horizontal axes become observable, the gyro
  // scale factors and non-orthogonality cannot (sigma stays at the prior).
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.initialStill = 120.0;
  spec.plan.finalStill = 0.0;
  RotationSequence still;
  still.initialStill = 120.0;
  const CalibrationRun run = calibrateLog(simulate(spec, still, drawTrueErrors(spec, 2), 2), spec);
  for (int i = 6; i < 15; ++i) QVERIFY2(run.final.observability(i) < 1.01, kTermNames[i].data());
  QVERIFY(run.final.observability(0) > 3.0);  // Bgx: tilt drift on a level unit
}

void TestCalibrationFilter::logThatStartsMovingIsRejected() {
  SensorSpec spec = SensorSpec::defaults();
  RotationSequence path = rotationsPath("+x", spec);
  path.initialStill = 0.0;
  const auto samples = simulate(spec, path, {}, 3);
  try {
    calibrateLog(samples, spec);
    QFAIL("a log that starts moving was accepted");
  } catch (const CalibrationInputError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("must start with the unit still for at least 10.0 s")),
             e.what());
  }
}

void TestCalibrationFilter::logTooShortIsRejected() {
  SensorSpec spec = SensorSpec::defaults();
  RotationSequence path;
  path.initialStill = 6.0;
  try {
    calibrateLog(simulate(spec, path, {}, 3), spec);
    QFAIL("a 6 s log was accepted");
  } catch (const CalibrationInputError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("too short")), e.what());
  }
}

void TestCalibrationFilter::clippedGyroLetsTheAttitudeGo() {
  // Turns at 3 deg/s mean peak at 3.1 deg/s; a full scale of 3.05 deg/s clips each
  // plateau. The filter says so, once a clipped stretch, and stays in its model: the
  // still periods after each turn find the attitude again instead of the clipped
  // rate's error being taken for a scale factor.
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.range = 3.05 * units::kDeg;
  const RotationSequence path = rotationsPath("+x,+y,-x,-y", spec);
  const ErrorTerms truth = drawTrueErrors(spec, 7);
  const CalibrationRun run = calibrateLog(simulate(spec, path, truth, 7), spec);
  QVERIFY(!run.failed);
  int clipped = 0;
  for (const FilterEvent& e : run.events)
    if (QString::fromStdString(e.message).contains(QStringLiteral("the gyro reads its full scale"))) ++clipped;
  QCOMPARE(clipped, 4);
  const TermVector z = inSigmas(run.final.estimate - truth.toVector(), run.final.sigma);
  qInfo("largest error of the clipped log: %.2f sigma", z.cwiseAbs().maxCoeff());
  QVERIFY(z.cwiseAbs().maxCoeff() < 4.0);
}

void TestCalibrationFilter::bumpDuringStillIsReported() {
  // Someone pushes the unit 2 cm along x and back within a second, in the middle of a
  // still period: the zero-velocity assumption is wrong there and the innovation test
  // must say so.
  SensorSpec spec = SensorSpec::defaults();
  RotationSequence path;
  path.initialStill = 60.0;
  auto samples = simulate(spec, path, drawTrueErrors(spec, 5), 5);
  const double twoPi = 2.0 * units::kPi;
  for (ImuSample& s : samples)
    if (s.t > 30.0 && s.t < 31.0) s.accel.x() += 0.02 * twoPi * twoPi * std::cos(twoPi * (s.t - 30.0)) / 2.0;
  const CalibrationRun run = calibrateLog(samples, spec);
  bool warned = false;  // the innovation test's warning, or the stretch set aside
  for (const FilterEvent& e : run.events) {
    const QString message = QString::fromStdString(e.message);
    warned = warned || (e.severity == FilterEvent::Severity::Warning &&
                        (message.contains(QStringLiteral("zero-velocity assumption violated")) ||
                         message.contains(QStringLiteral("the unit moved while it should be still"))) &&
                        e.t > 30.0 && e.t < 34.0);
  }
  QVERIFY(warned);
  // Without the bump, no warning.
  const CalibrationRun clean = calibrateLog(simulate(spec, path, drawTrueErrors(spec, 5), 5), spec);
  for (const FilterEvent& e : clean.events) QVERIFY2(e.severity == FilterEvent::Severity::Info, e.message.c_str());
}

void TestCalibrationFilter::knockDuringStillIsSetAside() {
  // A knock the accelerometer reads as 2 g for 50 ms (1 m/s that never was) in the
  // still after the sixth turn of twelve: the stretch from the knock until the unit is
  // found still again is set aside, named, and the calibration is as good as without it:
  // sum (error/sigma)^2 within the chi-square bound of 21 terms at 0.1 % (before the
  // gate, such a knock left no result: README, robust updates).
  SensorSpec spec = SensorSpec::defaults();
  const RotationSequence path = twelveTurns(spec);
  const ErrorTerms truth = drawTrueErrors(spec, 13);
  std::vector<ImuSample> samples = simulate(spec, path, truth, 13);
  const double knock = path.initialStill + 6.0 * (path.turns.front().duration() + spec.plan.dwell) - 5.0;
  for (ImuSample& s : samples)
    if (s.t >= knock && s.t < knock + 0.05) s.accel.y() += 2.0 * 9.8;
  const CalibrationRun run = calibrateLog(samples, spec);
  QVERIFY(!run.failed);
  QCOMPARE(int(run.setAside.size()), 1);
  const auto [from, to] = run.setAside.front();
  QVERIFY2(from >= knock - 0.02 && from < knock + 0.05 && to > knock + 0.05 && to < knock + 4.0,
           qPrintable(QStringLiteral("set aside %1-%2 s, the knock at %3 s").arg(from).arg(to).arg(knock)));
  int named = 0;
  for (const FilterEvent& e : run.events)
    if (e.severity == FilterEvent::Severity::Warning &&
        QString::fromStdString(e.message).contains(QStringLiteral("the unit moved while it should be still")) &&
        QString::fromStdString(e.message).contains(QStringLiteral("set aside")))
      ++named;
  QCOMPARE(named, 1);
  const double nees = normalizedError(run.final, truth);
  qInfo("knocked log: sum (error/sigma)^2 %.1f over 21 terms", nees);
  QVERIFY(nees < chiSquareQuantile(21.0, kNormal999));
  // Without the knock nothing is set aside.
  QVERIFY(calibrateLog(simulate(spec, path, truth, 13), spec).setAside.empty());
}

namespace {

/// The twelve-turn Table 1 session of seed 13, one sample of it (5 s before the end of
/// the still after the sixth turn) replaced by `spike`; returns that sample's time.
double spikeInTheSixthStill(std::vector<ImuSample>& samples, const SensorSpec& spec, const RotationSequence& path,
                            const Eigen::Vector3d& spike) {
  const double at = path.initialStill + 6.0 * (path.turns.front().duration() + spec.plan.dwell) - 5.0;
  for (ImuSample& s : samples)
    if (s.t >= at) {
      s.gyro = spike;
      return s.t;
    }
  return at;
}

/// How many events say `text`.
int eventsSaying(const CalibrationRun& run, const char* text) {
  int n = 0;
  for (const FilterEvent& e : run.events) n += QString::fromStdString(e.message).contains(QLatin1String(text)) ? 1 : 0;
  return n;
}

}  // namespace

void TestCalibrationFilter::spikeThatTurnsTheAttitudeIsLevelledAgain() {
  // One sample of 100 rad/s on each axis (a corrupted line that still parses): the
  // strapdown turns by about 80 deg that the unit never turned. The still after the
  // stretch set aside shows the tilt off by far more than the degree the stretch lets
  // go, and levels the attitude again from its mean force: one stretch, named, and the
  // calibration as good as without it (chi-square bound of 21 terms at 0.1 %). Without
  // the levelling every update after the spike was set aside again, one stretch per
  // update to the end of the log.
  SensorSpec spec = SensorSpec::defaults();
  const RotationSequence path = twelveTurns(spec);
  const ErrorTerms truth = drawTrueErrors(spec, 13);
  std::vector<ImuSample> samples = simulate(spec, path, truth, 13);
  const double spike = spikeInTheSixthStill(samples, spec, path, Eigen::Vector3d(100.0, -100.0, 100.0));
  const CalibrationRun run = calibrateLog(samples, spec);
  for (const FilterEvent& e : run.events) qInfo("%s", e.message.c_str());
  QVERIFY(!run.failed);
  QCOMPARE(int(run.setAside.size()), 1);
  const auto [from, to] = run.setAside.front();
  QVERIFY2(from >= spike - 0.02 && from <= spike && to < spike + 4.0,
           qPrintable(QStringLiteral("set aside %1-%2 s, the spike at %3 s").arg(from).arg(to).arg(spike)));
  QCOMPARE(eventsSaying(run, "levelled again from its mean force"), 1);
  const double nees = normalizedError(run.final, truth);
  qInfo("spiked log: set aside %.2f-%.2f s, sum (error/sigma)^2 %.1f over 21 terms", from, to, nees);
  QVERIFY(nees < chiSquareQuantile(21.0, kNormal999));
}

void TestCalibrationFilter::divergenceGoesBackToTheLastStill() {
  // A source that does not check its input (the readers refuse rates beyond 1e5 rad/s)
  // passes one sample of 1e150 rad/s: the covariance overflows. Divergence is local:
  // the filter goes back to its checkpoint at the last trustworthy still (at most 1 s
  // before), sets aside the log from there until the unit is still again, levels the
  // attitude there and goes on; the result is as good as without the sample.
  SensorSpec spec = SensorSpec::defaults();
  const RotationSequence path = twelveTurns(spec);
  const ErrorTerms truth = drawTrueErrors(spec, 13);
  std::vector<ImuSample> samples = simulate(spec, path, truth, 13);
  const double spike = spikeInTheSixthStill(samples, spec, path, Eigen::Vector3d::Constant(1e150));
  const CalibrationRun run = calibrateLog(samples, spec);
  for (const FilterEvent& e : run.events) qInfo("%s", e.message.c_str());
  QVERIFY(!run.failed);
  QCOMPARE(eventsSaying(run, "the filter diverged ("), 1);
  QCOMPARE(eventsSaying(run, "goes back to the last trustworthy still"), 1);
  QCOMPARE(int(run.setAside.size()), 1);
  const auto [from, to] = run.setAside.front();
  QVERIFY2(from >= spike - 1.1 && from < spike && to > spike && to < spike + 4.0,
           qPrintable(QStringLiteral("set aside %1-%2 s, the sample at %3 s").arg(from).arg(to).arg(spike)));
  QVERIFY(run.final.estimate.allFinite() && run.final.sigma.allFinite());
  const double nees = normalizedError(run.final, truth);
  qInfo("diverged log: set aside %.2f-%.2f s, sum (error/sigma)^2 %.1f over 21 terms", from, to, nees);
  QVERIFY(nees < chiSquareQuantile(21.0, kNormal999));
}

void TestCalibrationFilter::tacticalGradeGyrocompasses() {
  // A tactical-grade unit (0.05 deg/h bias, far below the 11.5 deg/h horizontal Earth
  // rate at 40 deg) finds its heading itself: placed at 30 deg while the spec says 0.
  SensorSpec truthSpec = SensorSpec::defaults();
  truthSpec.gyro.bias = 0.05 * units::kDegPerHour;
  truthSpec.gyro.arw = 0.005 * units::kDegPerSqrtHour;
  truthSpec.site.heading = 30.0 * units::kDeg;
  RotationSequence still;
  still.initialStill = 120.0;
  const ErrorTerms truth = drawTrueErrors(truthSpec, 6);
  const auto samples = simulate(truthSpec, still, truth, 6);
  SensorSpec spec = truthSpec;
  spec.site.heading = 0.0;
  QVERIFY(headingSource(spec) == HeadingSource::Gyrocompass);
  CalibrationFilter filter(spec);
  for (const ImuSample& s : samples) filter.push(s);
  filter.finish();
  const Eigen::Vector3d x_n = filter.startAttitude() * Eigen::Vector3d::UnitX();
  const double heading = std::atan2(x_n.x(), x_n.y());
  const double sigma = filter.startHeadingSigma();
  qInfo("heading %.3f deg, 1-sigma %.3f deg", heading / units::kDeg, sigma / units::kDeg);
  QVERIFY(sigma < 1.0 * units::kDeg);
  QVERIFY2(std::abs(heading - 30.0 * units::kDeg) < 3.0 * sigma, qPrintable(QString::number(heading / units::kDeg)));
  // The paper's MEMS (20 deg/h) cannot: it takes the spec's heading.
  QVERIFY(headingSource(SensorSpec::defaults()) == HeadingSource::Spec);
}

void TestCalibrationFilter::gSensitiveModelMeasuresTheStillRate() {
  // With G the filter has the zero-rotation update (README): on a level unit still for
  // 60 s, the vertical gyro error Bgz + (G f)_z is measured by the mean rate alone, so its
  // variance is the closed form of one scalar measurement of variance ARW^2 / T with
  // the prior sigma_b^2 + sigma_G^2 g^2; without G nothing observes Bgz. The filter runs
  // kStillCoreMargin behind the samples it is given, and finish() catches up.
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  RotationSequence still;
  still.initialStill = 60.0;
  const auto samples = simulate(spec, still, drawTrueErrors(spec, 4), 4);
  CalibrationFilter filter(spec);
  for (const ImuSample& s : samples) filter.push(s);
  QVERIFY(std::abs(filter.snapshot().t - (samples.back().t - kStillCoreMargin)) < 1.5 / spec.sampleRate);
  filter.finish();
  QCOMPARE(filter.snapshot().t, samples.back().t);

  // The measured combination is Bgz + (G f)_z with f the specific force the unit reads:
  // (0, 0, g) plus the accelerometer errors, whose horizontal milli-g times the prior of
  // Gzx and Gzy is not negligible here.
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples) f += s.accel / double(samples.size());
  TermVector a = TermVector::Zero();
  a(2) = 1.0;  // Bgz
  for (int j = 0; j < 3; ++j) a(kGSensitivityOffset + 3 * j + 2) = f(j);  // Gzx fx + Gzy fy + Gzz fz
  const double measured = spec.gyro.arw * spec.gyro.arw / (samples.back().t - samples.front().t);
  const double prior = std::pow(spec.gyro.bias, 2) + std::pow(spec.gyro.gSensitivity, 2) * f.squaredNorm();
  const double expected = prior * measured / (prior + measured);
  const double variance = a.dot(filter.termCovariance() * a);
  qInfo("sigma of Bgz + (G f)_z %.4f deg/h, closed form %.4f deg/h", std::sqrt(variance) / units::kDegPerHour,
        std::sqrt(expected) / units::kDegPerHour);
  QVERIFY(std::abs(std::sqrt(variance / expected) - 1.0) < 0.01);

  SensorSpec withoutG = SensorSpec::defaults();
  const CalibrationRun run = calibrateLog(simulate(withoutG, still, drawTrueErrors(withoutG, 4), 4), withoutG);
  QVERIFY(run.final.sigma(2) > 0.99 * withoutG.gyro.bias);
}

QTEST_GUILESS_MAIN(TestCalibrationFilter)
#include "test_calibration_filter.moc"
