// What the log decides (model_options.h): each test of an option on a simulated log that
// has the effect, at a known size, and on one that has not; the spec's own settings kept
// as they are; the turn closure's estimator against its closed form on synthetic misfits.
#include <QtTest>
#include <cmath>

#include "imucal/calibration/model_options.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/model/units.h"
#include "imucal/plan/path_planner.h"
#include "imucal/signal/held_poses.h"
#include "imucal/signal/still_noise.h"
#include "simulation_support.h"

using namespace imucal;

namespace {

/// The hand-held preset (its simulation section makes every effect) and its plan.
SensorSpec handHeld() { return testing::presetSpec("consumer-mems-handheld.json"); }

/// The decisions of a log made with `world` (what the simulator does), read with `spec`.
struct Decided {
  std::vector<ModelDecision> decisions;
  SensorSpec spec;
};
Decided decide(const SensorSpec& world, const SensorSpec& spec, std::uint64_t seed) {
  const std::vector<ImuSample> log =
      testing::simulateSession(world, planPath(world).sequence, drawTrueErrors(world, seed), seed);
  Decided d{{}, spec};
  const StillPeriod start = filterStartPeriod(log, spec);
  const MultiPositionOptions options;
  d.decisions = decideFromPoses(log, start.first, start.last + 1,
                                findHeldPoses(log, spec, options.minPoseDuration, options.poseMargin), d.spec);
  return d;
}

const ModelDecision& decision(const Decided& d, const char* key) {
  for (const ModelDecision& m : d.decisions)
    if (m.key == key) return m;
  qFatal("no decision for %s", key);
}

}  // namespace

class TestModelOptions : public QObject {
  Q_OBJECT

 private slots:
  void noiseIsTakenWhereItDiffers();
  void noiseIsKeptWhereTheStillCannotTell();
  void holdRateIsSizedFromThePoses();
  void restingPosesHaveNoHoldRate();
  void gSensitivityIsOnWhereThePosesFitIt();
  void gSensitivityIsOffWithoutIt();
  void theSpecsOwnSettingsStand();
  void turnClosureMatchesItsClosedForm();
  void turnClosureIsOffForMisfitsOfNoise();
  void turnSpanStaysAboveTheHoldsNoise();
  void turnSpanFollowsATremor();
  void turnSpanIsHalfTheThresholdWithoutHolds();
};

void TestModelOptions::noiseIsTakenWhereItDiffers() {
  // The simulated unit's noise is twice its spec's: the decision takes the measured one,
  // within what a 30 s still gives an Allan deviation at 1 s (edf about 150 over the three
  // axes: 6 % of the density at 1 sigma; 20 % allowed).
  const SensorSpec world = handHeld();
  const Decided d = decide(world, world, 3);
  const ModelDecision& noise = decision(d, "filter.noise");
  QVERIFY2(noise.on && noise.automatic, noise.text().c_str());
  QVERIFY(std::abs(d.spec.gyro.arw / (2.0 * world.gyro.arw) - 1.0) < 0.2);
  QVERIFY(std::abs(d.spec.accel.vrw / (2.0 * world.accel.vrw) - 1.0) < 0.2);
}

void TestModelOptions::noiseIsKeptWhereTheStillCannotTell() {
  // The spec's noise is the unit's: the chi-square test at 1 % (two-sided, each sensor)
  // keeps it, on each of 10 seeds (2 % of tests fire by chance: at most one allowed).
  SensorSpec world = handHeld();
  world.simulation.noiseFactor = 1.0;
  int taken = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Decided d = decide(world, world, seed);
    if (decision(d, "filter.noise").on) ++taken;
  }
  QVERIFY2(taken <= 1, qPrintable(QString::number(taken)));
}

void TestModelOptions::holdRateIsSizedFromThePoses() {
  // The hand turns the unit at 0.05 deg/s RMS per axis while it holds it (4 s holds): on,
  // sized within a factor 1.6 either way (15 poses, two tilt axes each; the rest still
  // among them counts as a pose with no hold).
  const SensorSpec world = handHeld();
  const Decided d = decide(world, world, 5);
  const ModelDecision& hold = decision(d, "hand_motion.hold_rate_deg_s");
  QVERIFY2(hold.on, hold.text().c_str());
  const double ratio = d.spec.handMotion.holdRate / world.simulation.holdRate;
  qInfo("hold rate %.4f deg/s against %.4f", d.spec.handMotion.holdRate / units::kDeg,
        world.simulation.holdRate / units::kDeg);
  QVERIFY2(ratio > 1.0 / 1.6 && ratio < 1.6, qPrintable(QString::number(ratio)));
}

void TestModelOptions::restingPosesHaveNoHoldRate() {
  // The same session set down on a table: off on at least 9 of 10 seeds (the test is at 1 %).
  SensorSpec world = handHeld();
  world.simulation.holdRate = 0.0;
  int on = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
    if (decision(decide(world, world, seed), "hand_motion.hold_rate_deg_s").on) ++on;
  QVERIFY2(on <= 1, qPrintable(QString::number(on)));
}

void TestModelOptions::gSensitivityIsOnWhereThePosesFitIt() {
  // A gyro of 0.05 deg/s/g per entry (180 deg/h/g) on 15 poses: on, and the prior in force
  // covers the truth's entries (the largest within 3 priors).
  SensorSpec world = handHeld();
  world.simulation.gSensitivity = 0.05 * units::kDegPerSecond / units::kG;
  const ErrorTerms truth = drawTrueErrors(world, 7);
  const Decided d = decide(world, world, 7);
  const ModelDecision& g = decision(d, "gyro.g_sensitivity_deg_s_g");
  QVERIFY2(g.on, g.text().c_str());
  QVERIFY(d.spec.hasGSensitivity());
  QVERIFY(truth.gSensitivity.cwiseAbs().maxCoeff() < 3.0 * d.spec.gyro.gSensitivity);
}

void TestModelOptions::gSensitivityIsOffWithoutIt() {
  // No G in the unit: held out, a bias alone predicts the pose means as well, and the
  // F-test at 1 % agrees, on at least 9 of 10 seeds.
  const SensorSpec world = handHeld();
  int on = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Decided d = decide(world, world, seed);
    if (decision(d, "gyro.g_sensitivity_deg_s_g").on) ++on;
    QCOMPARE(d.spec.hasGSensitivity(), decision(d, "gyro.g_sensitivity_deg_s_g").on);
  }
  QVERIFY2(on <= 1, qPrintable(QString::number(on)));
}

void TestModelOptions::theSpecsOwnSettingsStand() {
  // "off" and numbers are taken as they are, whatever the log holds.
  const SensorSpec world = handHeld();
  SensorSpec spec = world;
  spec.filter.noiseSetting = OptionSetting::Off;
  spec.handMotion.holdRateSetting = OptionSetting::Off;
  spec.gyro.gSensitivitySetting = OptionSetting::Value;
  spec.gyro.gSensitivity = 0.01 * units::kDegPerSecond / units::kG;
  const Decided d = decide(world, spec, 3);
  QCOMPARE(d.spec.gyro.arw, world.gyro.arw);
  QCOMPARE(d.spec.handMotion.holdRate, 0.0);
  QCOMPARE(d.spec.gyro.gSensitivity, spec.gyro.gSensitivity);
  for (const ModelDecision& m : d.decisions) QVERIFY2(!m.automatic, m.text().c_str());
  QVERIFY(decision(d, "gyro.g_sensitivity_deg_s_g").on);
  QVERIFY(!decision(d, "hand_motion.hold_rate_deg_s").on);
}

void TestModelOptions::turnClosureMatchesItsClosedForm() {
  // Misfits drawn with variance noise + c E per axis, two axes each and no leverage: the
  // c used, the upper end of its likelihood's 68 % interval over 400 motions, is within
  // 15 % of the truth (the estimate's sigma is about 7 %), and the decision says on.
  NormalStream normal(1, RandomStream::TurnClosure);
  const double c = 2e-5, g = 9.8;
  std::vector<MotionMisfit> misfits;
  for (int m = 0; m < 400; ++m) {
    MotionMisfit f;
    f.noiseVariance = std::pow(0.03 * units::kDeg, 2);
    f.excessForce = 0.2 + 0.01 * (m % 200);  // 0.2 to 2.2 m/s
    const double sigma = std::sqrt(f.noiseVariance + c * f.excessForce);
    f.residual = Eigen::Vector3d(normal.draw(), normal.draw(), 0.0) * sigma;
    misfits.push_back(f);
  }
  SensorSpec spec = handHeld();
  spec.site.gravity = g;
  const ModelDecision d = decideTurnClosure(misfits, spec);
  QVERIFY2(d.on, d.text().c_str());
  const double estimated = spec.filter.turnClosure * spec.filter.turnClosure / g;
  QVERIFY2(std::abs(estimated / c - 1.0) < 0.15, qPrintable(QString::number(estimated / c)));
}

void TestModelOptions::turnClosureIsOffForMisfitsOfNoise() {
  // Misfits of noise alone: the likelihood ratio stays under its 1 % bound on 19 of 20
  // sets (the count of false alarms is binomial(20, 0.01): two or more with p = 1.7 %).
  NormalStream normal(2, RandomStream::TurnClosure);
  SensorSpec spec = handHeld();
  int on = 0;
  for (int set = 0; set < 20; ++set) {
    std::vector<MotionMisfit> misfits;
    for (int m = 0; m < 12; ++m) {
      MotionMisfit f;
      f.noiseVariance = std::pow(0.03 * units::kDeg, 2);
      f.excessForce = 0.5;
      f.leverage = 1.0;  // a fit took one of the two degrees of freedom
      f.residual = Eigen::Vector3d(normal.draw(), 0.0, 0.0) * std::sqrt(f.noiseVariance);
      misfits.push_back(f);
    }
    if (decideTurnClosure(misfits, spec).on) ++on;
    QVERIFY(spec.filter.turnClosure == 0.0 || on > 0);
  }
  QVERIFY2(on <= 1, qPrintable(QString::number(on)));
}

namespace {

/// A session of the consumer preset (bias 10,000 deg/h: the turning threshold, the still
/// detector's rate, is 13.9 deg/s) with its held poses.
struct HeldSession {
  SensorSpec spec;
  std::vector<ImuSample> log;
  std::vector<HeldPose> poses;
};
HeldSession heldSession(std::uint64_t seed) {
  HeldSession s{testing::presetSpec("consumer-mems-raw.json"), {}, {}};
  s.log = testing::simulateSession(s.spec, planPath(s.spec).sequence, drawTrueErrors(s.spec, seed), seed);
  const MultiPositionOptions options;
  s.poses = findHeldPoses(s.log, s.spec, options.minPoseDuration, options.poseMargin);
  return s;
}

/// The largest |w - pose mean| of a held sample, computed here afresh.
double largestHeldRate(const HeldSession& s) {
  double largest = 0.0;
  for (const HeldPose& pose : s.poses)
    for (std::size_t k = pose.samples.first; k <= pose.samples.last; ++k)
      largest = std::max(largest, (s.log[k].gyro - pose.meanGyro).norm());
  return largest;
}

}  // namespace

void TestModelOptions::turnSpanStaysAboveTheHoldsNoise() {
  // A resting unit's held samples scatter by its noise alone: 0.08 deg/s per axis at
  // 100 Hz, so the norm's largest over some 10^4 samples is about 0.4 deg/s. The span is
  // twice that, far below half the threshold (6.9 deg/s); no held sample reaches it.
  const HeldSession s = heldSession(2);
  QVERIFY(s.poses.size() >= 6);
  const HoldRateScatter scatter = turnSpanFromHolds(s.log, s.poses, s.spec);
  qInfo("largest held rate %.3f deg/s, span %.3f deg/s", scatter.largest / units::kDeg, scatter.span / units::kDeg);
  QCOMPARE(scatter.largest, largestHeldRate(s));
  QCOMPARE(scatter.span, std::max(0.5 * units::kDeg, 2.0 * scatter.largest));
  QVERIFY(scatter.span < 2.0 * units::kDeg);
  QVERIFY(turningRateThreshold(s.spec) > 13.0 * units::kDeg);
}

void TestModelOptions::turnSpanFollowsATremor() {
  // A 2 deg/s tremor on x at 8 Hz within every held pose: the span is twice the largest
  // of tremor and noise, so at least twice the tremor's peak (less 5 % for the samples'
  // phase) and at most twice the peak and the noise's largest; a 5 deg/s one is capped
  // at half the threshold.
  const double noiseLargest = largestHeldRate(heldSession(2));
  for (const double amplitude : {2.0, 5.0}) {
    HeldSession s = heldSession(2);
    for (const HeldPose& pose : s.poses)
      for (std::size_t k = pose.samples.first; k <= pose.samples.last; ++k)
        s.log[k].gyro.x() += amplitude * units::kDeg * std::sin(2.0 * units::kPi * 8.0 * s.log[k].t);
    // The poses' means stay those of the noise: the tremor averages out over whole seconds.
    const HoldRateScatter scatter = turnSpanFromHolds(s.log, s.poses, s.spec);
    const double half = 0.5 * turningRateThreshold(s.spec);
    qInfo("tremor %.0f deg/s: span %.2f deg/s", amplitude, scatter.span / units::kDeg);
    const double peak = amplitude * units::kDeg;
    if (2.0 * (peak + noiseLargest) < half) {
      QVERIFY(scatter.span >= 2.0 * 0.95 * peak);
      QVERIFY(scatter.span <= 2.0 * (peak + noiseLargest));
    } else {
      QVERIFY(2.0 * peak > half);
      QCOMPARE(scatter.span, half);
    }
  }
}

void TestModelOptions::turnSpanIsHalfTheThresholdWithoutHolds() {
  const HeldSession s = heldSession(2);
  const HoldRateScatter scatter = turnSpanFromHolds(s.log, {}, s.spec);
  QCOMPARE(scatter.span, 0.5 * turningRateThreshold(s.spec));
  QCOMPARE(scatter.largest, 0.0);
}

QTEST_GUILESS_MAIN(TestModelOptions)
#include "test_model_options.moc"
