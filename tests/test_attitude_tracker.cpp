// The live attitude tracker on the simulated unit: a planned +90 deg turn about +y
// measured half-way and at its end, the drift of an uncompensated gyro bias held in
// roll and pitch by the levelling (and gone with the true terms), and the levelling of
// a wrong start that keeps its heading.
#include <QtTest>

#include <cmath>

#include "imucal/signal/attitude_tracker.h"
#include "imucal/signal/still_detector.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

constexpr double kTurnStart = 10.0;  // s
constexpr double kTurnDuration = 30.0;  // 90 deg at 3 deg/s, the plan's mean rate
const Turn kTurn{{1, 1}, 90.0 * units::kDeg, 3.0 * units::kDeg, 20.0};

/// The angle (rad) between the body axes that two attitudes put up: the tilt error,
/// blind to heading.
double tiltBetween(const Quaternion& a, const Quaternion& b) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d upA_b = a.conjugate() * up, upB_b = b.conjugate() * up;
  return std::atan2(upA_b.cross(upB_b).norm(), upA_b.dot(upB_b));
}

struct Run {
  Trajectory trajectory;
  std::vector<ImuSample> samples;
};

/// The unit level at the spec's heading: `before` s still, the turn (if any), `after` s still.
Run simulate(const SensorSpec& spec, const ErrorTerms& truth, bool turn, double before, double after) {
  Trajectory trajectory(siteOf(spec), levelAttitude(spec.site.heading));
  trajectory.addStill(before);
  if (turn) trajectory.addTurn(kTurn.axis.vector(), kTurn.angle, kTurnDuration, nominalTurnProfile(kTurnDuration));
  trajectory.addStill(after);
  SimulationOptions options;
  options.seed = 11;
  Run run{trajectory, {}};
  run.samples = ImuSimulator(run.trajectory, spec, truth, options).remaining();
  return run;
}

SensorSpec unitSpec() {
  SensorSpec spec = SensorSpec::defaults();  // paper Table 1: ARW 0.25 deg/sqrt(h), 100 Hz
  spec.site.heading = 30.0 * units::kDeg;
  return spec;
}

}  // namespace

class TestAttitudeTracker : public QObject {
  Q_OBJECT

 private slots:
  void measuresAPlannedTurn() {
    const SensorSpec spec = unitSpec();
    const ErrorTerms truth = spec.termsAtSpecMagnitude();
    const Run run = simulate(spec, truth, true, kTurnStart, 20.0);
    AttitudeTracker tracker(siteOf(spec), levelAttitude(spec.site.heading));
    tracker.setCompensation(truth);
    StillDetector detector(StillDetectorConfig::forSpec(spec), spec.sampleRate);
    tracker.beginTurn(kTurn);  // when the session asks for it: the unit is still until t = 10 s

    const double halfWay = kTurnStart + 0.5 * kTurnDuration;
    bool checkedHalfWay = false;
    for (const ImuSample& s : run.samples) {
      tracker.push(s, detector.push(s));
      if (!checkedHalfWay && s.t >= halfWay - 1e-9) {
        checkedHalfWay = true;
        // The ramps are symmetric: half the time is exactly half the angle. What is
        // left is the random walk of the gyro's white noise over the 25 s integrated,
        // sigma = ARW sqrt(25 s) = 0.021 deg here: 5 sigma, and 0.01 deg for the
        // trapezoid and Earth rate terms.
        const double tolerance = 5.0 * spec.gyro.arw * std::sqrt(s.t) + 0.01 * units::kDeg;
        const double turned = tracker.turnedAngle();
        QVERIFY2(std::abs(turned - 45.0 * units::kDeg) < tolerance,
                 qPrintable(QStringLiteral("turned %1 deg").arg(turned / units::kDeg)));
        // On the plateau between the 1 s ramps the rate is 90 deg / 29 s; the low-pass
        // of the white noise has sigma ARW / sqrt(2 tau) = 0.004 deg/s.
        const double rate = tracker.turnRate() / units::kDeg;
        QVERIFY2(std::abs(rate - 90.0 / 29.0) < 0.02, qPrintable(QStringLiteral("rate %1 deg/s").arg(rate)));
        QVERIFY(std::abs(rate - 3.0) < 0.15);
      }
    }
    QVERIFY(checkedHalfWay);
    const Quaternion end = run.trajectory.at(run.samples.back().t).q_nb;
    const double error = angleBetween(tracker.attitude(), end) / units::kDeg;
    QVERIFY2(error < 1.0, qPrintable(QStringLiteral("end attitude off by %1 deg").arg(error)));
    QVERIFY(std::abs(tracker.turnedAngle() - kTurn.angle) < 0.1 * units::kDeg);
    QVERIFY(std::abs(tracker.turnRate()) < 0.02 * units::kDeg);  // stopped
  }

  void levellingHoldsAnUncompensatedBias() {
    SensorSpec spec = unitSpec();
    ErrorTerms truth;
    truth.gyroBias = Eigen::Vector3d::Constant(1.0 * units::kDeg);  // 1 deg/s on each axis
    const double duration = 60.0;
    const Run run = simulate(spec, truth, false, duration, 0.0);
    const Quaternion q0 = levelAttitude(spec.site.heading);

    // Still all the time (the caller's detector would say so for this bias).
    AttitudeTracker drifting(siteOf(spec), q0);
    double worstTilt = 0.0;
    for (const ImuSample& s : run.samples) {
      drifting.push(s, true);
      if (s.t > 5.0) worstTilt = std::max(worstTilt, tiltBetween(drifting.attitude(), run.trajectory.at(s.t).q_nb));
    }
    // The heading has nothing to level it: the z bias turns it by about 60 deg.
    const Quaternion end = run.trajectory.at(run.samples.back().t).q_nb;
    QVERIFY2(angleBetween(drifting.attitude(), end) > 50.0 * units::kDeg,
             qPrintable(QStringLiteral("drift %1 deg").arg(angleBetween(drifting.attitude(), end) / units::kDeg)));
    // Roll and pitch lag the horizontal bias (sqrt(2) deg/s) by tau = 0.5 s: 0.71 deg.
    QVERIFY2(worstTilt < 1.0 * units::kDeg, qPrintable(QStringLiteral("tilt %1 deg").arg(worstTilt / units::kDeg)));
    QVERIFY(worstTilt > 0.5 * units::kDeg);  // the lag is there: the bias was not removed

    AttitudeTracker compensated(siteOf(spec), q0);
    compensated.setCompensation(truth);
    for (const ImuSample& s : run.samples) compensated.push(s, true);
    // Left: the heading's random walk, ARW sqrt(60 s) = 0.03 deg.
    QVERIFY2(angleBetween(compensated.attitude(), end) < 0.15 * units::kDeg,
             qPrintable(QStringLiteral("off by %1 deg").arg(angleBetween(compensated.attitude(), end) / units::kDeg)));
  }

  void levelsAWrongStartAndKeepsItsHeading() {
    const SensorSpec spec = unitSpec();
    const Run run = simulate(spec, ErrorTerms{}, false, 10.0, 0.0);
    const Quaternion truth = levelAttitude(spec.site.heading);
    // 10 deg off in heading, then tipped 5 deg about East.
    const Quaternion start = Quaternion(Eigen::AngleAxisd(5.0 * units::kDeg, Eigen::Vector3d::UnitX())) *
                             Quaternion(Eigen::AngleAxisd(10.0 * units::kDeg, Eigen::Vector3d::UnitZ())) * truth;
    AttitudeTracker tracker(siteOf(spec), start);
    for (const ImuSample& s : run.samples) tracker.push(s, true);
    QVERIFY(tiltBetween(tracker.attitude(), truth) < 0.02 * units::kDeg);
    const double yawError = dcmToEuler(tracker.attitude().toRotationMatrix()).yaw -
                            dcmToEuler(truth.toRotationMatrix()).yaw;
    QVERIFY2(std::abs(yawError - 10.0 * units::kDeg) < 0.3 * units::kDeg,
             qPrintable(QStringLiteral("heading error %1 deg").arg(yawError / units::kDeg)));
  }

};

QTEST_GUILESS_MAIN(TestAttitudeTracker)
#include "test_attitude_tracker.moc"
