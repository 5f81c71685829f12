// The turn detector: hysteresis, a turn spanned down to a given span rate (but not a
// hand's jolt), a hand's settling motion joined to its turn, and the simulator's uneven
// hand turns counted one for one through the calibration filter.
#include <QtTest>

#include "imucal/filter/calibration_filter.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/signal/turn_detector.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

constexpr double kThreshold = 1.0 * units::kDeg;
constexpr double kStep = 0.0025;  // 400 Hz

/// Feeds `rate` (deg/s) for `seconds` from `t`; returns the time after.
double feed(TurnDetector& detector, double t, double seconds, double rateDegS) {
  for (const double end = t + seconds; t < end - 1e-12; t += kStep) detector.push(t, rateDegS * units::kDeg);
  return t;
}

}  // namespace

class TestTurnDetector : public QObject {
  Q_OBJECT

 private slots:
  void countsTurnsWithHysteresis() {
    TurnDetector detector(kThreshold);
    double t = feed(detector, 0.0, 1.0, 0.0);
    t = feed(detector, t, 3.0, 30.0);
    t = feed(detector, t, 0.2, 0.7);  // between the two thresholds: still turning
    t = feed(detector, t, 2.0, 0.0);
    t = feed(detector, t, 3.0, 30.0);
    detector.finish(t);
    QCOMPARE(detector.turns().size(), std::size_t{2});
    QVERIFY(std::abs(detector.turns()[0].first - 1.0) < 2 * kStep);
    QVERIFY(std::abs(detector.turns()[0].second - 4.2) < 2 * kStep);
    QVERIFY(std::abs(detector.turns()[1].second - t) < 2 * kStep);
  }

  void spansALongTurnDownToTheSpanRate() {
    // Threshold 10 deg/s, span 1: a 90 deg turn with slow ends starts where the caller
    // saw it coming (turnAhead) and ends where its rate falls below 1 deg/s, not 5.
    TurnDetector detector(10.0 * kThreshold, kThreshold);
    double t = feed(detector, 0.0, 1.0, 0.0);
    QVERIFY(detector.push(t, 2.0 * units::kDeg, true));  // the slow start, told ahead
    t = feed(detector, t + kStep, 0.5, 2.0);
    QVERIFY(detector.turning());
    t = feed(detector, t, 1.0, 88.0);
    t = feed(detector, t, 0.5, 3.0);  // the slow end: below half the threshold
    QVERIFY(detector.turning());
    t = feed(detector, t, 1.0, 0.5);
    QVERIFY(!detector.turning());
    QCOMPARE(detector.turns().size(), std::size_t{1});
    QVERIFY(std::abs(detector.turns()[0].first - 1.0) < 2 * kStep);
    QVERIFY(std::abs(detector.turns()[0].second - 3.0) < 2 * kStep);
  }

  void keepsAJoltToTheHysteresis() {
    // A jolt in a hold that reaches the threshold but turns less than kSpanAngle (a drop,
    // a grip) ends below half the threshold, as without a span; a sample above the span
    // that starts no turn (turnAhead false) is no turn.
    TurnDetector detector(10.0 * kThreshold, kThreshold);
    double t = feed(detector, 0.0, 10.0, 0.0);
    QVERIFY(!detector.push(t, 3.0 * units::kDeg, false));
    t = feed(detector, t + kStep, 0.1, 15.0);  // 1.5 deg
    QVERIFY(detector.turning());
    t = feed(detector, t, 0.1, 3.0);
    QVERIFY(!detector.turning());
    QVERIFY(std::abs(detector.turns().back().second - 10.1) < 2 * kStep);
    QVERIFY(TurnDetector::kSpanAngle > 1.5 * units::kDeg);
  }

  void joinsASettlingMotionToItsTurn() {
    TurnDetector detector(kThreshold);
    double t = feed(detector, 0.0, 1.0, 0.0);
    t = feed(detector, t, 3.0, 30.0);  // 90 deg
    t = feed(detector, t, 0.1, 0.0);   // the hand stops...
    t = feed(detector, t, 0.4, 8.0);   // ...and sets the unit on its face: 3.2 deg
    const double end = t;
    t = feed(detector, t, 5.0, 0.0);
    detector.finish(t);
    QCOMPARE(detector.turns().size(), std::size_t{1});
    QVERIFY(std::abs(detector.turns()[0].second - end) < 2 * kStep);
  }

  void keepsBackToBackTurnsApart() {
    // Planned turns with no dwell between: the rate touches zero, the next turn is large.
    TurnDetector detector(kThreshold);
    double t = feed(detector, 0.0, 1.0, 0.0);
    for (int i = 0; i < 3; ++i) {
      t = feed(detector, t, 3.0, 30.0);
      t = feed(detector, t, 0.05, 0.0);
    }
    detector.finish(t);
    QCOMPARE(detector.turns().size(), std::size_t{3});
  }

  void keepsALateSmallMotionApart() {
    // A small motion long after the turn is a motion of its own.
    TurnDetector detector(kThreshold);
    double t = feed(detector, 0.0, 1.0, 0.0);
    t = feed(detector, t, 3.0, 30.0);
    t = feed(detector, t, 2.0, 0.0);
    t = feed(detector, t, 0.4, 8.0);
    detector.finish(t);
    QCOMPARE(detector.turns().size(), std::size_t{2});
  }

  void countsUnevenHandTurnsOneForOne_data() {
    QTest::addColumn<double>("unevenness");
    QTest::addColumn<int>("seed");
    QTest::newRow("20 %, seed 1") << 0.2 << 1;
    QTest::newRow("20 %, seed 2") << 0.2 << 2;
    QTest::newRow("30 %, seed 1") << 0.3 << 1;
    QTest::newRow("30 %, seed 2") << 0.3 << 2;
  }

  void countsUnevenHandTurnsOneForOne() {
    QFETCH(double, unevenness);
    QFETCH(int, seed);
    // The paper's hand calibration (Table 3): 30 deg/s, 400 Hz, a tilted and uneven
    // hand with a settling motion at the end of each turn, no dwell between turns.
    SensorSpec spec = SensorSpec::defaults();
    spec.sampleRate = 400.0;
    spec.gyro.bias = 40.0 * units::kDegPerHour;
    spec.plan.rotationRate = 30.0 * units::kDegPerSecond;
    spec.plan.dwell = 0.0;
    spec.plan.initialStill = 20.0;
    spec.plan.finalStill = 5.0;
    spec.handMotion.axisError = 3.0 * units::kDeg;
    spec.handMotion.rateUnevenness = unevenness;
    spec.handMotion.leverArm = Eigen::Vector3d(0.05, 0.03, 0.02);
    const RotationSequence path =
        rotationsPath("+x,+y,-z,-x,+z,-y,+y,+x,-y,+z,-x,-z,+x,+x,-y,-y,+z,+z,-x,-x,+y,+y,-z,-z", spec);
    const auto useed = static_cast<std::uint64_t>(seed);
    SimulationOptions options;
    options.seed = useed;
    const std::vector<ImuSample> samples =
        ImuSimulator(buildTrajectory(path, spec, useed), spec, drawTrueErrors(spec, useed), options).remaining();
    const CalibrationRun run = calibrateLog(samples, spec);
    QCOMPARE(run.turns.size(), path.turns.size());
    // Each turn seen covers its planned turn: they start in order, 3 s apart or more.
    for (std::size_t i = 1; i < run.turns.size(); ++i)
      QVERIFY2(run.turns[i].first - run.turns[i - 1].first > 2.5, qPrintable(QString::number(i)));
  }
};

QTEST_GUILESS_MAIN(TestTurnDetector)
#include "test_turn_detector.moc"
