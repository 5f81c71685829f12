// The IMU simulator: error terms, noise statistics, seeds, drift, quantization and
// hand motion.
#include <QtTest>
#include <cmath>

#include "imucal/signal/allan.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

Trajectory stillTrajectory(const SensorSpec& spec, double seconds) {
  Trajectory t(siteOf(spec), levelAttitude(spec.site.heading));
  t.addStill(seconds);
  return t;
}

/// The per-axis noise of a simulation: measured minus the error model applied to the
/// ideal sample.
struct Residuals {
  std::vector<double> gyro[3], accel[3];
};

Residuals residuals(const Trajectory& trajectory, const SensorSpec& spec, const ErrorTerms& truth,
                    const SimulationOptions& options) {
  ImuSimulator sim(trajectory, spec, truth, options);
  Residuals r;
  ImuSample s;
  while (sim.next(s)) {
    const ImuSample ideal = idealImuSample(trajectory, s.t);
    const Eigen::Vector3d dg = s.gyro - truth.applyGyro(ideal.gyro, ideal.accel);
    const Eigen::Vector3d da = s.accel - truth.applyAccel(ideal.accel);
    for (int i = 0; i < 3; ++i) {
      r.gyro[i].push_back(dg(i));
      r.accel[i].push_back(da(i));
    }
  }
  return r;
}

double sampleStd(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

}  // namespace

class TestImuSimulator : public QObject {
  Q_OBJECT
 private slots:
  void compensationGivesBackIdealSignals();
  void stillOutputIsGravityAndEarthRate();
  void whiteNoiseMatchesArwAndVrw_data();
  void whiteNoiseMatchesArwAndVrw();
  void allanDeviationAtOneSecondIsArw();
  void gaussMarkovDriftHasItsSteadyStateSigma();
  void quantizationRoundsToTheResolution();
  void seedsAreReproducibleAndStreamsIndependent();
  void trueErrorsAreDrawnFromThePrior();
  void handTurnsEndOnTheNominalFace();
  void badMomentsHappenInTheirStills();
};

void TestImuSimulator::compensationGivesBackIdealSignals() {
  SensorSpec spec = SensorSpec::defaults();
  const Trajectory trajectory = buildTrajectory(namedPath("classic-19-position", spec), spec, 1);
  const ErrorTerms truth = drawTrueErrors(spec, 42);
  SimulationOptions options;
  options.whiteNoise = options.biasDrift = options.quantization = false;
  ImuSimulator sim(trajectory, spec, truth, options);
  QCOMPARE(sim.sampleCount(), std::size_t(134001));
  double worstGyro = 0.0, worstAccel = 0.0;
  ImuSample s;
  while (sim.next(s)) {
    const ImuSample ideal = idealImuSample(trajectory, s.t);
    worstGyro = std::max(worstGyro, (truth.compensateGyro(s.gyro, truth.compensateAccel(s.accel)) - ideal.gyro).cwiseAbs().maxCoeff());
    worstAccel = std::max(worstAccel, (truth.compensateAccel(s.accel) - ideal.accel).cwiseAbs().maxCoeff());
  }
  QVERIFY2(worstGyro < 1e-12, qPrintable(QString::number(worstGyro)));
  QVERIFY2(worstAccel < 1e-12, qPrintable(QString::number(worstAccel)));
}

void TestImuSimulator::stillOutputIsGravityAndEarthRate() {
  const SensorSpec spec = SensorSpec::defaults();
  const Trajectory t = stillTrajectory(spec, 1.0);
  const ImuSample s = idealImuSample(t, 0.5);
  QVERIFY(std::abs(s.accel.norm() - earth::normalGravity(spec.site.latitude, spec.site.height)) < 1e-12);
  QVERIFY(std::abs(s.accel.z() - s.accel.norm()) < 1e-12);  // z up sees +g
  QVERIFY(std::abs(s.gyro.norm() - earth::kEarthRate) < 1e-18);
}

void TestImuSimulator::whiteNoiseMatchesArwAndVrw_data() {
  QTest::addColumn<double>("rateHz");
  QTest::newRow("100 Hz") << 100.0;
  QTest::newRow("400 Hz") << 400.0;
}

void TestImuSimulator::whiteNoiseMatchesArwAndVrw() {
  QFETCH(double, rateHz);
  SensorSpec spec = SensorSpec::defaults();
  spec.sampleRate = rateHz;
  const Residuals r = residuals(stillTrajectory(spec, 300.0), spec, {}, SimulationOptions{});
  const double dt = 1.0 / rateHz;
  for (int i = 0; i < 3; ++i) {
    const double g = sampleStd(r.gyro[i]) / (spec.gyro.arw / std::sqrt(dt));
    const double a = sampleStd(r.accel[i]) / (spec.accel.vrw / std::sqrt(dt));
    QVERIFY2(std::abs(g - 1.0) < 0.03, qPrintable(QStringLiteral("gyro %1: ratio %2").arg(i).arg(g)));
    QVERIFY2(std::abs(a - 1.0) < 0.03, qPrintable(QStringLiteral("accel %1: ratio %2").arg(i).arg(a)));
  }
}

void TestImuSimulator::allanDeviationAtOneSecondIsArw() {
  // White rate noise: ADEV(tau) = ARW / sqrt(tau).
  SensorSpec spec = SensorSpec::defaults();
  const Residuals r = residuals(stillTrajectory(spec, 3000.0), spec, {}, SimulationOptions{});
  for (int i = 0; i < 3; ++i) {
    const double adev = allanDeviation(r.gyro[i], 1.0 / spec.sampleRate, int(spec.sampleRate));
    const double ratio = adev / spec.gyro.arw;
    QVERIFY2(std::abs(ratio - 1.0) < 0.05, qPrintable(QStringLiteral("axis %1: ratio %2").arg(i).arg(ratio)));
  }
}

void TestImuSimulator::gaussMarkovDriftHasItsSteadyStateSigma() {
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.arw = 0.0;
  spec.accel.vrw = 0.0;
  spec.gyro.biasInstability = 2.0 * units::kDegPerHour;
  spec.gyro.biasCorrelationTime = 0.5;
  SimulationOptions options;
  options.seed = 3;
  const Residuals r = residuals(stillTrajectory(spec, 4000.0), spec, {}, options);
  for (int i = 0; i < 3; ++i) {
    // Skip the first 10 correlation times (the drift starts at zero).
    const std::vector<double> settled(r.gyro[i].begin() + 1000, r.gyro[i].end());
    const double ratio = sampleStd(settled) / spec.gyro.biasInstability;
    QVERIFY2(std::abs(ratio - 1.0) < 0.06, qPrintable(QStringLiteral("axis %1: ratio %2").arg(i).arg(ratio)));
  }
  QCOMPARE(sampleStd(r.accel[0]), 0.0);
}

void TestImuSimulator::quantizationRoundsToTheResolution() {
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.quantization = 0.01 * units::kDeg;
  spec.accel.quantization = 1.0 * units::kMilliG;
  spec.accel.range = 2.0 * units::kG;
  const Trajectory t = stillTrajectory(spec, 2.0);
  ImuSimulator sim(t, spec, drawTrueErrors(spec, 1), SimulationOptions{});
  ImuSample s;
  while (sim.next(s))
    for (int i = 0; i < 3; ++i) {
      const double g = s.gyro(i) / spec.gyro.quantization, a = s.accel(i) / spec.accel.quantization;
      QVERIFY(std::abs(g - std::round(g)) < 1e-9);
      QVERIFY(std::abs(a - std::round(a)) < 1e-9);
    }
}

void TestImuSimulator::seedsAreReproducibleAndStreamsIndependent() {
  SensorSpec spec = SensorSpec::defaults();
  const Trajectory t = stillTrajectory(spec, 1.0);
  const auto run = [&](std::uint64_t seed, const SensorSpec& sp) {
    SimulationOptions o;
    o.seed = seed;
    return ImuSimulator(t, sp, {}, o).remaining();
  };
  const auto a = run(7, spec), b = run(7, spec), c = run(8, spec);
  QCOMPARE(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) QCOMPARE(a[k].gyro, b[k].gyro);
  QVERIFY(a[10].gyro != c[10].gyro);
  // Adding accelerometer drift must not change the gyro noise draws.
  SensorSpec drifting = spec;
  drifting.accel.biasInstability = 50.0 * units::kMicroG;
  const auto d = run(7, drifting);
  for (std::size_t k = 0; k < a.size(); ++k) QCOMPARE(a[k].gyro, d[k].gyro);
}

void TestImuSimulator::trueErrorsAreDrawnFromThePrior() {
  // sum over seeds and terms of (x / sigma)^2 is chi-square with 21 * seeds dof.
  const SensorSpec spec = SensorSpec::defaults();
  const TermVector sigma = spec.termPriorSigma();
  const int seeds = 200;
  double chi2 = 0.0;
  int negative = 0;
  for (int s = 0; s < seeds; ++s) {
    const TermVector x = drawTrueErrors(spec, std::uint64_t(s)).toVector();
    chi2 += inSigmas(x, sigma).squaredNorm();
    negative += int((x.array() < 0.0).count());
  }
  const double dof = 21.0 * seeds;
  QVERIFY2(std::abs(chi2 - dof) < 4.0 * std::sqrt(2.0 * dof), qPrintable(QString::number(chi2)));
  QVERIFY(std::abs(negative - dof / 2) < 4.0 * std::sqrt(dof / 4));  // random signs
}

void TestImuSimulator::handTurnsEndOnTheNominalFace() {
  SensorSpec spec = SensorSpec::defaults();
  spec.handMotion.axisError = 3.0 * units::kDeg;
  spec.handMotion.rateUnevenness = 0.3;
  spec.handMotion.leverArm = Eigen::Vector3d(0.05, 0.0, 0.0);
  const RotationSequence seq = rotationsPath("+x,+y,-z,+y", spec);
  const Trajectory hand = buildTrajectory(seq, spec, 4);
  SensorSpec rigid = spec;
  rigid.handMotion = {};
  const Trajectory table = buildTrajectory(seq, rigid, 4);
  QCOMPARE(hand.duration(), table.duration());
  double t = seq.initialStill;
  double worstTilt = 0.0;
  for (const Turn& turn : seq.turns) {
    // Mid-turn the hand's axis is off; at the end the unit is on the nominal face.
    const MotionState mid = hand.at(t + 0.5 * turn.duration());
    const double tilt = std::acos(std::abs(mid.omega_nb_b.normalized().dot(turn.axis.vector())));
    worstTilt = std::max(worstTilt, tilt);
    t += turn.duration();
    QVERIFY(angleBetween(hand.at(t).q_nb, table.at(t).q_nb) < 1e-9);
    QVERIFY(hand.at(t).omega_nb_b.norm() < 1e-12);
    t += turn.dwell;
  }
  QVERIFY2(worstTilt > 0.2 * units::kDeg && worstTilt < 15.0 * units::kDeg,
           qPrintable(QString::number(worstTilt / units::kDeg)));
  // The sensor on its lever arm moves, at most twice the arm away from where it started.
  QVERIFY(hand.at(hand.duration()).position_n.norm() > 0.01);
  QVERIFY(hand.at(hand.duration()).position_n.norm() <= 0.1 + 1e-12);
}

void TestImuSimulator::badMomentsHappenInTheirStills() {
  // Each bad moment in the middle fifth of the still after its turn, the session as long
  // as without it, the turns' ends where they were until the grip: a knock moves the unit 2 mm sideways in
  // 10 ms, a drop 3 cm down in 0.1 s (each with no turn), a grip turns it by 2 deg, and a
  // double turn comes back where it started.
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.dwell = 10.0;
  const RotationSequence seq = rotationsPath("+x,+y,-z,+y,-x", spec);
  const Trajectory plain = buildTrajectory(seq, spec, 3);
  spec.simulation.badMoments = {1, 2, 3, 4};  // knock, drop, grip, double turn
  QCOMPARE(badMomentsAfterTurn(spec, 2), std::vector<BadMoment>{BadMoment::Drop});
  QVERIFY(badMomentsAfterTurn(spec, 5).empty());
  const Trajectory bad = buildTrajectory(seq, spec, 3);
  QCOMPARE(bad.duration(), plain.duration());
  std::vector<const TrajectorySegment*> moments;
  for (const TrajectorySegment& s : bad.segments())
    if (s.turnIndex < 0 && s.t0 > seq.initialStill && (s.angle != 0.0 || !s.carry_n.isZero(0.0)))
      moments.push_back(&s);
  QCOMPARE(int(moments.size()), 5);  // the double turn is two
  for (std::size_t k = 0; k < 4; ++k) {
    // The still after turn k + 1 runs from its turn's end for 10 s.
    const double n = static_cast<double>(k);
    const double stillStart = seq.initialStill + (n + 1.0) * seq.turns[k].duration() + n * 10.0;
    QVERIFY2(moments[k]->t0 >= stillStart + 4.0 - 1e-9 && moments[k]->t0 <= stillStart + 6.0 + 1e-9,
             qPrintable(QString::number(moments[k]->t0 - stillStart)));
    // Until the grip turns it for good, each turn ends where it did without the moments.
    if (k <= 2) QVERIFY(angleBetween(bad.at(stillStart).q_nb, plain.at(stillStart).q_nb) < 1e-9);
  }
  const TrajectorySegment& knock = *moments[0];
  QCOMPARE(knock.duration, 0.01);
  QVERIFY(std::abs(knock.carry_n.norm() - 0.002) < 1e-12 && knock.carry_n.z() == 0.0 && knock.angle == 0.0);
  const TrajectorySegment& drop = *moments[1];
  QVERIFY(drop.duration == 0.1 && drop.carry_n.isApprox(Eigen::Vector3d(0.0, 0.0, -0.03)) && drop.angle == 0.0);
  const TrajectorySegment& grip = *moments[2];
  QVERIFY(std::abs(grip.angle - 2.0 * units::kDeg) < 1e-12 && std::abs(grip.carry_n.norm() - 0.005) < 1e-12);
  const TrajectorySegment& out = *moments[3];
  const TrajectorySegment& back = *moments[4];
  QVERIFY(std::abs(out.angle - 40.0 * units::kDeg) < 1e-12 && out.axis_b.isApprox(-back.axis_b));
  QVERIFY(angleBetween(bad.at(back.t0 + back.duration).q_nb, bad.at(out.t0).q_nb) < 1e-9);
  // Its peak rate is 150 deg/s with the ramps (the mean rate), higher at the plateau.
  QVERIFY(std::abs(out.duration - 40.0 / 150.0) < 1e-12);
  // The drop lands 3 cm lower, the unit at rest there.
  const MotionState after = bad.at(drop.t0 + drop.duration + 0.5);
  const MotionState before = bad.at(drop.t0 - 0.5);
  QVERIFY(std::abs(after.position_n.z() - before.position_n.z() + 0.03) < 1e-9);
  QVERIFY(after.velocity_n.norm() < 1e-12);
}

QTEST_GUILESS_MAIN(TestImuSimulator)
#include "test_imu_simulator.moc"
