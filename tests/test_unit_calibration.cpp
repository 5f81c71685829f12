// The calibration of a unit (unit_calibration.h): the consumer preset along its own
// plan over 20 seeds, the fixed point (a log compensated with its result calibrates to
// zero), the Table 1 preset as one pass gave it, the prior carried exactly through a
// linearization point, the model check on noise the spec understates, a log without
// poses for the coarse stage, and carried turns with a poorly known heading (a known
// failure).
#include <QtTest>
#include <cmath>

#include "imucal/model/chi_square.h"
#include "imucal/model/number_text.h"
#include "imucal/plan/path_planner.h"
#include "imucal/calibration/unit_calibration.h"
#include "full_rate_check.h"
#include "heavy_test.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

SensorSpec consumerSpec() { return testing::presetSpec("consumer-mems-raw.json"); }

/// bench_filter's consumer log: the consumer unit at 400 Hz, carried through 15 turns of
/// 90 deg at 30 deg/s with 5 s dwells and 90 s stills at either end.
SensorSpec benchConsumerSpec() {
  SensorSpec spec = consumerSpec();
  spec.sampleRate = 400.0;
  spec.plan = testing::presetSpec("mems-paper-table3.json").plan;
  spec.plan.dwell = 5.0;
  return spec;
}
constexpr const char* kBenchTurns = "+x,+y,-z,-x,+z,-y,+y,+x,-y,+z,-x,-z,+x,+y,+z";

TermVector errorInSigmas(const UnitCalibration& c, const ErrorTerms& truth) {
  return inSigmas(c.run.final.estimate - truth.toVector(), c.run.final.sigma);
}

}  // namespace

class TestUnitCalibration : public QObject {
  Q_OBJECT

 private slots:
  void consumerPresetMonteCarlo();
  void aCalibratedLogCalibratesToZero();
  void tableOneIsAsOnePassGaveIt();
  void thePriorPassesExactlyThroughALinearizationPoint();
  void understatedNoiseIsAMismatch();
  void withoutPosesTheCoarseStageIsSkipped();
  void passesThatDoNotConvergeLeaveAResultMarkedSo();
  void theStepFollowsHowThePassesGo();
  void carriedTurnsWithAPoorlyKnownHeading_data();
  void carriedTurnsWithAPoorlyKnownHeading();
  void stillUpdatesAgreeWithFullRate_data();
  void stillUpdatesAgreeWithFullRate();
};

void TestUnitCalibration::consumerPresetMonteCarlo() {
  IMUCAL_HEAVY_TEST();
  // 20 seeds, truths drawn from the prior (errors of 10,000 deg/h, 100 mg, 2 %, 1 deg),
  // along the preset's own plan. A consistent estimator's mean NEES of the 21 terms lies
  // in its 95 % band (chi-square of 420 over 20); |z| > 3 happens with p = 0.0027, so 420
  // term-seeds show 1.1 on average and 5 or more with probability 0.6 %: at most 4 are
  // allowed, and at most one per term (the "within 3 sigma on 19 of 20 seeds").
  const SensorSpec spec = consumerSpec();
  const RotationSequence path = planPath(spec).sequence;
  const int runs = 20;
  testing::NeesTally tally(kBaseTermCount);
  for (int seed = 1; seed <= runs; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, std::uint64_t(seed));
    const UnitCalibration c = calibrateUnit(testing::simulateSession(spec, path, truth, std::uint64_t(seed)), spec);
    QVERIFY(!c.run.failed);
    QVERIFY(c.coarse.has_value());
    QVERIFY2(c.converged, qPrintable(QStringLiteral("seed %1").arg(seed)));
    tally.add(errorInSigmas(c, truth), seed);
  }
  tally.print();
  QVERIFY(tally.mean() > tally.low() && tally.mean() < tally.high());
  QVERIFY(tally.beyond() <= 4);
  QVERIFY(tally.mostBeyondForOneTerm() <= 1);
}

void TestUnitCalibration::aCalibratedLogCalibratesToZero() {
  const SensorSpec spec = consumerSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 31);
  const std::vector<ImuSample> log = testing::simulateSession(spec, planPath(spec).sequence, truth, 31);
  const UnitCalibration first = calibrateUnit(log, spec);
  const UnitCalibration again =
      calibrateUnit(testing::compensated(log, ErrorTerms::fromVector(first.run.final.estimate)), spec);
  const TermVector z = again.run.final.estimate.cwiseQuotient(again.run.final.sigma);
  qInfo("largest term of the compensated log: %.3f sigma", z.cwiseAbs().maxCoeff());
  QVERIFY(z.cwiseAbs().maxCoeff() < 1.0);
}

void TestUnitCalibration::tableOneIsAsOnePassGaveIt() {
  IMUCAL_HEAVY_TEST();
  // Errors of the paper's size are inside the filter's linear range: no coarse stage;
  // re-linearizing moves the estimates by a fraction of a sigma (what one pass's
  // linearization at its running estimate left), keeps the sigmas, and the squared
  // errors in sigmas stay below the 97.5 % quantile of their chi-square (the paper's
  // zero-motion sigmas make the filter conservative, test_calibration_filter).
  const SensorSpec spec = testing::presetSpec("mems-paper-table1.json");
  QVERIFY(!coarseStageNeeded(spec));
  const RotationSequence path = planPath(spec).sequence;
  const int runs = 5;
  double sum = 0.0;
  for (int seed = 1; seed <= runs; ++seed) {
    const ErrorTerms truth = drawTrueErrors(spec, std::uint64_t(seed));
    const std::vector<ImuSample> log = testing::simulateSession(spec, path, truth, std::uint64_t(seed));
    const CalibrationRun once = calibrateLog(log, spec);
    const UnitCalibration c = calibrateUnit(log, spec);
    QVERIFY(c.coarseStage == UnitCalibration::Coarse::NotNeeded);
    QVERIFY(c.converged);
    const double moved = (c.run.final.estimate - once.final.estimate).cwiseQuotient(once.final.sigma).cwiseAbs().maxCoeff();
    const double sigmaRatio = (c.run.final.sigma.cwiseQuotient(once.final.sigma).array() - 1.0).abs().maxCoeff();
    qInfo("seed %d: %zu passes; the fixed point is %.3f sigma from one pass, sigmas within %.2f %%", seed,
          c.passes.size(), moved, 100.0 * sigmaRatio);
    QVERIFY(moved < 0.5);
    QVERIFY(sigmaRatio < 0.02);
    sum += errorInSigmas(c, truth).squaredNorm();
  }
  QVERIFY(sum < chiSquareQuantile(21.0 * runs, kNormal975));
}

void TestUnitCalibration::thePriorPassesExactlyThroughALinearizationPoint() {
  // The prior of the raw unit's terms, expressed around a point and composed back, is
  // itself: compose is linear in the residual terms.
  const SensorSpec spec = consumerSpec();
  const ErrorTerms point = drawTrueErrors(spec, 41);
  TermPrior prior{drawTrueErrors(spec, 42).toVector(), spec.termPriorSigma()};
  const TermPrior residual = residualPrior(prior, point);
  const TermVector back = compose(point, ErrorTerms::fromVector(residual.mean)).toVector();
  QVERIFY((back - prior.mean).cwiseQuotient(prior.sigma).cwiseAbs().maxCoeff() < 1e-12);
  // The sigmas move by what (I + K) makes of them: a few percent for 2 % terms.
  QVERIFY((residual.sigma.cwiseQuotient(prior.sigma).array() - 1.0).abs().maxCoeff() < 0.1);
}

void TestUnitCalibration::understatedNoiseIsAMismatch() {
  // The same log with a spec that claims half the unit's noise: with filter.noise "auto"
  // the log's noise is taken; with "off" the noise check names both, the sigmas are
  // inflated, and the inflated ones cover the errors.
  const SensorSpec spec = consumerSpec();
  const ErrorTerms truth = drawTrueErrors(spec, 51);
  const std::vector<ImuSample> log = testing::simulateSession(spec, planPath(spec).sequence, truth, 51);
  const UnitCalibration honest = calibrateUnit(log, spec);
  QVERIFY(!honest.check.mismatch());
  QVERIFY(!honest.check.noise.apart());
  SensorSpec optimistic = spec;
  optimistic.gyro.arw /= 2.0;
  optimistic.accel.vrw /= 2.0;
  QCOMPARE(optimistic.filter.noiseSetting, OptionSetting::Auto);
  const UnitCalibration measured = calibrateUnit(log, optimistic);
  QVERIFY(!measured.check.mismatch());
  QVERIFY(std::abs(measured.spec.gyro.arw / spec.gyro.arw - 1.0) < 0.2);
  QVERIFY(std::abs(measured.spec.accel.vrw / spec.accel.vrw - 1.0) < 0.2);
  optimistic.filter.noiseSetting = OptionSetting::Off;
  const UnitCalibration c = calibrateUnit(log, optimistic);
  QVERIFY(c.check.noise.apart());
  QVERIFY(c.check.mismatch());
  QVERIFY(c.check.inflation > 1.5);
  QVERIFY(!c.check.findings.empty());
  const QString finding = QString::fromStdString(c.check.findings.front());
  QVERIFY2(finding.contains(QStringLiteral("ARW")) && finding.contains(QStringLiteral("VRW")), qPrintable(finding));
  const CalibrationStages stages = stagesOf(c);
  QVERIFY(stages.mismatch());
  QCOMPARE(stages.inflation, c.check.inflation);
  QVERIFY(errorInSigmas(c, truth).cwiseAbs().maxCoeff() < 3.5);
}

void TestUnitCalibration::withoutPosesTheCoarseStageIsSkipped() {
  // A consumer unit along the Table 1 plan (no dwell: two still poses) cannot have a
  // coarse stage; the calibration says why and the filter runs on the raw samples.
  SensorSpec spec = consumerSpec();
  const SensorSpec tableOne = testing::presetSpec("mems-paper-table1.json");
  const RotationSequence path = planPath(tableOne).sequence;
  const UnitCalibration c = calibrateUnit(testing::simulateSession(spec, path, drawTrueErrors(spec, 61), 61), spec);
  QVERIFY(c.coarseStage == UnitCalibration::Coarse::Skipped);
  QVERIFY(!c.coarseNotes.empty());
  const QString note = QString::fromStdString(c.coarseNotes.front());
  QVERIFY2(note.contains(QStringLiteral("coarse stage skipped: the log holds 2 still poses of at least 1.0 s")) &&
               note.contains(QStringLiteral("outside its linear range")),
           qPrintable(note));
  QCOMPARE(stagesOf(c).coarse, std::string("skipped"));
  QVERIFY(!c.passes.empty());
}

void TestUnitCalibration::passesThatDoNotConvergeLeaveAResultMarkedSo() {
  // One pass from the coarse terms moves them by many sigmas: with filter.max_passes 1
  // that is no fixed point, and the result is that pass's, marked not converged, with
  // the pass's change named; with 2 the same log converges.
  SensorSpec spec = consumerSpec();
  const std::vector<ImuSample> log =
      testing::simulateSession(spec, planPath(spec).sequence, drawTrueErrors(spec, 71), 71);
  spec.filter.maxPasses = 1;
  const UnitCalibration once = calibrateUnit(log, spec);
  QVERIFY(!once.run.failed);
  QVERIFY(!once.converged);
  QVERIFY(!stagesOf(once).converged);
  QVERIFY(once.run.final.sigma.head(21).minCoeff() > 0.0);
  QString said;
  for (const FilterEvent& e : once.run.events)
    if (QString::fromStdString(e.message).startsWith(QStringLiteral("not converged"))) {
      QCOMPARE(e.severity, FilterEvent::Severity::Warning);
      said = QString::fromStdString(e.message);
    }
  const QString change = QString::fromStdString(
      numberText(once.passes.front().largestChange(), "%.3g") + " (" +
      std::string(kTermNames[static_cast<std::size_t>(once.passes.front().largestTerm())]) + ")");
  QVERIFY2(said.contains(QStringLiteral("no fixed point within 1 pass (filter.max_passes)")) && said.contains(change),
           qPrintable(said + QStringLiteral(" / ") + change));
  QVERIFY(once.passes.front().largestChange() > 1.0);
  spec.filter.maxPasses = 2;
  QVERIFY(calibrateUnit(log, spec).converged);
}

void TestUnitCalibration::theStepFollowsHowThePassesGo() {
  // From the third pass, the ratio of the largest change to that term's change in the
  // pass before: oscillating passes (ratio -1) halve the step, creeping ones (0.5) double
  // it, both the secant step s / (1 - ratio) within [kSmallestStep, kLargestStep]; fast
  // ones, and a term whose change grows, keep it.
  auto pass = [](int term, double change, int other = -1, double otherChange = 0.0) {
    CalibrationPass p;
    p.change(term) = change;
    if (other >= 0) p.change(other) = otherChange;
    return p;
  };
  std::vector<CalibrationPass> passes{pass(3, 20.0), pass(3, -12.0)};
  QCOMPARE(nextStep(passes, 1.0), 1.0);  // two passes: the first is beyond the linear range
  passes.push_back(pass(3, 12.0));
  QCOMPARE(nextStep(passes, 1.0), 0.5);  // oscillating
  passes.push_back(pass(3, 6.0));
  QCOMPARE(nextStep(passes, 1.0), 2.0);  // creeping
  QCOMPARE(nextStep(passes, 2.0), kLargestStep);
  passes.push_back(pass(3, -5.9));
  QCOMPARE(nextStep(passes, 0.2), kSmallestStep);
  passes.push_back(pass(3, -1.0));
  QCOMPARE(nextStep(passes, 1.0), 1.0);  // fast (0.17)
  passes.push_back(pass(3, -2.0));
  QCOMPARE(nextStep(passes, 1.0), 1.0);  // growing: no gain to tell from
  // The largest change is another term's, whose change before was small: fast.
  passes.push_back(pass(7, 3.0, 3, 0.5));
  QCOMPARE(nextStep(passes, 1.0), 1.0);
  // The sign and size of the term itself count, not those of the largest before.
  passes.push_back(pass(7, -3.0, 3, 1.0));
  QCOMPARE(nextStep(passes, 1.0), 0.5);
  // Oscillating by less than it would take to double the changes (-0.45, as the passes
  // do that start at their point on the real sessions): the step that ends it.
  passes.push_back(pass(7, 1.35));
  QCOMPARE(nextStep(passes, 1.0), 1.0 / 1.45);
  passes.push_back(pass(7, -0.3));
  QCOMPARE(nextStep(passes, 1.0), 1.0);  // -0.22: fast enough
}

void TestUnitCalibration::carriedTurnsWithAPoorlyKnownHeading_data() {
  QTest::addColumn<double>("headingSigmaArcmin");
  QTest::newRow("heading to 60 arcmin") << 60.0;
  QTest::newRow("heading to 600 arcmin (the preset's)") << 600.0;
}

void TestUnitCalibration::carriedTurnsWithAPoorlyKnownHeading() {
  IMUCAL_HEAVY_TEST();
  // bench_filter's consumer log, seed 1. While every pass's running estimate started at
  // the prior's mean, the coarse stage's errors ran through the strapdown of each carried
  // turn (2 s without an update) and took it beyond the linear model: with the preset's
  // heading sigma of 600 arcmin the calibration set four stretches aside and settled
  // Kgyx and Kgzx 15-18 sigma off (sum 586). Each pass now starts at its own point
  // (CalibrationFilter::start; docs/profile.md, "Where a carried turn leaves the linear
  // range"), and the log calibrates with either heading sigma.
  QFETCH(double, headingSigmaArcmin);
  SensorSpec spec = benchConsumerSpec();
  spec.filter.attitudeSigma(2) = headingSigmaArcmin * units::kArcmin;
  QVERIFY(spec.carried());
  const ErrorTerms truth = drawTrueErrors(spec, 1);
  const UnitCalibration c =
      calibrateUnit(testing::simulateSession(spec, rotationsPath(kBenchTurns, spec), truth, 1), spec);
  QVERIFY(!c.run.failed);
  const double sum = errorInSigmas(c, truth).head(kBaseTermCount).squaredNorm();
  qInfo("%zu passes, %zu stretches set aside, sum (err/sigma)^2 %.1f over 21 terms", c.passes.size(),
        c.run.setAside.size(), sum);
  QVERIFY2(c.converged && c.run.setAside.empty() && sum < chiSquareQuantile(21.0, kNormal999),
           qPrintable(QString::number(sum)));
}

void TestUnitCalibration::stillUpdatesAgreeWithFullRate_data() {
  QTest::addColumn<QString>("preset");
  QTest::addColumn<double>("gSensitivity");  ///< deg/s/g, 0: the 30-state model
  QTest::newRow("Table 1") << "mems-paper-table1.json" << 0.0;
  // With G a span keeps within one zero-rotation window (windowAllowsSpan): spans that
  // moved the windows' ends moved this row's estimates by 0.33 sigma.
  QTest::newRow("consumer with G (the zero-rotation update)") << "consumer-mems-raw.json" << 0.1;
  QTest::newRow("Table 3") << "mems-paper-table3.json" << 0.0;
  QTest::newRow("consumer") << "consumer-mems-raw.json" << 0.0;
}

void TestUnitCalibration::stillUpdatesAgreeWithFullRate() {
  IMUCAL_HEAVY_TEST();
  // Issue 28's bound for a covariance step slower than the zero-motion updates: the
  // still updates spanning three base intervals (filter.still_update_span) leave every
  // estimate within 0.1 of its sigma of the calibration that makes every update, and
  // every sigma within 0.1 % (docs/profile.md). Each preset along its own plan, seed 1.
  QFETCH(QString, preset);
  QFETCH(double, gSensitivity);
  SensorSpec spec = testing::presetSpec(preset.toStdString());
  if (gSensitivity > 0.0) {
    spec.gyro.gSensitivitySetting = OptionSetting::Value;
    spec.gyro.gSensitivity = gSensitivity * units::kDegPerSecond / units::kG;
  }
  QVERIFY(spec.filter.stillUpdateSpan > 1);
  const ErrorTerms truth = drawTrueErrors(spec, 1);
  const testing::FullRateDifference d =
      testing::differenceFromFullRate(testing::simulateSession(spec, planPath(spec).sequence, truth, 1), spec);
  testing::verifyWithinFullRateBound(d);
}

QTEST_GUILESS_MAIN(TestUnitCalibration)
#include "test_unit_calibration.moc"
