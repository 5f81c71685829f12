// The model real MEMS units need (README "Gyro g-sensitivity and a unit carried between
// poses"): Table 1 with g-sensitivity 0.1 deg/s/g (true G drawn from that prior), Table
// 1 carried up to 0.3 m at each turn, both, and both on the consumer preset's errors,
// each along its own plan: the filter's sigma against the covariance analysis, Monte
// Carlo consistency, and the model check on the G session calibrated without
// g-sensitivity. A carried unit calibrated without the option stays consistent on
// Table 1 (its turning sigma factor covers the carry), so there is no mismatch to find
// there.
//
// IMUCAL_MONTE_CARLO_SEEDS (default 20) sets the seeds; the Monte Carlo is a heavy test
// (heavy_test.h).
#include <QtTest>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/model/units.h"
#include "imucal/plan/path_planner.h"
#include "heavy_test.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

enum class Option { GSensitivity, Carry, Both, ConsumerBoth, Every };

/// Table 1 with 4 s dwells: a G of 0.1 deg/s/g turns the attitude by about 1 deg over a
/// turn, outside the filter's linear range, so the coarse stage fits it first from the
/// still poses, which it needs to be 3.3 s at least.
SensorSpec specWith(Option option) {
  if (option == Option::ConsumerBoth) {  // the consumer preset's errors, 5 s dwells, both options
    SensorSpec spec = testing::presetSpec("consumer-mems-raw.json");
    spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
    spec.gyro.gSensitivitySetting = OptionSetting::Value;
    spec.handMotion.carry = 0.3;
    spec.filter.turnClosureSetting = spec.handMotion.holdRateSetting = OptionSetting::Off;
    return spec;
  }
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.dwell = 4.0;
  if (option == Option::Every) {
    // Every model option: both, the turn closure and the rotation during holds, with turns
    // of 3 s whose carry has the specific force the turn closure grows with.
    spec.plan.rotationRate = 30.0 * units::kDegPerSecond;
    spec.filter.turnClosure = 0.8 * units::kDeg;
    spec.handMotion.holdRate = 0.05 * units::kDegPerSecond;
  }
  if (option != Option::Carry) spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  if (option != Option::GSensitivity) spec.handMotion.carry = 0.3;
  return spec;
}

RotationSequence ownPlan(const SensorSpec& spec) {
  const Plan plan = planPath(spec);
  if (plan.termination != "target") qWarning("the plan ends on %s", plan.termination.c_str());
  return plan.sequence;
}

int monteCarloSeeds() {
  bool ok = false;
  const int seeds = qEnvironmentVariableIntValue("IMUCAL_MONTE_CARLO_SEEDS", &ok);
  return ok && seeds > 0 ? seeds : 20;
}

}  // namespace

class TestCarriedGSensitiveUnit : public QObject {
  Q_OBJECT
 private slots:
  void planMakesGObservable();
  void predictionMatchesTheFilter_data();
  void predictionMatchesTheFilter();
  void monteCarloNees_data();
  void monteCarloNees();
  void withoutTheOptionTheModelCheckFires_data();
  void withoutTheOptionTheModelCheckFires();
};

void TestCarriedGSensitiveUnit::planMakesGObservable() {
  const SensorSpec spec = specWith(Option::GSensitivity);
  QCOMPARE(spec.termCount(), 30);
  const PathAnalysis a = analyzePath(ownPlan(spec), spec);
  QCOMPARE(a.termCount, 30);
  for (int i = 0; i < kTermCount; ++i)
    QVERIFY2(a.observability(i) >= spec.plan.targetObservability, kTermNames[i].data());
}

void TestCarriedGSensitiveUnit::predictionMatchesTheFilter_data() {
  QTest::addColumn<int>("option");
  QTest::addColumn<bool>("noise");
  QTest::addColumn<double>("tolerance");
  // Every row within 1 % (the bound). Both options on noisy data were 27 % apart
  // before the zero-rotation update (README): the trace of G only turns the heading,
  // which nothing held while the unit was still. With every option (G, the carry, the
  // turn closure and the rotation during holds in the model) the analysis follows the
  // simulated trajectory, whose carry has the specific force the turn closure grows with;
  // the simulated unit makes the model's noise and no more (the test is of the
  // covariance, which the data do not change).
  QTest::newRow("g-sensitivity, noise-free") << int(Option::GSensitivity) << false << 0.01;
  QTest::newRow("g-sensitivity") << int(Option::GSensitivity) << true << 0.01;
  QTest::newRow("carried") << int(Option::Carry) << true << 0.01;
  QTest::newRow("both, noise-free") << int(Option::Both) << false << 0.01;
  QTest::newRow("both") << int(Option::Both) << true << 0.01;
  QTest::newRow("every option, noise-free") << int(Option::Every) << false << 0.01;
  QTest::newRow("every option") << int(Option::Every) << true << 0.01;
}

void TestCarriedGSensitiveUnit::predictionMatchesTheFilter() {
  // The filter on simulated data (hand carry and all) against the analysis of the ideal
  // path: the same model on both sides, every sigma within the row's tolerance.
  QFETCH(int, option);
  QFETCH(bool, noise);
  QFETCH(double, tolerance);
  const SensorSpec spec = specWith(Option(option));
  const RotationSequence path = ownPlan(spec);
  PathAnalysis predicted = analyzePath(path, spec, 0.0);
  SensorSpec world = spec;  // what the simulator makes
  if (Option(option) == Option::Every) {
    world.filter.turnClosure = world.handMotion.holdRate = 0.0;
    const Trajectory simulated = buildTrajectory(path, world, 7);
    const CovarianceAnalysis analysis(spec, 0.0);
    CovarianceState state = analysis.start(simulated, path.initialStill);
    analysis.propagate(state, simulated, 0.0, simulated.duration());
    predicted.sigma = CovarianceAnalysis::sigma(state);
  }
  // The log compensated with its truth: one pass is then inside its linear range, as
  // the last of calibrateUnit's passes is, with the spec's prior as the analysis has.
  const ErrorTerms truth = drawTrueErrors(spec, 7);
  const CalibrationRun run =
      calibrateLog(testing::compensated(testing::simulateSession(world, path, truth, 7, noise), truth), spec);
  QVERIFY(!run.failed);
  double worst = 0.0;
  int worstTerm = 0;
  for (int i = 0; i < spec.termCount(); ++i) {
    const double difference = std::abs(run.final.sigma(i) / predicted.sigma(i) - 1.0);
    if (difference > worst) {
      worst = difference;
      worstTerm = i;
    }
  }
  qInfo("worst relative sigma difference %.4f (%s)", worst, kTermNames[std::size_t(worstTerm)].data());
  QVERIFY(worst < tolerance);
}

void TestCarriedGSensitiveUnit::monteCarloNees_data() {
  QTest::addColumn<int>("option");
  QTest::newRow("g-sensitivity 0.1 deg/s/g") << int(Option::GSensitivity);
  QTest::newRow("carried 0.3 m") << int(Option::Carry);
  QTest::newRow("both") << int(Option::Both);
  QTest::newRow("consumer unit, both") << int(Option::ConsumerBoth);
}

void TestCarriedGSensitiveUnit::monteCarloNees() {
  IMUCAL_HEAVY_TEST();
  // A consistent estimator's mean NEES of its n terms over 20 seeds lies in its 95 %
  // band (chi-square of 20 n, over 20); |z| > 3 has p = 0.0027, so 600 term-seeds
  // show 1.6 on average and 6 or more with probability 0.6 %: at most 5 are allowed,
  // and at most one per term (the "within 3 sigma on 19 of 20 seeds").
  QFETCH(int, option);
  const SensorSpec spec = specWith(Option(option));
  const RotationSequence path = ownPlan(spec);
  const int runs = monteCarloSeeds();
  testing::NeesTally tally(spec.termCount());
  for (int seed = 1; seed <= runs; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, std::uint64_t(seed));
    const UnitCalibration c = calibrateUnit(testing::simulateSession(spec, path, truth, std::uint64_t(seed)), spec);
    QVERIFY(!c.run.failed);
    QVERIFY2(c.converged, qPrintable(QStringLiteral("seed %1").arg(seed)));
    tally.add(inSigmas(c.run.final.estimate - truth.toVector(), c.run.final.sigma), seed);
  }
  tally.print();
  QVERIFY(tally.mean() > tally.low() && tally.mean() < tally.high());
  QVERIFY(tally.beyond() <= 5);
  QVERIFY(tally.mostBeyondForOneTerm() <= 1);
}

void TestCarriedGSensitiveUnit::withoutTheOptionTheModelCheckFires_data() {
  QTest::addColumn<int>("option");
  QTest::addColumn<QString>("named");
  QTest::newRow("g-sensitivity") << int(Option::GSensitivity) << QStringLiteral("gyro.g_sensitivity_deg_s_g");
  QTest::newRow("both, the G") << int(Option::Both) << QStringLiteral("gyro.g_sensitivity_deg_s_g");
}

void TestCarriedGSensitiveUnit::withoutTheOptionTheModelCheckFires() {
  // The same session calibrated with the spec of Table 1 as it was (no G, turning in
  // place): the model check must say that the model does not fit, and which option
  // would have held what it saw.
  QFETCH(int, option);
  QFETCH(QString, named);
  const SensorSpec spec = specWith(Option(option));
  const ErrorTerms truth = drawTrueErrors(spec, 3);
  const std::vector<ImuSample> samples = testing::simulateSession(spec, ownPlan(spec), truth, 3);
  const UnitCalibration c = calibrateUnit(samples, SensorSpec::defaults());
  std::string findings;
  for (const std::string& f : c.check.findings) findings += f + "\n";
  qInfo("inflation %.2f; findings:\n%s", c.check.inflation, findings.c_str());
  QVERIFY(c.check.inflation > 1.0);
  QVERIFY2(findings.find(named.toStdString()) != std::string::npos, findings.c_str());
}

QTEST_GUILESS_MAIN(TestCarriedGSensitiveUnit)
#include "test_carried_g_sensitive_unit.moc"
