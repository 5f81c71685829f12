// The planner's searches (plan_search.h) and targets (plan_target.h): beam search never
// ends later than greedy over a grid of k and d, the same plans on one thread as on all
// cores, the shortest search on Table 1 and a
// proof it gives checked by trying every shorter plan, and targets in sigma met by the
// prediction and by the filter on simulated data (Table 1 and the consumer preset).
#include <QtTest>
#include <cmath>
#include <map>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_tree.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

SensorSpec preset(bool tableThree) {
  return testing::presetSpec(tableThree ? "mems-paper-table3.json" : "mems-paper-table1.json");
}

QString axes(const Plan& plan) {
  QString s;
  for (const PlannedStep& step : plan.steps) s += QString::fromStdString(step.turn.axis.name());
  return s;
}

/// Targets in display units as a user writes them (plan.target_sigma), no target degree.
SensorSpec withTargetSigma(SensorSpec spec, double gyroBiasDegH, double gyroScalePpm, double gyroNonorthArcsec,
                           double accelBiasUg, double accelScalePpm, double accelNonorthArcsec) {
  spec.plan.targetObservability = 0.0;
  spec.plan.targetSigma = {gyroBiasDegH * units::kDegPerHour, gyroScalePpm * units::kPpm,
                           gyroNonorthArcsec * units::kArcsec, accelBiasUg * units::kMicroG,
                           accelScalePpm * units::kPpm, accelNonorthArcsec * units::kArcsec};
  return spec;
}

/// The terms whose sigma is above target * (1 + slack), by name.
QString termsAboveTarget(const TermVector& sigma, const TermVector& target, double slack) {
  QString names;
  for (int i = 0; i < kTermCount; ++i)
    if (target(i) > 0.0 && sigma(i) > target(i) * (1.0 + slack))
      names += QStringLiteral("%1 %2 > %3; ").arg(QString::fromUtf8(kTermNames[std::size_t(i)].data()),
                                                  QString::number(sigma(i)), QString::number(target(i)));
  return names;
}

}  // namespace

class TestPlanSearch : public QObject {
  Q_OBJECT
 private slots:
  void beamIsNeverLongerThanGreedy_data();
  void beamIsNeverLongerThanGreedy();
  void oneThreadGivesTheSamePlans_data();
  void oneThreadGivesTheSamePlans();
  void shortestSearchOnTableOne();
  void shortestSearchProvesWhatItSays();
  void targetSigmaIsMetInTheAnalysis();
  void targetSigmaIsMetInSimulation_data();
  void targetSigmaIsMetInSimulation();
  void noTargetCannotBePlanned();

 private:
  std::map<bool, Plan> greedy_;  ///< per preset (Table 3 or not)
};

void TestPlanSearch::beamIsNeverLongerThanGreedy_data() {
  QTest::addColumn<bool>("tableThree");
  QTest::addColumn<int>("k");
  QTest::addColumn<int>("d");
  for (bool tableThree : {false, true})
    for (int k : {1, 2, 6, 12})
      for (int d : {1, 2, 3})
        QTest::newRow(qPrintable(QStringLiteral("Table %1, k=%2 d=%3").arg(tableThree ? 3 : 1).arg(k).arg(d)))
            << tableThree << k << d;
}

void TestPlanSearch::beamIsNeverLongerThanGreedy() {
  // Each search is cut at 3 s (the wide ones do not finish in it, less still under a
  // sanitizer): the guarantee holds at any point after the greedy plan, the first
  // finished plan beam search holds (0.06 s here; the cut applies to it too).
  QFETCH(bool, tableThree);
  QFETCH(int, k);
  QFETCH(int, d);
  const SensorSpec spec = preset(tableThree);
  if (!greedy_.count(tableThree)) greedy_[tableThree] = planPath(spec);
  const Plan& greedy = greedy_[tableThree];
  PlanOptions options;
  options.method = PlanOptions::Method::Beam;
  options.beamWidth = k;
  options.lookahead = d;
  options.timeLimit = 3.0;
  const Plan beam = planPath(spec, options);
  qInfo("greedy %d turns %.0f s; beam %d turns %.0f s (%s)", int(greedy.steps.size()), greedy.totalTime,
        int(beam.steps.size()), beam.totalTime, qPrintable(axes(beam)));
  QCOMPARE(QString::fromStdString(beam.termination), QStringLiteral("target"));
  QVERIFY(beam.totalTime <= greedy.totalTime);
}

void TestPlanSearch::oneThreadGivesTheSamePlans_data() {
  QTest::addColumn<int>("method");
  QTest::newRow("beam k=2 d=2, Table 3") << int(PlanOptions::Method::Beam);
  QTest::newRow("shortest, Table 1 with target 2") << int(PlanOptions::Method::Shortest);
}

void TestPlanSearch::oneThreadGivesTheSamePlans() {
  // The candidates of a step run on all cores; the plan must not depend on it.
  QFETCH(int, method);
  PlanOptions options;
  options.method = PlanOptions::Method(method);
  const bool shortest = options.method == PlanOptions::Method::Shortest;
  options.beamWidth = options.lookahead = shortest ? 1 : 2;
  SensorSpec spec = preset(!shortest);
  if (shortest) spec.plan.targetObservability = 2.0;
  const Plan all = planPath(spec, options);
  options.serial = true;
  const Plan one = planPath(spec, options);
  QCOMPARE(axes(one), axes(all));
  QCOMPARE(one.finalObservability, all.finalObservability);
  QCOMPARE(one.fewestTurnsProved, all.fewestTurnsProved);
}

void TestPlanSearch::shortestSearchOnTableOne() {
  // Seeded with the greedy plan (k = d = 1), 3 s prove a lower bound (7 turns here,
  // less under a sanitizer) and keep the greedy plan; docs/planner.md has the whole
  // search: 9 turns, 390 s (the paper's time) proved the fewest in 75 s.
  const SensorSpec spec = SensorSpec::defaults();
  PlanOptions options;
  options.method = PlanOptions::Method::Shortest;
  options.timeLimit = 3.0;
  const Plan plan = planPath(spec, options);
  qInfo("shortest: %d turns, %.0f s (%s); no plan of fewer than %d turns", int(plan.steps.size()), plan.totalTime,
        qPrintable(axes(plan)), plan.fewestTurnsProved);
  QCOMPARE(QString::fromStdString(plan.termination), QStringLiteral("target"));
  QVERIFY(plan.totalTime <= planPath(spec).totalTime);
  QVERIFY(plan.fewestTurnsProved >= 1 && plan.fewestTurnsProved <= int(plan.steps.size()));
  QVERIFY(PlanTarget(spec).met(plan.steps.back().observability));
}

void TestPlanSearch::shortestSearchProvesWhatItSays() {
  // A low target, so that the search ends: it proves its plan shortest, and every plan
  // of one turn fewer, tried in full, misses the target.
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.targetObservability = 2.0;
  PlanOptions options;
  options.method = PlanOptions::Method::Shortest;
  const Plan plan = planPath(spec, options);
  const int turns = int(plan.steps.size());
  qInfo("target 2: %d turns (%s)", turns, qPrintable(axes(plan)));
  QCOMPARE(plan.fewestTurnsProved, turns);
  QVERIFY(turns >= 2);
  const PlanTree tree(spec, options);
  std::vector<NodePtr> level{tree.root()};
  for (int depth = 0; depth < turns - 1; ++depth) {
    std::vector<NodePtr> next;
    for (const NodePtr& n : level) {
      QVERIFY(!tree.reachedTarget(*n));
      for (const NodePtr& c : tree.children(n)) next.push_back(c);
    }
    level = std::move(next);
  }
  for (const NodePtr& n : level) QVERIFY(!tree.reachedTarget(*n));
}

void TestPlanSearch::targetSigmaIsMetInTheAnalysis() {
  // Table 1 with targets a user would write (bias 1.5 deg/h and 300 ug, scale 150 ppm,
  // non-orthogonality 40 arcsec): the plan stops when each term meets its own, and the
  // analysis along it (at its finer default step too) agrees.
  const SensorSpec spec = withTargetSigma(SensorSpec::defaults(), 1.5, 150, 40, 300, 150, 40);
  const Plan plan = planPath(spec);
  const PlanTarget target(spec);
  qInfo("target sigma: %d turns, %.0f s (%s)", int(plan.steps.size()), plan.totalTime, qPrintable(axes(plan)));
  QCOMPARE(QString::fromStdString(plan.termination), QStringLiteral("target"));
  QCOMPARE(plan.targetSigma, target.sigma());
  QCOMPARE(termsAboveTarget(plan.finalSigma, plan.targetSigma, 0.0), QString());
  QCOMPARE(termsAboveTarget(analyzePath(plan.sequence, spec).sigma, plan.targetSigma, 0.005), QString());
  // The turn before the last left some term above its target.
  QVERIFY(!target.met(plan.steps[plan.steps.size() - 2].observability));
}

void TestPlanSearch::targetSigmaIsMetInSimulation_data() {
  QTest::addColumn<QString>("preset");
  QTest::addColumn<QVector<double>>("targets");  // gyro bias, scale, non-orth., accel bias, scale, non-orth.
  QTest::newRow("Table 1") << QStringLiteral("mems-paper-table1.json") << QVector<double>{1.5, 150, 40, 300, 150, 40};
  // The consumer unit calibrated to what a user of one asks for.
  QTest::newRow("consumer") << QStringLiteral("consumer-mems-raw.json")
                            << QVector<double>{100, 1000, 300, 1000, 1000, 300};
}

void TestPlanSearch::targetSigmaIsMetInSimulation() {
  // Along the plan, the filter (the whole calibration: coarse stage where the prior needs
  // it, passes to the fixed point) on simulated data, truth drawn from the prior: every
  // sigma at or below its target (1 % for the prediction's step), every error within 3
  // sigma.
  QFETCH(QString, preset);
  QFETCH(QVector<double>, targets);
  const SensorSpec spec = withTargetSigma(testing::presetSpec(preset.toStdString()), targets[0], targets[1],
                                          targets[2], targets[3], targets[4], targets[5]);
  const Plan plan = planPath(spec);
  QCOMPARE(QString::fromStdString(plan.termination), QStringLiteral("target"));
  const std::uint64_t seed = 3;
  const ErrorTerms truth = drawTrueErrors(spec, seed);
  const UnitCalibration c = calibrateUnit(testing::simulateSession(spec, plan.sequence, truth, seed), spec);
  QVERIFY(!c.run.failed);
  qInfo("%d turns, %.0f s; sigma over target at most %.3f", int(plan.steps.size()), plan.totalTime,
        c.run.final.sigma.cwiseQuotient(plan.targetSigma).maxCoeff());
  QCOMPARE(termsAboveTarget(c.run.final.sigma, plan.targetSigma, 0.01), QString());
  const TermVector z = (c.run.final.estimate - truth.toVector()).cwiseQuotient(c.run.final.sigma);
  QVERIFY2(z.cwiseAbs().maxCoeff() <= 3.0, qPrintable(QString::number(z.cwiseAbs().maxCoeff())));
}

void TestPlanSearch::noTargetCannotBePlanned() {
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.targetObservability = 0.0;
  try {
    planPath(spec);
    QFAIL("planned without a target");
  } catch (const PlanError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("no target")), e.what());
  }
}

QTEST_GUILESS_MAIN(TestPlanSearch)
#include "test_plan_search.moc"
