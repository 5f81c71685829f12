#include "imucal/coarse/gyro_rotation_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/filter/error_state_model.h"
#include "imucal/model/turn_closure.h"
#include "imucal/coarse/least_squares.h"

namespace imucal {

namespace {

/// The full 3x3 matrix stored column by column from x(first).
Eigen::Matrix3d matrixAt(const GyroTermVector& x, int first) {
  Eigen::Matrix3d K;
  for (int col = 0; col < 3; ++col) K.col(col) = x.segment<3>(first + 3 * col);
  return K;
}
constexpr int kMatrixTerms = 3;  ///< dKg from x(3)
constexpr int kGTerms = 12;      ///< G from x(12)

/// The compensation of a sample by the coarse stage's terms, the filter's own
/// (error_model.h).
SampleCompensation compensationOf(const PoseCompensation& terms) {
  ErrorTerms e;
  e.gyroBias = terms.gyro.head<3>();
  e.gyroMatrix = matrixAt(terms.gyro, kMatrixTerms);
  e.gSensitivity = matrixAt(terms.gyro, kGTerms);
  e.accelBias = terms.accelBias;
  e.accelMatrix = terms.accelMatrix;
  return SampleCompensation(e);
}

/// exp([phi x]) (Rodrigues) and the right Jacobian Jr(phi), with exp(phi + d) =
/// exp(phi) exp(Jr(phi) d) to first order.
void expAndRightJacobian(const Eigen::Vector3d& phi, Eigen::Matrix3d& R, Eigen::Matrix3d* Jr) {
  const double theta = phi.norm();
  const Eigen::Matrix3d W = skew(phi), W2 = W * W;
  double a, b, c, d;  // R = I + a W + b W^2, Jr = I - c W + d W^2
  if (theta < 1e-2) {
    // Their series to theta^4: the next terms are below 3e-16 here, and sin and cos
    // cost a fifth of the coarse stage at a sample's angle (docs/profile.md).
    const double t2 = theta * theta, t4 = t2 * t2;
    a = 1.0 - t2 / 6.0 + t4 / 120.0;
    b = 0.5 - t2 / 24.0 + t4 / 720.0;
    c = b;
    d = 1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / (theta * theta);
    c = b;
    d = (theta - std::sin(theta)) / (theta * theta * theta);
  }
  R = Eigen::Matrix3d::Identity() + a * W + b * W2;
  if (Jr) *Jr = Eigen::Matrix3d::Identity() - c * W + d * W2;
}

/// s of a pose at each end that its gravity direction there is taken from.
constexpr double kGravityWindow = 4.0;
/// Rounds of directions from the terms and terms from the directions, at most.
constexpr int kDirectionRounds = 5;
/// Integrations of the turns in one round at most, and the step (in priors) below
/// which the fit on the linearized turns has reached the integrated turns' solution.
constexpr int kRelinearizations = 10;
constexpr double kRelinearizedStep = 1e-6;

/// The smallest sigma of a pose's mean rate, in horizontal Earth rates.
constexpr double kEarthRateShare = 0.1;
/// The smallest sigma of a motion's rotation per second (rad/s), for noise-free
/// simulations.
constexpr double kRateFloor = 1e-9;

/// Per tangent axis, the 1-sigma of a pose's gravity direction from its scatter.
double directionSigma(const HeldPose& p, double gravity) {
  return p.accelNoise.norm() / std::sqrt(3.0 * static_cast<double>(p.samples.size())) / gravity;
}

/// Per tangent axis, the variance of a pose's gravity direction that the accelerometer
/// terms' covariance gives it: u = f / |f| with f = (I + dKa)^-1 (f~ - Ba), so
/// du = -(I - u u') (dBa + d dKa f) / g to first order.
double directionVarianceFromTerms(const Eigen::Vector3d& f, const Eigen::Matrix<double, 9, 9>& covariance,
                                  double gravity) {
  const Eigen::Vector3d u = f.normalized();
  Eigen::Matrix<double, 3, 9> M;
  M << Eigen::Matrix3d::Identity(), accelMatrixJacobian(f);
  const Eigen::Matrix<double, 3, 9> J = (Eigen::Matrix3d::Identity() - u * u.transpose()) * M / gravity;
  return (J * covariance * J.transpose()).trace() / 2.0;
}

/// int e dt over a motion (turn_closure.h), e from the mean force of each kClosureWindow,
/// as the filter takes it.
double motionExcessForce(const std::vector<ImuSample>& samples, const SampleRange& range,
                         const SampleCompensation& c, const SensorSpec& spec, double gravity) {
  const auto perInterval = static_cast<std::size_t>(std::max(1.0, std::round(spec.sampleRate * kClosureWindow)));
  const double noise = spec.accel.vrw * std::sqrt(spec.sampleRate / static_cast<double>(perInterval));
  double sum = 0.0;
  for (std::size_t k = range.first; k + perInterval <= range.last; k += perInterval) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (std::size_t i = k + 1; i <= k + perInterval; ++i) f += c.force(samples[i].accel);
    f /= static_cast<double>(perInterval);
    sum += excessForce(f, gravity, noise) * (samples[k + perInterval].t - samples[k].t);
  }
  return sum;
}

}  // namespace

int fittedGyroTermCount(const SensorSpec& spec) { return spec.hasGSensitivity() ? kGyroTermCount : kGTerms; }

GyroTermVector gyroPrior(const SensorSpec& spec) {
  const TermVector prior = spec.termPriorSigma();
  GyroTermVector v;
  v << prior.segment<3>(0), prior.segment<9>(6), prior.segment<9>(kGSensitivityOffset);
  if (!spec.hasGSensitivity()) v.tail<9>().setZero();
  return v;
}

GyroTermVector GyroRotationFit::determination(const SensorSpec& spec) const {
  GyroTermVector d = gyroPrior(spec).cwiseQuotient(covariance.diagonal().cwiseSqrt());
  if (!spec.hasGSensitivity()) d.tail<9>().setOnes();  // not in the model: nothing to determine
  return d;
}

MotionTurn integrateMotionTurn(const std::vector<ImuSample>& samples, const SampleRange& range,
                               const PoseCompensation& terms, bool withJacobian) {
  const SampleCompensation c = compensationOf(terms);
  MotionTurn turn;
  Eigen::Matrix3d& C = turn.C;
  Eigen::Matrix3d R, Jr;
  for (std::size_t k = range.first; k < range.last; ++k) {
    const double dt = samples[k + 1].t - samples[k].t;
    const Eigen::Vector3d f = c.force(0.5 * (samples[k].accel + samples[k + 1].accel));
    const Eigen::Vector3d omega = c.rate(0.5 * (samples[k].gyro + samples[k + 1].gyro), f);
    const Eigen::Vector3d phi = dt * omega;
    expAndRightJacobian(phi, R, withJacobian ? &Jr : nullptr);
    C = C * R;
    if (!withJacobian) continue;
    // phi = dt M (w - b - G f): d/db = -dt M; d/d dKg(:, j) = -dt M omega_j (dM = -M dK M);
    // d/dG(:, j) = -dt M f_j. Each block of C Jr dphi is C Jr (-dt M) times a scalar.
    const Eigen::Matrix3d CJrM = -dt * (C * Jr) * c.gyroInverse();
    turn.S.leftCols<3>() += CJrM;
    for (int j = 0; j < 3; ++j) {
      turn.S.block<3, 3>(0, kMatrixTerms + 3 * j) += omega(j) * CJrM;
      turn.S.block<3, 3>(0, kGTerms + 3 * j) += f(j) * CJrM;
    }
  }
  return turn;
}

Eigen::Vector3d turnThroughMotion(const std::vector<ImuSample>& samples, const SampleRange& range,
                                  const PoseCompensation& terms, const Eigen::Vector3d& u,
                                  Eigen::Matrix<double, 3, kGyroTermCount>* jacobian) {
  return integrateMotionTurn(samples, range, terms, jacobian != nullptr).turnAt(GyroTermVector::Zero(), u, jacobian);
}

Eigen::Vector3d MotionTurn::turnAt(const GyroTermVector& dx, const Eigen::Vector3d& u,
                                   Eigen::Matrix<double, 3, kGyroTermCount>* jacobian) const {
  // C(x0 + dx) = exp([psi x]) C with psi = S dx, and exp([(psi + dpsi) x]) =
  // exp([Jl(psi) dpsi x]) exp([psi x]) to first order, Jl(psi) = Jr(psi)': so
  // dv = [v x] C(x0 + dx)' Jl(psi) S d(dx).
  Eigen::Matrix3d R, Jr;
  const Eigen::Vector3d psi = S * dx;
  expAndRightJacobian(psi, R, jacobian ? &Jr : nullptr);
  const Eigen::Matrix3d Cx = R * C;
  const Eigen::Vector3d v = Cx.transpose() * u;
  if (jacobian) *jacobian = skew(v) * Cx.transpose() * Jr.transpose() * S;
  return v;
}

namespace {

/// The gravity direction at sample `at` from samples [from, to] around it: each
/// sample's compensated specific force turned to `at` with the compensated gyro.
Eigen::Vector3d gravityAt(const std::vector<ImuSample>& samples, std::size_t from, std::size_t to, std::size_t at,
                          const PoseCompensation& terms) {
  const SampleCompensation c = compensationOf(terms);
  // C: body at sample k relative to body at `from` (v_from = C v_k).
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity(), R, atC = Eigen::Matrix3d::Identity();
  Eigen::Vector3d sum = c.force(samples[from].accel);
  for (std::size_t k = from; k < to; ++k) {
    const double dt = samples[k + 1].t - samples[k].t;
    const Eigen::Vector3d f = c.force(0.5 * (samples[k].accel + samples[k + 1].accel));
    expAndRightJacobian(dt * c.rate(0.5 * (samples[k].gyro + samples[k + 1].gyro), f), R, nullptr);
    C = C * R;
    if (k + 1 == at) atC = C;
    sum += C * c.force(samples[k + 1].accel);
  }
  return (atC.transpose() * sum).normalized();
}

}  // namespace

PoseGravity poseGravity(const std::vector<ImuSample>& samples, const HeldPose& pose, const PoseCompensation& terms) {
  // At most kGravityWindow of the pose at each end: the gyro also turns with the Earth,
  // which the gravity direction does not, by up to Omega cos(L) times the window.
  std::size_t firstEnd = pose.samples.first, lastStart = pose.samples.last;
  while (firstEnd < pose.samples.last && samples[firstEnd + 1].t - samples[pose.samples.first].t <= kGravityWindow)
    ++firstEnd;
  while (lastStart > pose.samples.first && samples[pose.samples.last].t - samples[lastStart - 1].t <= kGravityWindow)
    --lastStart;
  PoseGravity g;
  g.first = gravityAt(samples, pose.samples.first, firstEnd, pose.samples.first, terms);
  g.last = gravityAt(samples, lastStart, pose.samples.last, pose.samples.last, terms);
  return g;
}

GyroTermVector gyroTermsOf(const ErrorTerms& terms) {
  GyroTermVector x;
  x.head<3>() = terms.gyroBias;
  for (int col = 0; col < 3; ++col) {
    x.segment<3>(kMatrixTerms + 3 * col) = terms.gyroMatrix.col(col);
    x.segment<3>(kGTerms + 3 * col) = terms.gSensitivity.col(col);
  }
  return x;
}

GyroRotationFit fitGyroRotations(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                                 const std::vector<PoseMotion>& motions, const PoseCompensation& accel,
                                 const SensorSpec& spec, const GyroTermVector* start) {
  const Eigen::Vector3d w_ie = earth::earthRateNav(spec.site.latitude);
  const double vertical = w_ie.z(), horizontal = w_ie.y();
  const double gravity = spec.gravity();
  const int motionRows = 3 * static_cast<int>(motions.size());
  const int biasRows = 3 * static_cast<int>(poses.size());

  const int fitted = fittedGyroTermCount(spec);
  const auto padded = [&](const Eigen::VectorXd& x) {
    PoseCompensation terms = accel;
    terms.gyro.setZero();
    terms.gyro.head(fitted) = x;
    return terms;
  };

  std::vector<PoseGravity> directions(poses.size());
  std::vector<Eigen::Vector3d> poseForce(poses.size());
  std::vector<MotionMisfit> misfits(motions.size());
  const SampleCompensation accelOnly = compensationOf(accel);
  const auto poseDirectionVariance = [&](const HeldPose& p) {
    return std::pow(directionSigma(p, gravity), 2) +
           directionVarianceFromTerms(accelOnly.force(p.meanAccel), accel.accelCovariance, gravity);
  };
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const double T = samples[motions[m].samples.last].t - samples[motions[m].samples.first].t;
    misfits[m].noiseVariance = poseDirectionVariance(poses[motions[m].from]) +
                               poseDirectionVariance(poses[motions[m].from + 1]) +
                               spec.gyro.arw * spec.gyro.arw * T + std::pow(horizontal * T, 2) +
                               std::pow(kRateFloor * T, 2);
    misfits[m].excessForce = motionExcessForce(samples, motions[m].samples, accelOnly, spec, gravity);
  }
  const auto motionSigma = [&](std::size_t m) {
    return std::sqrt(misfits[m].noiseVariance +
                     turnClosureVariance(spec.filter.turnClosure, misfits[m].excessForce, gravity, 1.0));
  };
  // Between integrations, the motions' turns linearized at turnsAt (MotionTurn); empty:
  // each evaluation integrates them.
  std::vector<MotionTurn> turns;
  GyroTermVector turnsAt = GyroTermVector::Zero();
  LeastSquaresProblem problem;
  problem.parameterCount = fitted;
  problem.residualCount = motionRows + biasRows;
  problem.priorSigma = gyroPrior(spec).head(fitted);
  problem.dataDegreesOfFreedom = 2.0 * static_cast<double>(motions.size()) + biasRows;
  problem.evaluate = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(problem.residualCount);
    if (J) J->setZero(problem.residualCount, fitted);
    const PoseCompensation terms = padded(x);
    const GyroTermVector& g = terms.gyro;
    Eigen::Matrix<double, 3, kGyroTermCount> dv;
    for (std::size_t m = 0; m < motions.size(); ++m) {
      const PoseMotion& motion = motions[m];
      const Eigen::Vector3d uA = directions[motion.from].last, uB = directions[motion.from + 1].first;
      const Eigen::Vector3d v = turns.empty()
                                    ? turnThroughMotion(samples, motion.samples, terms, uA, J ? &dv : nullptr)
                                    : turns[m].turnAt(g - turnsAt, uA, J ? &dv : nullptr);
      const double sigma = motionSigma(m);
      // All three differences: |u_B - v| = 2 sin(angle / 2) grows up to 180 deg, where
      // the two across u_B would vanish again; along u_B it is second order.
      const auto row = static_cast<Eigen::Index>(3 * m);
      r.segment<3>(row) = (uB - v) / sigma;
      if (J) J->block(row, 0, 3, fitted) = -dv.leftCols(fitted) / sigma;
    }
    const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() + matrixAt(g, kMatrixTerms);
    const Eigen::Matrix3d G = matrixAt(g, kGTerms);
    for (std::size_t p = 0; p < poses.size(); ++p) {
      const HeldPose& pose = poses[p];
      const Eigen::Vector3d up = directions[p].first;
      const Eigen::Vector3d known = vertical * up;  // the vertical Earth rate in body axes
      const double n = static_cast<double>(pose.samples.size());
      Eigen::Vector3d sigma;
      // At least a tenth of the horizontal Earth rate, which the fit cannot resolve: a pose
      // with less noise (a simulation without any) would otherwise weigh without bound.
      const double floor = kEarthRateShare * horizontal;
      for (int i = 0; i < 3; ++i) sigma(i) = std::sqrt(pose.gyroNoise(i) * pose.gyroNoise(i) / n + floor * floor);
      const auto row = static_cast<Eigen::Index>(motionRows + 3 * p);
      const Eigen::Vector3d& f = poseForce[p];
      r.segment<3>(row) = (pose.meanGyro - g.head<3>() - I_K * known - G * f).cwiseQuotient(sigma);
      if (!J) continue;
      const Eigen::Matrix3d inv = sigma.cwiseInverse().asDiagonal();
      J->block<3, 3>(row, 0) = -inv;
      for (int j = 0; j < 3; ++j) J->block<3, 3>(row, kMatrixTerms + 3 * j) = -known(j) * inv;
      if (fitted > kGTerms)
        for (int j = 0; j < 3; ++j) J->block<3, 3>(row, kGTerms + 3 * j) = -f(j) * inv;
    }
  };

  // Without a start, from the bias of the longest pose: the directions of the first round
  // turn each pose's samples with it, and an uncompensated MEMS bias turns them by degrees.
  const SampleCompensation forces = compensationOf(accel);
  for (std::size_t p = 0; p < poses.size(); ++p) poseForce[p] = forces.force(poses[p].meanAccel);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(fitted);
  const auto longest = std::max_element(poses.begin(), poses.end(), [](const HeldPose& a, const HeldPose& b) {
    return a.samples.size() < b.samples.size();
  });
  if (start)
    x = start->head(fitted);
  else if (longest != poses.end())
    x.head<3>() = longest->meanGyro;
  const GyroTermVector prior = gyroPrior(spec);
  const auto largestStep = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    return (to - from).cwiseQuotient(prior.head(fitted)).cwiseAbs().maxCoeff();
  };
  const auto linearizeTurnsAt = [&](const Eigen::VectorXd& at) {
    const PoseCompensation terms = padded(at);
    turns.resize(motions.size());
    for (std::size_t m = 0; m < motions.size(); ++m)
      turns[m] = integrateMotionTurn(samples, motions[m].samples, terms, true);
    turnsAt = terms.gyro;
  };
  // Gauss-Newton on the turns: integrated with their Jacobian at x, the fit so
  // linearized solved (LM, no integration), and again from its solution until a solve
  // moves no term by kRelinearizedStep of its prior: a few integrations where the LM on
  // the integrated turns takes dozens. Where a step does not lower the cost (the
  // linearization does not hold that far) or the steps do not settle, the LM on the
  // integrated turns from the best point.
  const auto solveFrom = [&](Eigen::VectorXd from) {
    double cost = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best = from;
    for (int step = 0; step < kRelinearizations; ++step) {
      linearizeTurnsAt(from);
      const double at = leastSquaresCost(problem, from);  // the turns' own: at `from` they are exact
      if (!(at <= cost)) break;
      cost = at;
      best = from;
      const Eigen::VectorXd next = solveLeastSquares(problem, from).x;
      const double moved = largestStep(from, next);
      from = next;
      if (moved < kRelinearizedStep) return from;
    }
    turns.clear();
    return solveLeastSquares(problem, best).x;
  };
  for (int round = 0; round < kDirectionRounds; ++round) {
    const PoseCompensation terms = padded(x);
    for (std::size_t p = 0; p < poses.size(); ++p) directions[p] = poseGravity(samples, poses[p], terms);
    const Eigen::VectorXd next = solveFrom(x);
    const double change = largestStep(x, next);
    x = next;
    if (change < 1e-4) break;  // the directions no longer move the fit
  }
  // Everything after at the solution, with its turns integrated there (so exact).
  linearizeTurnsAt(x);
  const LeastSquaresFit fit = leastSquaresAt(problem, x);

  const PoseCompensation solved = padded(x);
  GyroRotationFit out;
  out.bias = solved.gyro.head<3>();
  out.matrix = matrixAt(solved.gyro, kMatrixTerms);
  out.gSensitivity = matrixAt(solved.gyro, kGTerms);
  out.covariance.topLeftCorner(fitted, fitted) = fit.covariance * std::max(1.0, fit.varianceFactor());
  // The horizontal Earth rate is one vector for the whole session, seen in every pose's
  // mean rate: without the heading its part in each bias is unknown, up to
  // Omega cos(L); taken as the spread over a heading at random, half its square.
  out.covariance.diagonal().head<3>().array() += horizontal * horizontal / 2.0;
  out.varianceFactor = fit.varianceFactor();
  out.motions = static_cast<int>(motions.size());
  // Each motion's misfit at the solution, and its leverage tr(J_m P J_m') (whitened).
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  problem.evaluate(x, r, &J);
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const auto row = static_cast<Eigen::Index>(3 * m);
    misfits[m].residual = r.segment<3>(row) * motionSigma(m);
    misfits[m].leverage = (J.middleRows(row, 3) * fit.covariance * J.middleRows(row, 3).transpose()).trace();
  }
  out.misfits = std::move(misfits);
  double sum = 0.0;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const PoseMotion& motion = motions[m];
    const Eigen::Vector3d v = turns[m].turnAt(GyroTermVector::Zero(), directions[motion.from].last);
    sum += std::pow(std::atan2(v.cross(directions[motion.from + 1].first).norm(), v.dot(directions[motion.from + 1].first)), 2);
  }
  out.directionRms = motions.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(motions.size()));
  return out;
}

}  // namespace imucal
