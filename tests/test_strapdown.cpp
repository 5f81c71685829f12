// Strapdown navigation on noise-free simulated data: it must reproduce the trajectory.
#include <QtTest>

#include "imucal/sim/imu_simulator.h"
#include "imucal/signal/strapdown.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

struct RunResult {
  double maxSpeedError = 0.0;       ///< max |v - v_true| (m/s)
  double maxAttitudeError = 0.0;    ///< max angle between computed and true attitude
  double finalAttitudeError = 0.0;  ///< rad
  Eigen::Vector3d finalPositionError = Eigen::Vector3d::Zero();  ///< m
};

/// Navigates the ideal IMU output of `trajectory` at `rate` Hz from the true start.
RunResult navigate(const Trajectory& trajectory, double rate, Strapdown::Options options = {}) {
  NavState start;
  const MotionState m0 = trajectory.at(0.0);
  start.q_nb = m0.q_nb;
  start.velocity_n = m0.velocity_n;
  start.position = trajectory.site();
  Strapdown nav(start, options);
  RunResult r;
  const auto count = static_cast<std::size_t>(trajectory.duration() * rate + 1e-9) + 1;
  ImuSample previous = idealImuSample(trajectory, 0.0);
  for (std::size_t k = 1; k < count; ++k) {
    const ImuSample current = idealImuSample(trajectory, static_cast<double>(k) / rate);
    nav.update(previous, current);
    previous = current;
    const MotionState truth = trajectory.at(current.t);
    r.maxSpeedError = std::max(r.maxSpeedError, (nav.state().velocity_n - truth.velocity_n).norm());
    r.maxAttitudeError = std::max(r.maxAttitudeError, angleBetween(nav.state().q_nb, truth.q_nb));
  }
  const MotionState end = trajectory.at(previous.t);
  r.finalAttitudeError = angleBetween(nav.state().q_nb, end.q_nb);
  r.finalPositionError = nav.state().displacement_n - (end.position_n - trajectory.at(0.0).position_n);
  return r;
}

}  // namespace

class TestStrapdown : public QObject {
  Q_OBJECT
 private slots:
  void tenMinutesStillDoesNotDrift();
  void classicPathIsReproduced_data();
  void classicPathIsReproduced();
  void handMotionWithLeverArmIsReproduced();
  void coningAndScullingMatchFineIntegration();
  void correctRemovesErrors();
};

void TestStrapdown::tenMinutesStillDoesNotDrift() {
  const SensorSpec spec = SensorSpec::defaults();
  Trajectory still(siteOf(spec), levelAttitude(0.4));
  still.addStill(600.0);
  const RunResult r = navigate(still, 100.0);
  qInfo("drift over 10 min: %.3g m, %.3g rad", r.finalPositionError.norm(), r.maxAttitudeError);
  QVERIFY2(r.finalPositionError.norm() < 0.01, qPrintable(QString::number(r.finalPositionError.norm())));
  QVERIFY2(r.maxAttitudeError < 1e-8, qPrintable(QString::number(r.maxAttitudeError)));
}

void TestStrapdown::classicPathIsReproduced_data() {
  QTest::addColumn<double>("rateHz");
  QTest::addColumn<double>("turnRateDegS");
  QTest::newRow("paper Table 1: 100 Hz, 3 deg/s") << 100.0 << 3.0;
  QTest::newRow("paper Table 3: 400 Hz, 30 deg/s") << 400.0 << 30.0;
}

void TestStrapdown::classicPathIsReproduced() {
  QFETCH(double, rateHz);
  QFETCH(double, turnRateDegS);
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.rotationRate = turnRateDegS * units::kDeg;
  const Trajectory trajectory = buildTrajectory(namedPath("classic-19-position", spec), spec, 1);
  const RunResult r = navigate(trajectory, rateHz);
  qInfo("final attitude error %.3g rad, max speed error %.3g m/s", r.finalAttitudeError, r.maxSpeedError);
  QVERIFY2(r.finalAttitudeError < 1e-6, qPrintable(QString::number(r.finalAttitudeError)));
  QVERIFY2(r.maxSpeedError < 1e-3, qPrintable(QString::number(r.maxSpeedError)));
}

void TestStrapdown::handMotionWithLeverArmIsReproduced() {
  // Tilted axes, uneven rates and a 6 cm lever arm: the simulator's kinematics and the
  // strapdown's must agree, including the sensor's own velocity.
  SensorSpec spec = SensorSpec::defaults();
  spec.sampleRate = 400.0;
  spec.plan.rotationRate = 30.0 * units::kDeg;
  spec.handMotion.axisError = 3.0 * units::kDeg;
  spec.handMotion.rateUnevenness = 0.3;
  spec.handMotion.leverArm = Eigen::Vector3d(0.05, 0.03, 0.02);
  const Trajectory trajectory = buildTrajectory(rotationsPath("+x,+y,-z,+y,-x,+z", spec), spec, 5);
  const RunResult r = navigate(trajectory, spec.sampleRate);
  // Fast, uneven hand rates limit the trapezoid rule on instantaneous samples to about
  // 2e-6 rad here (the classic path above stays within 1e-6): still 100 times below the
  // 5 arcmin initial attitude uncertainty of the filter.
  QVERIFY2(r.maxAttitudeError < 1e-5, qPrintable(QString::number(r.maxAttitudeError)));
  QVERIFY2(r.maxSpeedError < 1e-3, qPrintable(QString::number(r.maxSpeedError)));
  QVERIFY2(r.finalPositionError.norm() < 1e-2, qPrintable(QString::number(r.finalPositionError.norm())));
}

namespace {

/// Coning and sculling together: the rate cones about z (half-angle beta at W) and the
/// specific force oscillates in phase with it, the motions that rectify into attitude
/// and velocity drift when the increments are combined carelessly.
ImuSample coningScullingSample(double t, const Eigen::Vector3d& gravityUp) {
  const double W = 2.0 * units::kPi * 2.0, beta = 0.01;
  ImuSample s;
  s.t = t;
  s.gyro = beta * W * Eigen::Vector3d(std::cos(W * t), std::sin(W * t), 0.2);
  s.accel = gravityUp + 0.5 * Eigen::Vector3d(std::sin(W * t), -std::cos(W * t), 0.0);
  return s;
}

/// Reference navigation: the continuous equations q' = 1/2 q (0, w) - 1/2 (0, w_in) q,
/// v' = C f + g - (2 w_ie + w_en) x v, integrated with RK4 in fine substeps, with w and f linear
/// between the samples (the model the strapdown's corrections are exact for).
void referenceStep(Quaternion& q, Eigen::Vector3d& v, const ImuSample& s0, const ImuSample& s1,
                   const earth::Site& site) {
  const Eigen::Vector3d omega_ie = earth::earthRateNav(site.latitude);
  const Eigen::Vector3d g = earth::gravityNav(site);
  const int substeps = 200;
  const double T = s1.t - s0.t, h = T / substeps;
  const auto derivative = [&](double tau, const Eigen::Vector4d& y, const Eigen::Vector3d& vel,
                              Eigen::Vector4d& dq, Eigen::Vector3d& dv) {
    const double x = tau / T;
    const Eigen::Vector3d w = (1 - x) * s0.gyro + x * s1.gyro, f = (1 - x) * s0.accel + x * s1.accel;
    const Quaternion qq(y(0), y(1), y(2), y(3));
    const Quaternion body = qq * Quaternion(0, w.x(), w.y(), w.z());
    const Eigen::Vector3d omega_in = omega_ie + earth::transportRateNav(site, vel);
    const Quaternion nav = Quaternion(0, omega_in.x(), omega_in.y(), omega_in.z()) * qq;
    dq = 0.5 * (Eigen::Vector4d(body.w(), body.x(), body.y(), body.z()) -
                Eigen::Vector4d(nav.w(), nav.x(), nav.y(), nav.z()));
    dv = qq.normalized() * f + g - (2.0 * omega_ie + earth::transportRateNav(site, vel)).cross(vel);
  };
  Eigen::Vector4d y(q.w(), q.x(), q.y(), q.z());
  for (int i = 0; i < substeps; ++i) {
    const double tau = i * h;
    Eigen::Vector4d k1, k2, k3, k4;
    Eigen::Vector3d l1, l2, l3, l4;
    derivative(tau, y, v, k1, l1);
    derivative(tau + h / 2, y + h / 2 * k1, v + h / 2 * l1, k2, l2);
    derivative(tau + h / 2, y + h / 2 * k2, v + h / 2 * l2, k3, l3);
    derivative(tau + h, y + h * k3, v + h * l3, k4, l4);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    v += h / 6 * (l1 + 2 * l2 + 2 * l3 + l4);
  }
  q = Quaternion(y(0), y(1), y(2), y(3)).normalized();
}

}  // namespace

void TestStrapdown::coningAndScullingMatchFineIntegration() {
  // 10 s at 100 Hz against the fine reference: with the corrections the strapdown
  // follows it closely; without them it drifts by far more.
  const SensorSpec spec = SensorSpec::defaults();
  const earth::Site site = siteOf(spec);
  const Eigen::Vector3d gravityUp(0.0, 0.0, earth::normalGravity(site.latitude, site.height));
  NavState start;
  start.q_nb = levelAttitude(0.0);
  start.position = site;
  Strapdown corrected(start), plain(start, Strapdown::Options{false, false});
  Quaternion q = start.q_nb;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  ImuSample previous = coningScullingSample(0.0, gravityUp);
  for (int k = 1; k <= 1000; ++k) {
    const ImuSample current = coningScullingSample(k / 100.0, gravityUp);
    corrected.update(previous, current);
    plain.update(previous, current);
    referenceStep(q, v, previous, current, site);
    previous = current;
  }
  const double attitudeCorrected = angleBetween(corrected.state().q_nb, q);
  const double attitudePlain = angleBetween(plain.state().q_nb, q);
  // Gravity and transport rate differ slightly between the two (height, position): compare
  // the horizontal velocity, where sculling acts here.
  const double velocityCorrected = (corrected.state().velocity_n - v).head<2>().norm();
  const double velocityPlain = (plain.state().velocity_n - v).head<2>().norm();
  qInfo("attitude error %.3g rad (plain %.3g), horizontal velocity error %.3g m/s (plain %.3g)",
        attitudeCorrected, attitudePlain, velocityCorrected, velocityPlain);
  QVERIFY(attitudeCorrected < 5e-9);  // what is left is third order in the increments
  QVERIFY(attitudeCorrected * 100.0 < attitudePlain);
  QVERIFY(velocityCorrected < 1e-6);
  QVERIFY(velocityCorrected * 10.0 < velocityPlain);
}

void TestStrapdown::correctRemovesErrors() {
  NavState s;
  s.q_nb = levelAttitude(0.2);
  s.position = {0.7, 0.1, 50.0};
  // Pretend the computed attitude is off by phi: C' = (I - [phi x]) C.
  const Eigen::Vector3d phi(1e-4, -2e-4, 3e-4);
  NavState wrong = s;
  wrong.q_nb = (rotationVectorToQuaternion(-phi) * s.q_nb).normalized();
  wrong.velocity_n = Eigen::Vector3d(0.01, -0.02, 0.03);
  wrong.displacement_n = Eigen::Vector3d(0.2, -0.1, 0.05);
  Strapdown off(wrong);
  off.correct(phi, wrong.velocity_n, wrong.displacement_n);
  QVERIFY(angleBetween(off.state().q_nb, s.q_nb) < 1e-12);
  QVERIFY(off.state().velocity_n.norm() < 1e-15);
  QVERIFY(off.state().displacement_n.norm() < 1e-15);
}

QTEST_GUILESS_MAIN(TestStrapdown)
#include "test_strapdown.moc"
