// The path planner and the covariance-only analysis: the paper's scenarios, greedy
// against beam search of width 1 (the searches' guarantees are in test_plan_search), the
// coarse propagation step against full rate, the prediction against the filter on
// simulated data, plans from a session's present state (re-planning) and the turns an
// operator made, and specs that cannot be planned.
#include <QtTest>

#include "heavy_test.h"

#include "imucal/filter/calibration_filter.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/plan/path_planner.h"
#include "imucal/plan/turns_made.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

/// The presets of the paper's Table 1 (simulation) and Table 3 (hand calibration:
/// 40 deg/h, 400 Hz, 30 deg/s, 90 s still, r_max 50, noise x10 while turning).
SensorSpec preset(bool tableThree) {
  return io::readSensorSpec(std::string(IMUCAL_SOURCE_DIR "/resources/presets/") +
                            (tableThree ? "mems-paper-table3.json" : "mems-paper-table1.json"));
}

QString axes(const Plan& plan) {
  QString s;
  for (const PlannedStep& step : plan.steps) s += QString::fromStdString(step.turn.axis.name());
  return s;
}

/// Over the terms the model has (b's non-zero ones; b = 1 for an observability).
double worstRelativeDifference(const TermVector& a, const TermVector& b) {
  const int n = termCountOf(b);
  return (a.head(n).cwiseQuotient(b.head(n)) - TermVector::Ones().head(n)).cwiseAbs().maxCoeff();
}

PlanOptions beam(int k, int d) {
  PlanOptions o;
  o.method = PlanOptions::Method::Beam;
  o.beamWidth = k;
  o.lookahead = d;
  return o;
}

}  // namespace

class TestPathPlanner : public QObject {
  Q_OBJECT
 private slots:
  void greedyReachesTheTargetOnTableOne();
  void beamOfOneIsExactlyGreedy_data();
  void beamOfOneIsExactlyGreedy();
  void referencePlannerGivesTheSamePlan();
  void coarseStepKeepsSigmaWithinHalfAPercent_data();
  void coarseStepKeepsSigmaWithinHalfAPercent();
  void predictionMatchesTheFilterOnSimulatedData();
  void classicPathLeavesTermsBelowTarget();
  void planFromAStartContinuesThePlan();
  void turnsMadeAreFoundFromTheAttitude();
  void unplannableSpecIsRejected_data();
  void unplannableSpecIsRejected();
};

void TestPathPlanner::greedyReachesTheTargetOnTableOne() {
  const SensorSpec spec = SensorSpec::defaults();
  const Plan plan = planPath(spec);
  qInfo("Table 1 greedy: %s, %d turns, %.0f s", qPrintable(axes(plan)), int(plan.steps.size()), plan.totalTime);
  QCOMPARE(QString::fromStdString(plan.termination), QStringLiteral("target"));
  QVERIFY(plan.steps.back().observability.head(spec.termCount()).minCoeff() >= spec.plan.targetObservability);
  QVERIFY(plan.finalObservability.head(spec.termCount()).minCoeff() >= spec.plan.targetObservability);
  // Each step's start follows from the ones before it; the total adds both stills.
  double t = spec.plan.initialStill;
  for (const PlannedStep& s : plan.steps) {
    QCOMPARE(s.start, t);
    t += s.turn.duration() + s.turn.dwell;
  }
  QCOMPARE(plan.totalTime, t + spec.plan.finalStill);
  QCOMPARE(plan.sequence.totalTime(), plan.totalTime);
}

void TestPathPlanner::beamOfOneIsExactlyGreedy_data() {
  QTest::addColumn<bool>("tableThree");
  QTest::addColumn<bool>("perSecond");
  QTest::newRow("Table 1") << false << false;
  QTest::newRow("Table 3") << true << false;
  QTest::newRow("Table 1, per second") << false << true;
}

void TestPathPlanner::beamOfOneIsExactlyGreedy() {
  QFETCH(bool, tableThree);
  QFETCH(bool, perSecond);
  const SensorSpec spec = preset(tableThree);
  PlanOptions greedy;
  greedy.perSecond = perSecond;
  PlanOptions one = beam(1, 1);
  one.perSecond = perSecond;
  const Plan a = planPath(spec, greedy), b = planPath(spec, one);
  QCOMPARE(axes(b), axes(a));
  QCOMPARE(b.totalTime, a.totalTime);
  QCOMPARE(b.finalObservability, a.finalObservability);
}

void TestPathPlanner::referencePlannerGivesTheSamePlan() {
  IMUCAL_HEAVY_TEST();
  // Dense 30x30 at every filter update, candidates in turn: the plan of the fast one.
  const SensorSpec spec = SensorSpec::defaults();
  PlanOptions reference;
  reference.reference = true;
  QCOMPARE(axes(planPath(spec, reference)), axes(planPath(spec)));
}

void TestPathPlanner::coarseStepKeepsSigmaWithinHalfAPercent_data() {
  QTest::addColumn<QString>("presetFile");
  QTest::addColumn<bool>("gSensitive");
  QTest::addColumn<bool>("carried");
  QTest::addColumn<bool>("classic");
  const QString one = QStringLiteral("mems-paper-table1.json"), three = QStringLiteral("mems-paper-table3.json"),
                consumer = QStringLiteral("consumer-mems-raw.json");
  QTest::newRow("Table 1, greedy plan") << one << false << false << false;
  QTest::newRow("Table 3, greedy plan") << three << false << false << false;
  QTest::newRow("Table 1, classic-19-position") << one << false << false << true;
  QTest::newRow("Table 3, classic-19-position") << three << false << false << true;
  QTest::newRow("consumer, greedy plan") << consumer << false << false << false;
  QTest::newRow("Table 1 with G, greedy plan") << one << true << false << false;
  QTest::newRow("Table 3 carried, greedy plan") << three << false << true << false;
  QTest::newRow("consumer carried, greedy plan") << consumer << false << true << false;
}

void TestPathPlanner::coarseStepKeepsSigmaWithinHalfAPercent() {
  // The analysis default and the planner's step against full rate, worst term; with G
  // and carried as well (the planner's step is then at most kCarriedStep).
  QFETCH(QString, presetFile);
  QFETCH(bool, gSensitive);
  QFETCH(bool, carried);
  QFETCH(bool, classic);
  SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/" + presetFile.toStdString());
  if (gSensitive) spec.gyro.gSensitivity = 0.1 * units::kDeg / units::kG;
  if (carried) spec.handMotion.carry = 0.3;
  if (gSensitive || carried) spec.plan.dwell = std::max(spec.plan.dwell, 5.0);  // the coarse stage's poses
  const RotationSequence path = classic ? namedPath("classic-19-position", spec) : planPath(spec).sequence;
  const PathAnalysis full = analyzePath(path, spec, 0.0);
  for (double step : {CovarianceAnalysis::kDefaultStep, PlanOptions{}.step}) {
    const double worst = worstRelativeDifference(analyzePath(path, spec, step).sigma, full.sigma);
    QVERIFY2(worst < 0.005, qPrintable(QStringLiteral("step %1 s: %2").arg(step).arg(worst)));
  }
}

void TestPathPlanner::predictionMatchesTheFilterOnSimulatedData() {
  // Along the greedy plan, the filter's sigma on simulated data (truth from the prior,
  // noise on) is the predicted sigma, every term within 1 %.
  const SensorSpec spec = SensorSpec::defaults();
  const Plan plan = planPath(spec);
  const PathAnalysis predicted = analyzePath(plan.sequence, spec, 0.0);
  const Trajectory trajectory = buildTrajectory(plan.sequence, spec, 7);
  SimulationOptions options;
  options.seed = 7;
  const auto samples = ImuSimulator(trajectory, spec, drawTrueErrors(spec, 7), options).remaining();
  const CalibrationRun run = calibrateLog(samples, spec);
  QCOMPARE(run.history.back().t, predicted.totalTime);
  const double worst = worstRelativeDifference(run.final.sigma, predicted.sigma);
  QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
  QVERIFY(worstRelativeDifference(run.final.observability, predicted.observability) < 0.01);
  // And all along the path: the predicted curve the live plot shows is the filter's,
  // within 3 % at every point (the history holds a snapshot every 0.1 s from the end of
  // the initial still; in a turn the degree moves fast, and the nearest snapshot may be
  // 0.05 s off; 2.4 % here).
  const ObservabilityCurve curve = predictedObservability(plan.sequence, spec);
  QCOMPARE(curve.times.back(), predicted.totalTime);
  // Its steps end at its 5 s points as well, which moves each step's merged update a
  // little: the end is analyzePath's within the step's own error (2e-7 here).
  const double atEnd = worstRelativeDifference(curve.degrees.back(), analyzePath(plan.sequence, spec).observability);
  QVERIFY2(atEnd < 1e-5, qPrintable(QString::number(atEnd)));
  double worstAlong = 0.0;
  for (std::size_t k = 0; k < curve.times.size(); ++k) {
    if (curve.times[k] < plan.sequence.initialStill) continue;
    const auto at = std::min_element(run.history.begin(), run.history.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.t - curve.times[k]) < std::abs(b.t - curve.times[k]);
    });
    QVERIFY(std::abs(at->t - curve.times[k]) < 0.06);
    worstAlong = std::max(worstAlong, worstRelativeDifference(at->observability, curve.degrees[k]));
  }
  QVERIFY2(worstAlong < 0.03, qPrintable(QString::number(worstAlong)));
}

void TestPathPlanner::classicPathLeavesTermsBelowTarget() {
  const SensorSpec spec = SensorSpec::defaults();
  const PathAnalysis classic = analyzePath(namedPath("classic-19-position", spec), spec);
  QVERIFY(std::abs(classic.totalTime - 1340.0) < 1e-9);
  QVERIFY(classic.observability(*termIndex("Kgzz")) < 2.0);  // turns about z only while z is vertical
  QVERIFY(classic.observability(*termIndex("Bax")) > 100.0);
}

void TestPathPlanner::planFromAStartContinuesThePlan() {
  // Greedy depends on the covariance and the attitude only: from the state its first k
  // steps leave (computed here as the tree does, turn after turn), the plan from there
  // is the rest of the greedy plan, its new steps marked re-planned; from the start, it
  // is the whole plan.
  const SensorSpec spec = SensorSpec::defaults();
  const Plan plan = planPath(spec);
  const CovarianceAnalysis analysis(spec, PlanOptions{}.step);
  Trajectory still(siteOf(spec), levelAttitude(spec.site.heading));
  still.addStill(spec.plan.initialStill);
  PlanStart start;
  start.state = analysis.start(still, spec.plan.initialStill);
  analysis.propagate(start.state, still, 0.0, still.duration(), true);
  start.attitude = still.endAttitude();
  start.time = still.duration();
  for (std::size_t k = 0; k <= 3; ++k) {
    if (k > 0) {
      const Turn& turn = plan.steps[k - 1].turn;
      Trajectory t(siteOf(spec), start.attitude);
      t.addTurn(turn.axis.vector(), turn.angle, turn.duration(), nominalTurnProfile(turn.duration()));
      t.addStill(turn.dwell);
      analysis.propagate(start.state, t, 0.0, t.duration(), true);
      start.attitude = t.endAttitude();
      start.time += t.duration();
      start.steps.push_back(plan.steps[k - 1]);
    }
    const Plan from = planPathFrom(spec, start);
    QCOMPARE(axes(from), axes(plan));
    QVERIFY(std::abs(from.totalTime - plan.totalTime) < 1e-6);
    QVERIFY(worstRelativeDifference(from.finalSigma, plan.finalSigma) < 1e-9);
    for (std::size_t i = 0; i < from.steps.size(); ++i) {
      QCOMPARE(from.steps[i].replanned, i >= k);
      QVERIFY(std::abs(from.steps[i].start - plan.steps[i].start) < 1e-6);
    }
  }
  // Resting longer before the next turn (stillLeft) can only help.
  start.stillLeft = 30.0;
  const Plan later = planPathFrom(spec, start);
  QVERIFY(later.totalTime > start.time + 30.0);
  QCOMPARE(later.steps.front().start, plan.steps.front().start);
  QVERIFY(later.steps[3].start >= plan.steps[3].start + 30.0 - 1e-6);
}

void TestPathPlanner::turnsMadeAreFoundFromTheAttitude() {
  const Quaternion level = levelAttitude(0.3);
  const Turn planned{SignedAxis{0, 1}, 0.5 * units::kPi, 3.0 * units::kDeg, 4.0};
  // A quarter turn about -y, tracked with 20 degrees of heading error.
  const Quaternion turned = attitudeAfterTurn(level, SignedAxis{1, -1}, 0.5 * units::kPi);
  const Quaternion drifted = Quaternion(Eigen::AngleAxisd(20.0 * units::kDeg, Eigen::Vector3d::UnitZ())) * turned;
  TurnsMade made = turnsMade(level, downAxis(turned), drifted, planned);
  QCOMPARE(made.turns.size(), std::size_t(1));
  QCOMPARE(made.turns[0].axis, (SignedAxis{1, -1}));
  QCOMPARE(made.turns[0].rate, planned.rate);
  QCOMPARE(made.turns[0].dwell, planned.dwell);
  QVERIFY(angleBetween(made.attitude, turned) < 1e-9);
  // Two quarter turns about one axis: one half turn.
  const Quaternion over = attitudeAfterTurn(level, SignedAxis{0, 1}, units::kPi);
  made = turnsMade(level, downAxis(over), over, planned);
  QCOMPARE(made.turns.size(), std::size_t(1));
  QVERIFY(std::abs(made.turns[0].angle - units::kPi) < 1e-12);
  // +x then +z: two turns (no one turn reaches it), the first without a dwell.
  const Quaternion twice = attitudeAfterTurn(attitudeAfterTurn(level, SignedAxis{0, 1}, 0.5 * units::kPi),
                                             SignedAxis{2, 1}, 0.5 * units::kPi);
  made = turnsMade(level, downAxis(twice), twice, planned);
  QCOMPARE(made.turns.size(), std::size_t(2));
  QCOMPARE(made.turns[0].dwell, 0.0);
  QVERIFY(angleBetween(made.attitude, twice) < 1e-9);
  Quaternion q = level;
  for (const Turn& t : made.turns) q = attitudeAfterTurn(q, t.axis, t.angle);
  QVERIFY(angleBetween(q, twice) < 1e-9);
  // Back where it was: no turn.
  QVERIFY(turnsMade(level, downAxis(level), level, planned).turns.empty());
}

void TestPathPlanner::unplannableSpecIsRejected_data() {
  QTest::addColumn<int>("which");
  QTest::addColumn<QString>("reason");
  QTest::newRow("target <= 1") << 0 << "plan.target_observability: must be greater than 1";
  QTest::newRow("r_max = 0") << 1 << "plan.max_rotations: must allow at least one rotation";
  QTest::newRow("zero rate") << 2 << "plan.rotation_rate_deg_s: must be greater than 0";
  QTest::newRow("negative noise") << 3 << "gyro.arw_deg_sqrt_h: must not be negative";
  // 90 deg in 30 s with 1 s ramps peaks at 3.1 deg/s.
  QTest::newRow("turns beyond the gyro's range")
      << 4 << "the turns would peak at 3.1 deg/s, beyond the gyro's full scale of 3.0 deg/s";
  QTest::newRow("dwell too short for the coarse stage")
      << 5 << "plan.dwell_s: the spec's prior is too wide for the filter alone, and its coarse stage needs still "
              "poses of at least 3.3 s";
}

void TestPathPlanner::unplannableSpecIsRejected() {
  QFETCH(int, which);
  QFETCH(QString, reason);
  SensorSpec spec = SensorSpec::defaults();
  if (which == 0) spec.plan.targetObservability = 1.0;
  if (which == 1) spec.plan.maxRotations = 0;
  if (which == 2) spec.plan.rotationRate = 0.0;
  if (which == 3) spec.gyro.arw = -0.1;
  if (which == 4) spec.gyro.range = 3.0 * units::kDeg;
  if (which == 5) spec.accel.bias = 0.1 * units::kG;  // a consumer prior, the paper's dwell of 0
  try {
    planPath(spec);
    QFAIL("planned an unplannable spec");
  } catch (const PlanError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(reason), e.what());
  }
}

QTEST_GUILESS_MAIN(TestPathPlanner)
#include "test_path_planner.moc"
