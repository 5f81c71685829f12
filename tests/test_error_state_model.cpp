// The error-state model against independent computation: Phi against finite
// differences of the nonlinear strapdown (all 39 states, G included), the block forms
// against plain algebra, for the 39-state model and for the 30-state one it holds.
#include <QtTest>
#include <random>

#include "imucal/filter/error_state_model.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/signal/strapdown.h"
#include "imucal/model/earth.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

/// A motion for the finite-difference check: from a start attitude, turn about a fixed
/// body axis at a constant rate (after a raised-cosine start), sampled ideally.
struct Scenario {
  const char* name;
  Eigen::Vector3d startRotation;  ///< rotation vector of the start attitude from level
  Eigen::Vector3d axis;
  double rateDegS;
  double sampleRate;  ///< the paper's: 100 Hz at 3-10 deg/s, 400 Hz at 30 deg/s
};

struct NavError {
  Eigen::Matrix<double, 9, 1> value;
};

/// Runs the strapdown over `samples` from `start`, the samples' sensor terms set to
/// `terms` (applied to the ideal samples); returns the final state.
NavState run(const std::vector<ImuSample>& ideal, NavState start, const ErrorTerms& terms) {
  Strapdown nav(start);
  ImuSample previous = ideal.front();
  previous.gyro = terms.applyGyro(previous.gyro, previous.accel);  // before accel: G sees the true f
  previous.accel = terms.applyAccel(previous.accel);
  for (std::size_t k = 1; k < ideal.size(); ++k) {
    ImuSample s = ideal[k];
    s.gyro = terms.applyGyro(s.gyro, s.accel);
    s.accel = terms.applyAccel(s.accel);
    nav.update(previous, s);
    previous = s;
  }
  return nav.state();
}

/// The 9 navigation errors of `computed` relative to `reference` in the model's
/// convention: C_computed = (I - [phi x]) C_reference, dv, dp = computed - reference.
Eigen::Matrix<double, 9, 1> navError(const NavState& computed, const NavState& reference) {
  Eigen::Matrix<double, 9, 1> e;
  e.segment<3>(0) = -quaternionToRotationVector(computed.q_nb * reference.q_nb.conjugate());
  e.segment<3>(3) = computed.velocity_n - reference.velocity_n;
  e.segment<3>(6) = computed.displacement_n - reference.displacement_n;
  return e;
}

/// The initial state perturbed by delta in navigation state i (0-8).
NavState perturbed(NavState s, int i, double delta) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  d(i % 3) = delta;
  if (i < 3) {
    s.q_nb = (rotationVectorToQuaternion(-d) * s.q_nb).normalized();  // (I - [phi x]) C
  } else if (i < 6) {
    s.velocity_n += d;
  } else {
    s.displacement_n += d;
    s.position.latitude += d.y() / (earth::meridianRadius(s.position.latitude) + s.position.height);
    s.position.longitude += d.x() / ((earth::primeVerticalRadius(s.position.latitude) + s.position.height) *
                                     std::cos(s.position.latitude));
    s.position.height += d.z();
  }
  return s;
}

/// The zero-motion update of `P` (velocity sigma 0.01 m/s, position 0.02 m) in the
/// Joseph form with plain matrices; its gain in `K`.
StateMatrix josephUpdate(const StateMatrix& P, Eigen::Matrix<double, kStateCount, 6>& K) {
  Eigen::Matrix<double, 6, kStateCount> H = Eigen::Matrix<double, 6, kStateCount>::Zero();
  H.middleCols<6>(3).setIdentity();
  Matrix6 R = Matrix6::Zero();
  R.diagonal() << 1e-4, 1e-4, 1e-4, 4e-4, 4e-4, 4e-4;
  const Matrix6 S = H * P * H.transpose() + R;
  K = P * H.transpose() * S.inverse();
  const StateMatrix IKH = StateMatrix::Identity() - K * H;
  return IKH * P * IKH.transpose() + K * R * K.transpose();
}

}  // namespace

class TestErrorStateModel : public QObject {
  Q_OBJECT
 private slots:
  void transitionMatchesFiniteDifferences_data();
  void transitionMatchesFiniteDifferences();
  void blockFormsMatchDenseAlgebra();
  void jointUpdateMatchesJosephForm();
  void initialCovarianceIsPositiveDefinite();
  void relevelIsALinearMapOfTheStates();
  void stillRateJacobianMatchesFiniteDifferences();
  void stillRateUpdateIsTheConditionalGaussian();
};

void TestErrorStateModel::transitionMatchesFiniteDifferences_data() {
  QTest::addColumn<int>("scenario");
  QTest::newRow("level, still") << 0;
  QTest::newRow("tilted, 10 deg/s about x") << 1;
  QTest::newRow("on its side, 30 deg/s about a skew axis") << 2;
}

void TestErrorStateModel::transitionMatchesFiniteDifferences() {
  // Perturb each of the 30 states, run the nonlinear strapdown with and without the
  // perturbation for 2 s, and compare the difference with Phi times the perturbation
  // (central differences; Phi is the product of the per-sample discretised model).
  QFETCH(int, scenario);
  const Scenario scenarios[] = {
      {"still", Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.0, 100.0},
      {"x", Eigen::Vector3d(0.2, -0.1, 0.7), Eigen::Vector3d::UnitX(), 10.0, 100.0},
      {"skew", Eigen::Vector3d(0.5 * units::kPi, 0.0, 1.0), Eigen::Vector3d(1.0, -2.0, 0.5).normalized(), 30.0,
       400.0},
  };
  const Scenario& sc = scenarios[scenario];
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;  // a prior for the G steps
  const double rate = sc.sampleRate, duration = 2.0;
  Trajectory trajectory(siteOf(spec), levelAttitude(0.3) * rotationVectorToQuaternion(sc.startRotation));
  if (sc.rateDegS > 0.0) {
    TurnProfile profile;
    profile.rampFraction = 0.25;
    trajectory.addTurn(sc.axis, sc.rateDegS * units::kDeg * duration * 0.75, duration, profile);
  } else {
    trajectory.addStill(duration);
  }
  std::vector<ImuSample> ideal;
  for (int k = 0; k <= int(duration * rate); ++k) ideal.push_back(idealImuSample(trajectory, k / rate));

  // Phi over the interval from the model, linearised along the true motion.
  StateMatrix Phi = StateMatrix::Identity();
  for (std::size_t k = 1; k < ideal.size(); ++k) {
    LinearizationPoint p;
    const MotionState m0 = trajectory.at(ideal[k - 1].t), m1 = trajectory.at(ideal[k].t);
    p.C_nb = 0.5 * (m0.q_nb.toRotationMatrix() + m1.q_nb.toRotationMatrix());
    p.omega_b = 0.5 * (ideal[k - 1].gyro + ideal[k].gyro);
    p.f_b = 0.5 * (ideal[k - 1].accel + ideal[k].accel);
    p.latitude = spec.site.latitude;
    p.height = spec.site.height;
    Phi = discretize(errorDynamics(p), ideal[k].t - ideal[k - 1].t).dense() * Phi;
  }

  NavState start;
  start.q_nb = trajectory.at(0.0).q_nb;
  start.position = trajectory.site();
  const NavState nominal = run(ideal, start, ErrorTerms{});
  const TermVector prior = spec.termPriorSigma();
  for (int i = 0; i < kStateCount; ++i) {
    // Steps: 1e-5 rad, 1e-3 m/s, 1 m, and a tenth of each sensor term's prior.
    const double delta = i < 3 ? 1e-5 : i < 6 ? 1e-3 : i < 9 ? 1.0 : 0.1 * prior(i - 9);
    Eigen::Matrix<double, 9, 1> numeric;
    if (i < kNavStateCount) {
      numeric = (navError(run(ideal, perturbed(start, i, delta), ErrorTerms{}), nominal) -
                 navError(run(ideal, perturbed(start, i, -delta), ErrorTerms{}), nominal)) / (2.0 * delta);
    } else {
      TermVector plus = TermVector::Zero(), minus = TermVector::Zero();
      plus(i - 9) = delta;
      minus(i - 9) = -delta;
      numeric = (navError(run(ideal, start, ErrorTerms::fromVector(plus)), nominal) -
                 navError(run(ideal, start, ErrorTerms::fromVector(minus)), nominal)) / (2.0 * delta);
    }
    // Block by block (attitude, velocity, position rows), so that a small coupling is
    // not hidden behind a large one in the same column.
    for (int b = 0; b < 3; ++b) {
      const Eigen::Vector3d model = Phi.block<3, 1>(3 * b, i), fd = numeric.segment<3>(3 * b);
      const double scale = std::max(model.norm(), fd.norm());
      if (qEnvironmentVariableIsSet("FD_VERBOSE"))
        qInfo("state %d block %d: %.3g of %.3g", i, b, (model - fd).norm(), scale);
      // The floor is the round-off of the differences: ~1e-16 per step over the run,
      // divided by the step.
      QVERIFY2((model - fd).norm() <= 3e-3 * scale + 1e-13 + 1e-13 / delta,
               qPrintable(QStringLiteral("state %1, rows %2-%3: |model - numeric| = %4 of %5")
                              .arg(i).arg(3 * b).arg(3 * b + 2).arg((model - fd).norm()).arg(scale)));
    }
  }
}

void TestErrorStateModel::blockFormsMatchDenseAlgebra() {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  LinearizationPoint p;
  p.C_nb = rotationVectorToQuaternion(Eigen::Vector3d(0.3, -1.1, 2.0)).toRotationMatrix();
  p.omega_b = Eigen::Vector3d(0.2, -0.4, 0.1);
  p.f_b = p.C_nb.transpose() * Eigen::Vector3d(0.1, -0.2, 9.8);
  p.latitude = 0.7;
  p.height = 100.0;
  const ErrorDynamics F = errorDynamics(p);
  const double T = 0.01;
  const StateMatrix FT = F.dense() * T;
  const StateMatrix PhiDense = StateMatrix::Identity() + FT + 0.5 * FT * FT;
  const Transition Phi = discretize(F, T);
  QVERIFY((Phi.dense() - PhiDense).cwiseAbs().maxCoeff() < 1e-15);
  // Without g-sensitivity: the same on the first 30 states, and B's G columns zero.
  const Transition Phi30 = discretize(F, T, kBaseTermCount);
  QVERIFY((Phi30.dense() - PhiDense).leftCols<30>().cwiseAbs().maxCoeff() < 1e-15);
  QVERIFY(Phi30.B.rightCols<9>().isZero(0.0));

  // A random positive definite P; the block propagation against Phi P Phi' + Q.
  StateMatrix A;
  for (int i = 0; i < kStateCount * kStateCount; ++i) A.data()[i] = n(rng);
  StateMatrix P = A * A.transpose() + StateMatrix::Identity();
  const NavMatrix Qk = discreteProcessNoise(Phi, p.C_nb, 1e-4, 1e-3, T);
  StateMatrix Qdense = StateMatrix::Zero();
  Qdense.topLeftCorner<9, 9>() = Qk;
  // Q of DESIGN.md section 5 with the dense G.
  Eigen::Matrix<double, kStateCount, 6> G = Eigen::Matrix<double, kStateCount, 6>::Zero();
  G.block<3, 3>(0, 0) = -p.C_nb;
  G.block<3, 3>(3, 3) = p.C_nb;
  Matrix6 Q = Matrix6::Zero();
  Q.diagonal() << Eigen::Vector3d::Constant(1e-8), Eigen::Vector3d::Constant(1e-6);
  const StateMatrix Qexpected = 0.5 * T * (PhiDense * G * Q * G.transpose() * PhiDense.transpose() + G * Q * G.transpose());
  QVERIFY((Qdense - Qexpected).cwiseAbs().maxCoeff() < 1e-20);

  const StateMatrix expected = PhiDense * P * PhiDense.transpose() + Qexpected;
  StateMatrix P30 = P;
  propagateCovariance(P, Phi, Qk, kTermCount);
  QVERIFY2((P - expected).cwiseAbs().maxCoeff() < 1e-10 * expected.cwiseAbs().maxCoeff(),
           qPrintable(QString::number((P - expected).cwiseAbs().maxCoeff())));

  // Without g-sensitivity the G rows and columns are zero and stay so; the 30-state
  // corner is what the dense algebra gives for it.
  P30.bottomRows<9>().setZero();
  P30.rightCols<9>().setZero();
  const StateMatrix expected30 = PhiDense * P30 * PhiDense.transpose() + Qexpected;
  propagateCovariance(P30, Phi30, Qk, kBaseTermCount);
  QVERIFY((P30 - expected30).cwiseAbs().maxCoeff() < 1e-10 * expected30.cwiseAbs().maxCoeff());
  QVERIFY(P30.bottomRows<9>().isZero(0.0) && P30.rightCols<9>().isZero(0.0));
}

void TestErrorStateModel::jointUpdateMatchesJosephForm() {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> n(0.0, 1.0);
  StateMatrix A;
  for (int i = 0; i < kStateCount * kStateCount; ++i) A.data()[i] = n(rng);
  StateMatrix P = 1e-4 * (A * A.transpose()) + 1e-6 * StateMatrix::Identity();
  P = 0.5 * (P + P.transpose()).eval();  // a product's two triangles can differ in the last bit
  const ZeroMotionNoise noise{0.01, 0.02};
  StateMatrix P30 = P;
  Eigen::Matrix<double, kStateCount, 6> K;
  const StateMatrix expected = josephUpdate(P, K);
  // The gate's S, taken before the update, is the update's own.
  const Matrix6 gateS = zeroMotionInnovationCovariance(P, noise);
  const ZeroMotionGain gain = updateCovariance(P, noise, kTermCount);
  QVERIFY((gateS - gain.S).cwiseAbs().maxCoeff() < 1e-12 * gain.S.cwiseAbs().maxCoeff());
  QVERIFY((gain.K - K).cwiseAbs().maxCoeff() < 1e-9 * K.cwiseAbs().maxCoeff());
  QVERIFY((P - expected).cwiseAbs().maxCoeff() < 1e-9 * expected.cwiseAbs().maxCoeff());
  QVERIFY((P - P.transpose()).cwiseAbs().maxCoeff() == 0.0);

  // The 30-state form on a P whose G rows and columns are zero: the same as the dense
  // update of that P, G untouched, and the same as the dense reference function.
  P30.bottomRows<9>().setZero();
  P30.rightCols<9>().setZero();
  Eigen::Matrix<double, kStateCount, 6> K30;
  const StateMatrix expected30 = josephUpdate(P30, K30);
  StateMatrix dense30 = P30;
  const ZeroMotionGain gain30 = updateCovariance(P30, noise, kBaseTermCount);
  updateCovarianceDense(dense30, noise, kBaseTermCount);
  QVERIFY((gain30.K - K30).cwiseAbs().maxCoeff() < 1e-9 * K30.cwiseAbs().maxCoeff());
  QVERIFY((P30 - expected30).cwiseAbs().maxCoeff() < 1e-9 * expected30.cwiseAbs().maxCoeff());
  QVERIFY((dense30 - expected30).cwiseAbs().maxCoeff() < 1e-9 * expected30.cwiseAbs().maxCoeff());
  QVERIFY(P30.bottomRows<9>().isZero(0.0) && gain30.K.bottomRows<9>().isZero(0.0));
}

void TestErrorStateModel::initialCovarianceIsPositiveDefinite() {
  const SensorSpec spec = SensorSpec::defaults();
  const Eigen::Matrix3d C = levelAttitude(0.2).toRotationMatrix();
  const StateMatrix P0 = initialCovariance(spec, C, C.transpose() * Eigen::Vector3d(0, 0, 9.8), 60.0, spec.termPriorSigma());
  QVERIFY((P0 - P0.transpose()).cwiseAbs().maxCoeff() == 0.0);
  using Matrix30 = Eigen::Matrix<double, 30, 30>;
  QCOMPARE(Eigen::LLT<Matrix30>(P0.topLeftCorner<30, 30>()).info(), Eigen::Success);
  QVERIFY(P0.bottomRows<9>().isZero(0.0) && P0.rightCols<9>().isZero(0.0));  // no G
  SensorSpec withG = spec;
  withG.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  const StateMatrix P0g =
      initialCovariance(withG, C, C.transpose() * Eigen::Vector3d(0, 0, 9.8), 60.0, withG.termPriorSigma());
  QCOMPARE(Eigen::LLT<StateMatrix>(P0g).info(), Eigen::Success);
  // The sensor block is the prior; the tilt carries the levelling correlation with Ba.
  const TermVector prior = spec.termPriorSigma();
  for (int i = 0; i < kTermCount; ++i) QCOMPARE(P0(9 + i, 9 + i), prior(i) * prior(i));
  QVERIFY(std::abs(P0(0, 9 + 4)) > 0.0);   // phi_E with Bay (body y points North-ish)
  QCOMPARE(P0(2, 9 + 4), 0.0);             // heading does not depend on it
  QVERIFY(std::abs(P0(0, 0) - (std::pow(5 * units::kArcmin, 2) + std::pow(2e-3 * units::kG / 9.8, 2))) <
          0.1 * P0(0, 0));
}

void TestErrorStateModel::relevelIsALinearMapOfTheStates() {
  // Levelled again from a still's force, then anchored (calibration_filter.h): the new
  // tilt is L times the term errors plus noise n, the heading a (h + m) with m the let-go,
  // velocity and position the anchor's noise, the terms as they were. That map written
  // densely, x' = J x + w, gives J P J' + cov(w), which the block form must equal; with
  // a let-go beyond any heading, a scales the heading to pi / sqrt(3).
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1e-2);
  StateMatrix A;
  for (int i = 0; i < kStateCount * kStateCount; ++i) A.data()[i] = n(rng);
  const StateMatrix P = A * A.transpose() + 1e-6 * StateMatrix::Identity();
  const Eigen::Matrix3d C = rotationVectorToQuaternion(Eigen::Vector3d(0.5, -0.2, 1.3)).toRotationMatrix();
  const TiltJacobian L = levellingTilt(9.8, C, C.transpose() * Eigen::Vector3d(0.0, 0.0, 9.8));
  const ZeroMotionNoise noise{0.01, 0.02};
  const double tiltNoise = 4e-6;
  for (const double letGo : {0.05, 3.0}) {
    StateMatrix levelled = P;
    relevelAttitude(levelled, L, tiltNoise, letGo);
    anchorNavigation(levelled, 0.0, noise);

    const double a = std::min(1.0, kAnyHeadingSigma / std::sqrt(P(2, 2) + letGo * letGo));
    StateMatrix J = StateMatrix::Zero();
    J.block<2, kSensorStateCount>(0, states::kSensor) = L;
    J(2, 2) = a;
    J.bottomRightCorner<kSensorStateCount, kSensorStateCount>().setIdentity();
    StateMatrix W = StateMatrix::Zero();
    W.diagonal().head<2>().setConstant(tiltNoise);
    W(2, 2) = a * a * letGo * letGo;
    W.diagonal().segment<3>(states::kVelocity).setConstant(noise.velocity * noise.velocity);
    W.diagonal().segment<3>(states::kPosition).setConstant(noise.position * noise.position);
    const StateMatrix expected = J * P * J.transpose() + W;
    QVERIFY2((levelled - expected).cwiseAbs().maxCoeff() < 1e-12 * expected.cwiseAbs().maxCoeff(),
             qPrintable(QString::number((levelled - expected).cwiseAbs().maxCoeff())));
    QCOMPARE(Eigen::LLT<StateMatrix>(levelled).info(), Eigen::Success);
    if (letGo > 1.0) QVERIFY(std::abs(levelled(2, 2) - kAnyHeadingSigma * kAnyHeadingSigma) < 1e-12);
  }
}

QTEST_GUILESS_MAIN(TestErrorStateModel)
#include "test_error_state_model.moc"

namespace {

/// A still, tilted unit at 45 deg latitude: its attitude, the true rate (the Earth
/// rate) and specific force.
LinearizationPoint tiltedStill() {
  LinearizationPoint p;
  p.C_nb = (levelAttitude(0.3) * rotationVectorToQuaternion(Eigen::Vector3d(0.4, -0.9, 0.2))).toRotationMatrix();
  p.latitude = 45.0 * units::kDeg;
  p.omega_b = p.C_nb.transpose() * earth::earthRateNav(p.latitude);
  p.f_b = p.C_nb.transpose() * Eigen::Vector3d(0.0, 0.0, earth::normalGravity(p.latitude, 0.0));
  return p;
}

}  // namespace

void TestErrorStateModel::stillRateJacobianMatchesFiniteDifferences() {
  // z = what the gyro reads less the Earth rate the computed attitude expects there, for
  // a unit with sensor terms x_s and the computed attitude C_c = (I - [phi x]) C; each of
  // the 3 + 30 columns of H against central differences of that nonlinear z.
  const LinearizationPoint p = tiltedStill();
  const Eigen::Vector3d w_ie = earth::earthRateNav(p.latitude);
  const auto z = [&](const Eigen::Vector3d& phi, const TermVector& terms) {
    const Eigen::Matrix3d C_c = rotationVectorToQuaternion(-phi).toRotationMatrix() * p.C_nb;
    return Eigen::Vector3d(ErrorTerms::fromVector(terms).applyGyro(p.omega_b, p.f_b) - C_c.transpose() * w_ie);
  };
  const StillRateObservation o = stillRateObservation(p, Transition{}, 1e-4, 0.01);
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double h = 1e-3;
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(i);
    const Eigen::Vector3d column = (z(d, TermVector::Zero()) - z(-d, TermVector::Zero())) / (2.0 * h);
    worst = std::max(worst, (column - o.H.col(states::kAttitude + i)).norm() / w_ie.norm());
  }
  QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
  for (int i = 0; i < kTermCount; ++i) {
    const double h = 1e-4;
    const TermVector d = h * TermVector::Unit(i);
    const Eigen::Vector3d column = (z(Eigen::Vector3d::Zero(), d) - z(Eigen::Vector3d::Zero(), -d)) / (2.0 * h);
    const Eigen::Vector3d expected = o.H.col(states::kSensor + i);
    QVERIFY2((column - expected).norm() <= 1e-9 * std::max(1.0, expected.norm()), kTermNames[std::size_t(i)].data());
  }
}

void TestErrorStateModel::stillRateUpdateIsTheConditionalGaussian() {
  // Over one 0.01 s interval of a still unit, x_k = Phi x_{k-1} + the gyro noise turned
  // into attitude, and z = H x_k + the mean of the same noise. Written out over 200
  // sub-steps as a linear map of independent Gaussians, the exact posterior covariance
  // of x_k given z against the filter's propagation (Qk) and correlated update (M).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr int n = kNavStateCount + kTermCount;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n * n; ++i) A.data()[i] = normal(rng);
  // Attitude to a microradian (the interval's noise turns it by about as much), velocity
  // cm/s, position cm, terms at Table 1 size.
  Eigen::VectorXd scale(n);
  scale << Eigen::Vector3d::Constant(1e-6), Eigen::Vector3d::Constant(1e-2), Eigen::Vector3d::Constant(1e-2),
      SensorSpec::defaults().termsAtSpecMagnitude().toVector().head(kBaseTermCount),
      Eigen::VectorXd::Constant(9, 1e-5);
  const Eigen::MatrixXd previous =
      scale.asDiagonal() * (A * A.transpose() / n + 0.1 * Eigen::MatrixXd::Identity(n, n)) * scale.asDiagonal();

  const LinearizationPoint p = tiltedStill();
  const double T = 0.01, arw = 0.05 * units::kDegPerSqrtHour;
  const int m = 200;
  const double dt = T / m;
  const ErrorDynamics F = errorDynamics(p);
  const Transition Phi = discretize(F, T);
  const StillRateObservation o = stillRateObservation(p, Phi, arw, T);
  const Eigen::MatrixXd H = o.H.leftCols(n);

  // u = [x_{k-1}; n_1 .. n_m], n_j the mean gyro noise over sub-step j (variance ARW^2 / dt).
  Eigen::MatrixXd Lx = Eigen::MatrixXd::Zero(n, n + 3 * m), Lz = Eigen::MatrixXd::Zero(3, n + 3 * m);
  Lx.leftCols(n) = Phi.dense().topLeftCorner(n, n);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, 3);
  G.topRows(3) = -p.C_nb;
  for (int j = 0; j < m; ++j) {
    const double remaining = T - (j + 0.5) * dt;  // from the sub-step's middle to the end
    Lx.middleCols(n + 3 * j, 3) = discretize(F, remaining).dense().topLeftCorner(n, n) * G * dt;
    Lz.middleCols(n + 3 * j, 3) = Eigen::Matrix3d::Identity() / m;
  }
  Lz += H * Lx;
  Eigen::VectorXd variance(n + 3 * m);
  variance << previous.diagonal(), Eigen::VectorXd::Constant(3 * m, arw * arw / dt);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n + 3 * m, n + 3 * m);
  U.topLeftCorner(n, n) = previous;
  U.diagonal().tail(3 * m) = variance.tail(3 * m);
  const Eigen::MatrixXd Sxx = Lx * U * Lx.transpose(), Sxz = Lx * U * Lz.transpose(), Szz = Lz * U * Lz.transpose();
  const Eigen::MatrixXd exact = Sxx - Sxz * Szz.ldlt().solve(Sxz.transpose());

  StateMatrix P = StateMatrix::Zero();
  P.topLeftCorner(n, n) = previous;
  propagateCovariance(P, Phi, discreteProcessNoise(Phi, p.C_nb, arw, 0.0, T), kTermCount);
  updateStillRate(P, o, kTermCount);
  // Entry by entry against the exact correlation scale sqrt(P_ii P_jj).
  const Eigen::VectorXd sd = exact.diagonal().cwiseSqrt();
  const Eigen::MatrixXd difference = (P.topLeftCorner(n, n) - exact).cwiseQuotient(sd * sd.transpose());
  qInfo("largest difference %.2e of sqrt(P_ii P_jj); attitude sigma %.3e rad", difference.cwiseAbs().maxCoeff(),
        sd(0));
  QVERIFY(difference.cwiseAbs().maxCoeff() < 1e-4);
  // Without M (the noise taken as independent) the attitude comes out measurably wrong.
  StateMatrix independent = StateMatrix::Zero();
  independent.topLeftCorner(n, n) = previous;
  propagateCovariance(independent, Phi, discreteProcessNoise(Phi, p.C_nb, arw, 0.0, T), kTermCount);
  StillRateObservation withoutM = o;
  withoutM.M.setZero();
  updateStillRate(independent, withoutM, kTermCount);
  const double withoutMDifference =
      ((independent.topLeftCorner(n, n) - exact).cwiseQuotient(sd * sd.transpose())).cwiseAbs().maxCoeff();
  qInfo("without M: %.2e", withoutMDifference);
  QVERIFY(withoutMDifference > 1e-2);
}
