#include "imucal/coarse/accel_pose_fit.h"

#include <cmath>

#include <Eigen/LU>

#include "imucal/coarse/least_squares.h"
#include "imucal/discrete/six_position.h"

namespace imucal {

namespace {

Eigen::Matrix3d lowerFromVector(const AccelTermVector& x) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 6; ++k) m(kAccelLowerEntries[k][0], kAccelLowerEntries[k][1]) = x(3 + k);
  return m;
}

/// 1-sigma of a pose's mean along each axis: its scatter over sqrt(samples).
Eigen::Vector3d meanSigma(const HeldPose& p) {
  return p.accelNoise / std::sqrt(static_cast<double>(p.samples.size()));
}

/// Scales a covariance by the variance factor where the residuals scatter more than
/// their sigmas say.
AccelTermMatrix scaled(const LeastSquaresFit& fit) {
  return fit.covariance.topLeftCorner<kAccelTermCount, kAccelTermCount>() * std::max(1.0, fit.varianceFactor());
}

}  // namespace

AccelTermVector AccelPoseFit::vector() const {
  AccelTermVector v;
  v.head<3>() = bias;
  for (int k = 0; k < 6; ++k) v(3 + k) = matrix(kAccelLowerEntries[k][0], kAccelLowerEntries[k][1]);
  return v;
}

AccelTermVector accelPrior(const SensorSpec& spec) {
  const TermVector prior = spec.termPriorSigma();
  AccelTermVector v;
  v << prior.segment<3>(3), prior.segment<6>(15);
  return v;
}

AccelTermVector AccelPoseFit::determination(const SensorSpec& spec) const {
  return accelPrior(spec).cwiseQuotient(covariance.diagonal().cwiseSqrt());
}

double gravityNormRms(const std::vector<HeldPose>& poses, const std::vector<std::size_t>& used,
                      const Eigen::Vector3d& bias, const Eigen::Matrix3d& matrix, double gravity) {
  if (used.empty()) return 0.0;
  const Eigen::Matrix3d M = (Eigen::Matrix3d::Identity() + matrix).inverse();
  double sum = 0.0;
  for (const std::size_t p : used) sum += std::pow((M * (poses[p].meanAccel - bias)).norm() - gravity, 2);
  return std::sqrt(sum / static_cast<double>(used.size()));
}

Eigen::VectorXd gravityNormResiduals(const std::vector<HeldPose>& poses, double gravity, const AccelTermVector& x,
                                     Eigen::MatrixXd* J) {
  const Eigen::Vector3d b = x.head<3>();
  const Eigen::Matrix3d M = (Eigen::Matrix3d::Identity() + lowerFromVector(x)).inverse();
  const auto count = static_cast<Eigen::Index>(poses.size());
  Eigen::VectorXd r(count);
  if (J) J->setZero(count, kAccelTermCount);
  for (Eigen::Index p = 0; p < count; ++p) {
    const HeldPose& pose = poses[static_cast<std::size_t>(p)];
    const Eigen::Vector3d c = M * (pose.meanAccel - b);
    const Eigen::Vector3d u = c.normalized();
    // The norm's sigma: the mean's scatter along the direction of gravity (the raw one,
    // so that the sigma does not move with the terms).
    const double sigma = std::max(pose.meanAccel.normalized().cwiseAbs().dot(meanSigma(pose)), 1e-9);
    r(p) = (c.norm() - gravity) / sigma;
    if (!J) continue;
    // d|c| = u' dc; dc/dBa = -M; dc/d dKa(i,j) = -M e_i c_j.
    const Eigen::RowVector3d uM = u.transpose() * M;
    J->block<1, 3>(p, 0) = -uM / sigma;
    for (int k = 0; k < 6; ++k) {
      const int i = kAccelLowerEntries[k][0], j = kAccelLowerEntries[k][1];
      (*J)(p, 3 + k) = -uM(i) * c(j) / sigma;
    }
  }
  return r;
}

AccelPoseFit fitGravityNorm(const std::vector<HeldPose>& poses, double gravity, const SensorSpec& spec) {
  LeastSquaresProblem problem;
  problem.parameterCount = kAccelTermCount;
  problem.residualCount = static_cast<int>(poses.size());
  problem.priorSigma = accelPrior(spec);
  problem.evaluate = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r = gravityNormResiduals(poses, gravity, x, J);
  };
  const LeastSquaresFit fit = solveLeastSquares(problem, Eigen::VectorXd::Zero(kAccelTermCount));
  AccelPoseFit out;
  out.bias = fit.x.head<3>();
  out.matrix = lowerFromVector(fit.x);
  out.covariance = scaled(fit);
  out.varianceFactor = fit.varianceFactor();
  for (std::size_t p = 0; p < poses.size(); ++p) out.poses.push_back(p);
  out.normRms = gravityNormRms(poses, out.poses, out.bias, out.matrix, gravity);
  return out;
}

std::vector<std::optional<SignedAxis>> poseFaces(const std::vector<HeldPose>& poses, double maxTilt) {
  std::vector<std::optional<SignedAxis>> faces;
  for (const HeldPose& p : poses) {
    const SignedAxis down = downAxisFromSpecificForce(p.meanAccel);
    const double tilt = std::acos(std::min(1.0, p.meanAccel.normalized().dot(-down.vector())));
    faces.push_back(tilt <= maxTilt ? std::optional<SignedAxis>(down) : std::nullopt);
  }
  return faces;
}

std::vector<std::string> missingFaces(const std::vector<std::optional<SignedAxis>>& faces) {
  std::array<bool, kPoseCount> seen{};
  for (const auto& f : faces)
    if (f) seen[static_cast<std::size_t>(poseIndex(*f))] = true;
  std::vector<std::string> missing;
  for (int i = 0; i < kPoseCount; ++i)
    if (!seen[static_cast<std::size_t>(i)]) missing.push_back(poseName(i));
  return missing;
}

AccelPoseFit fitFaceVectors(const std::vector<HeldPose>& poses, const std::vector<std::optional<SignedAxis>>& faces,
                            double gravity) {
  // Unknowns: Ba (3), then S column-major (9). Linear: one Gauss-Newton step solves it;
  // the least-squares machinery gives the normal matrix and the variance factor.
  std::vector<std::size_t> used;
  for (std::size_t p = 0; p < poses.size(); ++p)
    if (faces[p]) used.push_back(p);
  LeastSquaresProblem problem;
  problem.parameterCount = 12;
  problem.residualCount = static_cast<int>(3 * used.size());
  problem.evaluate = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* J) {
    r.resize(problem.residualCount);
    if (J) J->setZero(problem.residualCount, 12);
    for (std::size_t n = 0; n < used.size(); ++n) {
      const HeldPose& pose = poses[used[n]];
      const Eigen::Vector3d up = -faces[used[n]]->vector();  // +/- e_k
      const int k = faces[used[n]]->axis;
      const double s = up(k);
      const Eigen::Vector3d sigma = meanSigma(pose).cwiseMax(1e-9);
      const Eigen::Vector3d predicted = x.head<3>() + gravity * s * x.segment<3>(3 + 3 * k);
      r.segment<3>(static_cast<Eigen::Index>(3 * n)) =
          (pose.meanAccel - gravity * up - predicted).cwiseQuotient(sigma);
      if (!J) continue;
      const auto row = static_cast<Eigen::Index>(3 * n);
      const Eigen::Matrix3d inverse = sigma.cwiseInverse().asDiagonal();
      J->block<3, 3>(row, 0) = -inverse;
      J->block<3, 3>(row, 3 + 3 * k) = -(gravity * s) * inverse;
    }
  };
  const LeastSquaresFit fit = solveLeastSquares(problem, Eigen::VectorXd::Zero(12));
  Eigen::Matrix3d S;
  for (int col = 0; col < 3; ++col) S.col(col) = fit.x.segment<3>(3 + 3 * col);

  // dKa = L - I of I + S = L Q; its covariance through the Jacobian of that map, by
  // central differences (the map is smooth and cheap).
  const auto lowerTerms = [](const Eigen::VectorXd& x) {
    Eigen::Matrix3d full = Eigen::Matrix3d::Identity();
    for (int col = 0; col < 3; ++col) full.col(col) += x.segment<3>(3 + 3 * col);
    const Eigen::Matrix3d L = lowerTriangularForm(full).lower - Eigen::Matrix3d::Identity();
    AccelTermVector v;
    v.head<3>() = x.head<3>();
    for (int k = 0; k < 6; ++k) v(3 + k) = L(kAccelLowerEntries[k][0], kAccelLowerEntries[k][1]);
    return v;
  };
  Eigen::Matrix<double, kAccelTermCount, 12> D;
  for (int i = 0; i < 12; ++i) {
    const double h = 1e-7;
    Eigen::VectorXd up = fit.x, down = fit.x;
    up(i) += h;
    down(i) -= h;
    D.col(i) = (lowerTerms(up) - lowerTerms(down)) / (2.0 * h);
  }
  AccelPoseFit out;
  const AccelTermVector terms = lowerTerms(fit.x);
  out.bias = terms.head<3>();
  out.matrix = lowerFromVector(terms);
  out.covariance = D * fit.covariance * D.transpose() * std::max(1.0, fit.varianceFactor());
  out.varianceFactor = fit.varianceFactor();
  out.poses = used;
  out.normRms = gravityNormRms(poses, used, out.bias, out.matrix, gravity);
  const Eigen::Matrix3d inverse = (Eigen::Matrix3d::Identity() + S).inverse();
  for (const std::size_t p : used) {
    const Eigen::Vector3d up = -faces[p]->vector();
    const Eigen::Vector3d f = (inverse * (poses[p].meanAccel - out.bias)).normalized();
    out.maxFaceTilt = std::max(out.maxFaceTilt, std::acos(std::min(1.0, f.dot(up))));
  }
  return out;
}

}  // namespace imucal
