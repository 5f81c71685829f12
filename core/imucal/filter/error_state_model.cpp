#include "imucal/filter/error_state_model.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Cholesky>

#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/signal/still_detector.h"

namespace imucal {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Sensor columns (relative to state 9): Bg 0-2, Ba 3-5, dKg 6-14, dKa 15-20, G 21-29.
constexpr int kGyroMatrixColumn = 6;
constexpr int kAccelBiasColumn = 3;
constexpr int kAccelMatrixColumn = 15;

}  // namespace

Eigen::Matrix<double, 3, 6> accelMatrixJacobian(const Vector3d& f) {
  Eigen::Matrix<double, 3, 6> M = Eigen::Matrix<double, 3, 6>::Zero();
  M(0, 0) = f.x();
  M(1, 1) = f.x();
  M(1, 3) = f.y();
  M(2, 2) = f.x();
  M(2, 4) = f.y();
  M(2, 5) = f.z();
  return M;
}

Eigen::Matrix<double, 3, 9> fullMatrixJacobian(const Vector3d& v) {
  Eigen::Matrix<double, 3, 9> M;
  for (int col = 0; col < 3; ++col) M.block<3, 3>(0, 3 * col) = v(col) * Matrix3d::Identity();
  return M;
}

ErrorDynamics errorDynamics(const LinearizationPoint& p) {
  using namespace states;
  const double L = p.latitude, h = p.height;
  const double rm = earth::meridianRadius(L) + h, rn = earth::primeVerticalRadius(L) + h;
  const double W = earth::kEarthRate;
  const Vector3d omega_ie = earth::earthRateNav(L);
  const Vector3d f_n = p.C_nb * p.f_b;

  ErrorDynamics F;
  // phi' = -[w_ie x] phi + F_phiv dv + F_phip dp - C (Bg + dKg w + G f)
  F.Fnn.block<3, 3>(kAttitude, kAttitude) = -skew(omega_ie);
  F.Fnn(0, kVelocity + 1) = -1.0 / rm;
  F.Fnn(1, kVelocity + 0) = 1.0 / rn;
  F.Fnn(2, kVelocity + 0) = std::tan(L) / rn;
  F.Fnn(1, kPosition + 1) = -W * std::sin(L) / rm;  // the Earth rate moves with latitude
  F.Fnn(2, kPosition + 1) = W * std::cos(L) / rm;
  // dv' = [f^n x] phi - [2 w_ie x] dv + F_vp dp + C (Ba + dKa f). The heading column
  // of [f^n x], (f_N, -f_E, 0), is kept only while a carried unit turns: otherwise a
  // hand-held unit's horizontal specific force is its accelerometers' noise and g
  // times its tilt error, and the noise reads as heading information, which is worth
  // much where the heading is poorly known (the trace of G only turns the heading):
  // with G the sigma of Gxx, Gyy, Gzz was half the noise-free filter's and their
  // errors 5-9 sigma. While carried, the hand's acceleration is real and dropping it
  // gives both options eight times their NEES (README, departures).
  F.Fnn.block<3, 3>(kVelocity, kAttitude) = skew(f_n);
  if (!p.carriedTurn) F.Fnn.block<3, 1>(kVelocity, kAttitude + 2).setZero();
  F.Fnn.block<3, 3>(kVelocity, kVelocity) = -2.0 * skew(omega_ie);
  // Gravity with height and latitude: the exact gradients of the gravity model the
  // strapdown uses. DESIGN.md section 5 writes 2g/R for the first (0.3 % smaller) and
  // leaves out the second (1e-8 s^-2): the finite-difference test sees both.
  F.Fnn(kVelocity + 2, kPosition + 2) = -earth::normalGravityHeightDerivative(L, h);
  F.Fnn(kVelocity + 2, kPosition + 1) = -earth::normalGravityLatitudeDerivative(L, h) / rm;
  // dp' = dv
  F.Fnn.block<3, 3>(kPosition, kVelocity) = Matrix3d::Identity();

  F.Fns.block<3, 3>(kAttitude, 0) = -p.C_nb;
  F.Fns.block<3, 9>(kAttitude, kGyroMatrixColumn) = -p.C_nb * fullMatrixJacobian(p.omega_b);
  F.Fns.block<3, 9>(kAttitude, kGSensitivityOffset) = -p.C_nb * fullMatrixJacobian(p.f_b);
  F.Fns.block<3, 3>(kVelocity, kAccelBiasColumn) = p.C_nb;
  F.Fns.block<3, 6>(kVelocity, kAccelMatrixColumn) = p.C_nb * accelMatrixJacobian(p.f_b);
  return F;
}

StateMatrix ErrorDynamics::dense() const {
  StateMatrix F = StateMatrix::Zero();
  F.topLeftCorner<kNavStateCount, kNavStateCount>() = Fnn;
  F.topRightCorner<kNavStateCount, kSensorStateCount>() = Fns;
  return F;
}

namespace {

/// Runs `f` with the number of terms as a compile-time constant, so that the
/// covariance kernels below are fixed-size for each model.
template <typename Function>
auto withTermCount(int termCount, Function&& f) {
  if (termCount == kBaseTermCount) return f(std::integral_constant<int, kBaseTermCount>{});
  return f(std::integral_constant<int, kTermCount>{});
}

}  // namespace

Transition discretize(const ErrorDynamics& F, double T, int termCount) {
  // (F T)^2 = [[Fnn^2, Fnn Fns], [0, 0]] T^2.
  Transition Phi;
  // Coefficient-based products, as in the kernels below: Eigen's blocked GEMM, which a
  // fixed 9 x 9 by 9 x N product gets by default, cost 9 % of a calibration (docs/profile.md).
  const NavMatrix FnnT = F.Fnn * T;
  Phi.A = NavMatrix::Identity() + FnnT + 0.5 * FnnT.lazyProduct(FnnT);
  // B = Fns T + Fnn Fns T^2 / 2 = E D, Fns's position rows being zero (dp' = dv).
  Phi.E = T * (Eigen::Matrix<double, kNavStateCount, 6>::Identity() + 0.5 * FnnT.leftCols<6>());
  // E D by D's blocks: its attitude rows reach only the gyro terms, its velocity rows only
  // the accelerometer's (errorDynamics). B's and D's columns beyond the model's terms stay
  // zero.
  const auto Ea = Phi.E.leftCols<3>();
  const auto Ev = Phi.E.rightCols<3>();
  withTermCount(termCount, [&](auto N) {
    Phi.D.leftCols<N()>() = F.Fns.topLeftCorner<6, N()>();
    if constexpr (N() == kTermCount) Phi.B.rightCols<9>() = Ea.lazyProduct(Phi.D.topRightCorner<3, 9>());
  });
  Phi.B.leftCols<3>() = Ea.lazyProduct(Phi.D.topLeftCorner<3, 3>());
  Phi.B.middleCols<9>(kGyroMatrixColumn) = Ea.lazyProduct(Phi.D.block<3, 9>(0, kGyroMatrixColumn));
  Phi.B.middleCols<3>(kAccelBiasColumn) = Ev.lazyProduct(Phi.D.block<3, 3>(3, kAccelBiasColumn));
  Phi.B.middleCols<6>(kAccelMatrixColumn) = Ev.lazyProduct(Phi.D.block<3, 6>(3, kAccelMatrixColumn));
  return Phi;
}

StateMatrix Transition::dense() const {
  StateMatrix Phi = StateMatrix::Identity();
  Phi.topLeftCorner<kNavStateCount, kNavStateCount>() = A;
  Phi.topRightCorner<kNavStateCount, kSensorStateCount>() = B;
  return Phi;
}

NavMatrix discreteProcessNoise(const Transition& Phi, const Matrix3d& C_nb, double arw, double vrw,
                               double T) {
  // G Q G' has blocks C ARW^2 C' = ARW^2 I (phi) and VRW^2 I (dv), C a rotation, and zero
  // beyond: Phi G Q G' Phi' needs only the attitude and velocity columns of A.
  const Matrix3d CCt = C_nb * C_nb.transpose();
  const auto A1 = Phi.A.leftCols<3>();
  const auto A2 = Phi.A.middleCols<3>(3);
  const Eigen::Matrix<double, kNavStateCount, 3> A1Q = A1.lazyProduct(arw * arw * CCt);
  const Eigen::Matrix<double, kNavStateCount, 3> A2Q = A2.lazyProduct(vrw * vrw * CCt);
  NavMatrix Qk = A1Q.lazyProduct(A1.transpose()) + A2Q.lazyProduct(A2.transpose());
  Qk.block<3, 3>(0, 0) += arw * arw * CCt;
  Qk.block<3, 3>(3, 3) += vrw * vrw * CCt;
  return 0.5 * T * Qk;
}

namespace {

/// M D' for an M whose columns are the model's terms (21 or 30) and D of Transition: D's
/// attitude rows reach only the gyro terms (Bg, dKg, G), its velocity rows only the
/// accelerometer's (Ba, dKa), as errorDynamics makes them.
template <typename Matrix>
Eigen::Matrix<double, Matrix::RowsAtCompileTime, 6> timesDTransposed(const Matrix& M,
                                                                       const Transition::CouplingFactor& D) {
  const auto Da = D.topRows<3>();
  const auto Dv = D.bottomRows<3>();
  const auto DaMatrix = Da.middleCols<9>(kGyroMatrixColumn);
  const auto DvBias = Dv.middleCols<3>(kAccelBiasColumn);
  const auto DvMatrix = Dv.middleCols<6>(kAccelMatrixColumn);
  Eigen::Matrix<double, Matrix::RowsAtCompileTime, 6> MDt;
  MDt.template leftCols<3>() = M.template leftCols<3>().lazyProduct(Da.leftCols<3>().transpose()) +
                               M.template middleCols<9>(kGyroMatrixColumn).lazyProduct(DaMatrix.transpose());
  if constexpr (Matrix::ColsAtCompileTime == kTermCount)
    MDt.template leftCols<3>() +=
        M.template rightCols<9>().lazyProduct(Da.middleCols<9>(kGSensitivityOffset).transpose());
  MDt.template rightCols<3>() = M.template middleCols<3>(kAccelBiasColumn).lazyProduct(DvBias.transpose()) +
                                M.template middleCols<6>(kAccelMatrixColumn).lazyProduct(DvMatrix.transpose());
  return MDt;
}

template <int N>
void propagateCovarianceOf(StateMatrix& P, const Transition& Phi, const NavMatrix& Qk) {
  // With P = [[Pnn, Pns], [Psn, Pss]] and Phi = [[A, B], [0, I]]:
  //   Psn' = Psn A' + Pss B' = X + Y,   Pss' = Pss,
  //   Pnn' = A Pnn A' + A Pns B' + B Psn A' + B Pss B' + Qk = A Pnn A' + B X + (B X)' + B Y + Qk,
  // and since Pnn' is made symmetric, sym(B X + (B X)' + B Y) = sym(B (2 X + Y)): one
  // product less. The products run down the N sensor rows, where Eigen's packets fit
  // better than down the 9 navigation rows (docs/profile.md).
  using SensorNav = Eigen::Matrix<double, N, kNavStateCount>;
  const auto Pnn = P.topLeftCorner<kNavStateCount, kNavStateCount>();
  const auto Psn = P.block<N, kNavStateCount>(states::kSensor, 0);
  const auto Pss = P.block<N, N>(states::kSensor, states::kSensor);
  // Coefficient-based products: at these sizes faster than the blocked GEMM kernels.
  // B = E D (discretize), so Pss B' = (Pss D') E' and B Z = E (D Z), and D's attitude
  // rows reach only the gyro terms, its velocity rows only the accelerometer's: a quarter
  // fewer products in these two than with B (docs/profile.md).
  const SensorNav X = Psn.lazyProduct(Phi.A.transpose());
  const SensorNav Y = timesDTransposed(Pss, Phi.D).lazyProduct(Phi.E.transpose());
  const SensorNav PsnNew = X + Y;
  const SensorNav Z = 2.0 * X + Y;
  const Eigen::Matrix<double, 6, kNavStateCount> DZ = timesDTransposed(Z.transpose(), Phi.D).transpose();
  const NavMatrix BZ = Phi.E.lazyProduct(DZ);
  NavMatrix PnnNew = Phi.A.lazyProduct(Pnn).lazyProduct(Phi.A.transpose()) + BZ + Qk;
  PnnNew = 0.5 * (PnnNew + PnnNew.transpose()).eval();
  P.topLeftCorner<kNavStateCount, kNavStateCount>() = PnnNew;
  P.block<N, kNavStateCount>(states::kSensor, 0) = PsnNew;
  P.block<kNavStateCount, N>(0, states::kSensor) = PsnNew.transpose();
}

/// Column j of P's lower triangle less that of Mt Mt' (rows j to n - 1: a fixed-size
/// product down the rows, where Eigen's packets fit), mirrored into row j, so that P
/// stays symmetric to the last bit: half the products of the whole (docs/profile.md).
template <int n, int j>
void downdateColumn(StateMatrix& P, const Eigen::Matrix<double, n, 6>& Mt) {
  constexpr int rows = n - j;
  const Eigen::Matrix<double, rows, 1> d = Mt.template bottomRows<rows>().lazyProduct(Mt.row(j).transpose());
  P.col(j).template segment<rows>(j) -= d;
  P.row(j).template segment<rows>(j) = P.col(j).template segment<rows>(j).transpose();
}

template <int n, int... j>
void downdateLowerTriangle(StateMatrix& P, const Eigen::Matrix<double, n, 6>& Mt, std::integer_sequence<int, j...>) {
  (downdateColumn<n, j>(P, Mt), ...);
}

template <int N>
ZeroMotionGain updateCovarianceOf(StateMatrix& P, const ZeroMotionNoise& noise) {
  constexpr int n = kNavStateCount + N;
  // H selects states 3-8, so H P is six rows of P and H P H' a 6x6 block.
  const Eigen::Matrix<double, 6, n> HP = P.block<6, n>(states::kVelocity, 0);
  Vector6 r;
  r << Eigen::Vector3d::Constant(noise.velocity * noise.velocity),
      Eigen::Vector3d::Constant(noise.position * noise.position);
  ZeroMotionGain g;
  g.S = HP.template middleCols<6>(states::kVelocity);
  g.S.diagonal() += r;
  const Eigen::LLT<Matrix6> llt(g.S);
  // With S = L L' and M = L^-1 H P: K = M' L^-1 and the Joseph form
  // P - K H P - (K H P)' + K S K' equals P - M' M for this (optimal) gain. The
  // downdate is computed as one symmetric rank-6 product, so P stays symmetric to the
  // last bit; the filter checks that it stays positive.
  // Both solves by substitution over fixed-size columns (Eigen's triangular solve of a
  // 6 x n right-hand side is a blocked kernel at these sizes): M' = P H' L'^-1, column
  // by column forward, then K = M' L^-1 = P H' S^-1 backward.
  const Matrix6 L = llt.matrixL();
  Eigen::Matrix<double, n, 6> Mt = HP.transpose();
  for (int k = 0; k < 6; ++k) {
    for (int c = 0; c < k; ++c) Mt.col(k) -= L(k, c) * Mt.col(c);
    Mt.col(k) /= L(k, k);
  }
  Eigen::Matrix<double, n, 6> K = Mt;
  for (int k = 5; k >= 0; --k) {
    for (int c = k + 1; c < 6; ++c) K.col(k) -= L(c, k) * K.col(c);
    K.col(k) /= L(k, k);
  }
  g.K.topRows<n>() = K;
  downdateLowerTriangle<n>(P, Mt, std::make_integer_sequence<int, n>{});
  return g;
}

}  // namespace

void propagateCovariance(StateMatrix& P, const Transition& Phi, const NavMatrix& Qk, int termCount) {
  withTermCount(termCount, [&](auto N) { propagateCovarianceOf<N()>(P, Phi, Qk); });
}

void releasePosition(StateMatrix& P, double carry) {
  P.block<3, 3>(states::kPosition, states::kPosition).diagonal().array() += carry * carry;
}

void anchorNavigation(StateMatrix& P, double attitude, const ZeroMotionNoise& noise) {
  P.middleRows<6>(states::kVelocity).setZero();
  P.middleCols<6>(states::kVelocity).setZero();
  P.block<3, 3>(states::kVelocity, states::kVelocity).diagonal().setConstant(noise.velocity * noise.velocity);
  P.block<3, 3>(states::kPosition, states::kPosition).diagonal().setConstant(noise.position * noise.position);
  P.block<3, 3>(states::kAttitude, states::kAttitude).diagonal().array() += attitude * attitude;
}

TiltJacobian levellingTilt(double gravity, const Matrix3d& C_nb, const Vector3d& f_b) {
  Eigen::Matrix<double, 3, kSensorStateCount> dfJ = Eigen::Matrix<double, 3, kSensorStateCount>::Zero();
  dfJ.block<3, 3>(0, 3) = Matrix3d::Identity();
  dfJ.block<3, 6>(0, 15) = accelMatrixJacobian(f_b);
  const Eigen::Matrix<double, 3, kSensorStateCount> CdfJ = C_nb * dfJ;
  TiltJacobian L;
  L.row(0) = -CdfJ.row(1) / gravity;
  L.row(1) = CdfJ.row(0) / gravity;
  return L;
}

void relevelAttitude(StateMatrix& P, const TiltJacobian& L, double tiltNoise, double headingLetGo) {
  using namespace states;
  const auto Pss = P.bottomRightCorner<kSensorStateCount, kSensorStateCount>();
  const Eigen::Matrix<double, kSensorStateCount, 1> Psh = P.block<kSensorStateCount, 1>(kSensor, kAttitude + 2);
  const double Phh = P(kAttitude + 2, kAttitude + 2);
  const TiltJacobian LPss = L * Pss;
  P.middleRows<3>(kAttitude).setZero();
  P.middleCols<3>(kAttitude).setZero();
  P.block<2, kSensorStateCount>(kAttitude, kSensor) = LPss;
  P.block<kSensorStateCount, 2>(kSensor, kAttitude) = LPss.transpose();
  P.block<2, 2>(kAttitude, kAttitude) = LPss * L.transpose();
  P.block<2, 2>(kAttitude, kAttitude).diagonal().array() += tiltNoise;
  // The heading h' = a (h + m), m the let-go, a <= 1 where that would exceed any heading.
  const double letGo = Phh + headingLetGo * headingLetGo;
  const double a = std::min(1.0, kAnyHeadingSigma / std::sqrt(letGo));
  P.block<1, kSensorStateCount>(kAttitude + 2, kSensor) = a * Psh.transpose();
  P.block<kSensorStateCount, 1>(kSensor, kAttitude + 2) = a * Psh;
  P.block<2, 1>(kAttitude, kAttitude + 2) = a * L * Psh;
  P.block<1, 2>(kAttitude + 2, kAttitude) = a * (L * Psh).transpose();
  P(kAttitude + 2, kAttitude + 2) = a * a * letGo;
}

Matrix6 zeroMotionInnovationCovariance(const StateMatrix& P, const ZeroMotionNoise& noise) {
  Matrix6 S = P.block<6, 6>(states::kVelocity, states::kVelocity);
  S.diagonal().head<3>().array() += noise.velocity * noise.velocity;
  S.diagonal().tail<3>().array() += noise.position * noise.position;
  return S;
}

ZeroMotionNoise zeroMotionNoise(const SensorSpec& spec, bool turning) {
  const double factor = turning ? spec.filter.turningSigmaFactor : 1.0;
  return {spec.filter.zuptSigma * factor, spec.filter.positionSigma * factor};
}

double turningRateThreshold(const SensorSpec& spec) { return StillDetectorConfig::forSpec(spec).rotationRate; }

double turnSpanRate(const SensorSpec& spec) {
  const double threshold = turningRateThreshold(spec);
  return spec.filter.turnSpanRate > 0.0 ? std::min(spec.filter.turnSpanRate, threshold) : 0.5 * threshold;
}

StillRateObservation stillRateObservation(const LinearizationPoint& p, const Transition& Phi, double arw,
                                          double T, double holdRate) {
  using namespace states;
  StillRateObservation o;
  const Matrix3d C_bn = p.C_nb.transpose();
  o.H.block<3, 3>(0, kAttitude) = C_bn * skew(earth::earthRateNav(p.latitude));
  o.H.block<3, 3>(0, kSensor) = Matrix3d::Identity();
  o.H.block<3, 9>(0, kSensor + 6) = fullMatrixJacobian(p.omega_b);
  o.H.block<3, 9>(0, kSensor + kGSensitivityOffset) = fullMatrixJacobian(p.f_b);
  o.M.topRows<kNavStateCount>() = stillRateCrossCovariance(Phi, p.C_nb, arw);
  o.R = Matrix3d::Identity() * (arw * arw / T + holdRate * holdRate);
  return o;
}

Eigen::Matrix<double, kNavStateCount, 3> stillRateCrossCovariance(const Transition& Phi, const Matrix3d& C_nb,
                                                                   double arw) {
  Eigen::Matrix<double, kNavStateCount, 3> G = Eigen::Matrix<double, kNavStateCount, 3>::Zero();
  G.topRows<3>() = -C_nb;
  return 0.5 * arw * arw * (Phi.A * G + G);
}

namespace {

template <int N>
Eigen::Matrix<double, kStateCount, 3> updateStillRateOf(StateMatrix& P, const StillRateObservation& o) {
  constexpr int n = kNavStateCount + N;
  const auto Pn = P.topLeftCorner<n, n>();
  const Eigen::Matrix<double, 3, n> H = o.H.leftCols<n>();
  const Eigen::Matrix<double, n, 3> PHtM = Pn.lazyProduct(H.transpose()) + o.M.topRows<n>();  // cov(x, z)
  const Eigen::Matrix3d S = H.lazyProduct(PHtM) + o.M.topRows<n>().transpose().lazyProduct(H.transpose()) + o.R;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  // With S = L L' and W = (P H' + M) L'^-1: K = W L^-1 and K S K' = W W'.
  const Eigen::Matrix<double, n, 3> W = llt.matrixU().template solve<Eigen::OnTheRight>(PHtM);
  Eigen::Matrix<double, kStateCount, 3> K = Eigen::Matrix<double, kStateCount, 3>::Zero();
  K.topRows<n>() = llt.matrixL().template solve<Eigen::OnTheRight>(W);
  Eigen::Matrix<double, n, n> WWt = W.lazyProduct(W.transpose());
  WWt.template triangularView<Eigen::StrictlyUpper>() = WWt.transpose();
  P.topLeftCorner<n, n>() -= WWt;
  return K;
}

}  // namespace

Eigen::Matrix<double, kStateCount, 3> updateStillRate(StateMatrix& P, const StillRateObservation& o,
                                                      int termCount) {
  return withTermCount(termCount, [&](auto N) { return updateStillRateOf<N()>(P, o); });
}

ZeroMotionGain updateCovariance(StateMatrix& P, const ZeroMotionNoise& noise, int termCount) {
  return withTermCount(termCount, [&](auto N) { return updateCovarianceOf<N()>(P, noise); });
}

void propagateCovarianceDense(StateMatrix& P, const Transition& Phi, const NavMatrix& Qk, int termCount) {
  const int n = kNavStateCount + termCount;
  const Eigen::MatrixXd PhiD = Phi.dense().topLeftCorner(n, n);
  Eigen::MatrixXd Qd = Eigen::MatrixXd::Zero(n, n);
  Qd.topLeftCorner<kNavStateCount, kNavStateCount>() = Qk;
  P.topLeftCorner(n, n) = PhiD * P.topLeftCorner(n, n) * PhiD.transpose() + Qd;
}

ZeroMotionGain updateCovarianceDense(StateMatrix& P, const ZeroMotionNoise& noise, int termCount) {
  const int n = kNavStateCount + termCount;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6, n);
  H.middleCols<6>(states::kVelocity).setIdentity();
  Matrix6 R = Matrix6::Zero();
  R.diagonal() << Eigen::Vector3d::Constant(noise.velocity * noise.velocity),
      Eigen::Vector3d::Constant(noise.position * noise.position);
  const Eigen::MatrixXd Pn = P.topLeftCorner(n, n);
  ZeroMotionGain g;
  g.S = H * Pn * H.transpose() + R;
  const Eigen::MatrixXd K = Pn * H.transpose() * g.S.inverse();
  g.K.topRows(n) = K;
  const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(n, n) - K * H;
  const Eigen::MatrixXd updated = IKH * Pn * IKH.transpose() + K * R * K.transpose();
  P.topLeftCorner(n, n) = 0.5 * (updated + updated.transpose());
  return g;
}

HeadingSource headingSource(const SensorSpec& spec) {
  const double horizontalEarthRate = earth::kEarthRate * std::cos(spec.site.latitude);
  return spec.gyro.bias < 0.1 * horizontalEarthRate ? HeadingSource::Gyrocompass : HeadingSource::Spec;
}

StateMatrix initialCovariance(const SensorSpec& spec, const Matrix3d& C_nb, const Vector3d& f_b,
                              double stillDuration, const TermVector& termSigma) {
  using namespace states;
  StateMatrix P = StateMatrix::Zero();
  P.bottomRightCorner<kSensorStateCount, kSensorStateCount>() = termSigma.cwiseAbs2().asDiagonal();

  Eigen::Matrix<double, 3, kSensorStateCount> L = Eigen::Matrix<double, 3, kSensorStateCount>::Zero();
  L.topRows<2>() = levellingTilt(spec.gravity(), C_nb, f_b);
  if (headingSource(spec) == HeadingSource::Gyrocompass) {
    const Vector3d omega_ie_b = C_nb.transpose() * earth::earthRateNav(spec.site.latitude);
    Eigen::Matrix<double, 3, kSensorStateCount> dwJ = Eigen::Matrix<double, 3, kSensorStateCount>::Zero();
    dwJ.block<3, 3>(0, 0) = Matrix3d::Identity();
    dwJ.block<3, 9>(0, 6) = fullMatrixJacobian(omega_ie_b);
    dwJ.block<3, 9>(0, kGSensitivityOffset) = fullMatrixJacobian(f_b);
    L.row(2) = -(C_nb * dwJ).row(0) / (earth::kEarthRate * std::cos(spec.site.latitude));
  }
  const auto Pss = P.bottomRightCorner<kSensorStateCount, kSensorStateCount>();
  P.block<3, 3>(kAttitude, kAttitude) = L * Pss * L.transpose();
  P.block<3, kSensorStateCount>(kAttitude, kSensor) = L * Pss;
  P.block<kSensorStateCount, 3>(kSensor, kAttitude) = (L * Pss).transpose();
  Vector3d unexplained = spec.filter.attitudeSigma.cwiseAbs2();
  if (headingSource(spec) == HeadingSource::Gyrocompass)  // white rate noise over the still period
    unexplained.z() = std::pow(spec.gyro.arw / (earth::kEarthRate * std::cos(spec.site.latitude)), 2) / stillDuration;
  P.block<3, 3>(kAttitude, kAttitude).diagonal() += unexplained;
  P.block<3, 3>(kVelocity, kVelocity).diagonal().setConstant(spec.filter.zuptSigma * spec.filter.zuptSigma);
  P.block<3, 3>(kPosition, kPosition).diagonal().setConstant(spec.filter.positionSigma * spec.filter.positionSigma);
  return P;
}

}  // namespace imucal
