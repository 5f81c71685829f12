#include "imucal/plan/gain_bound.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace imucal {

GainBound::GainBound(const PlanTree& tree) : tree_(tree), start_(levelAttitude(tree.spec().site.heading)) {
  const TermVector prior = tree.spec().termPriorSigma();
  for (int i = 0; i < kTermCount; ++i)
    if (prior(i) > 0.0) terms_.push_back(i);
  const int m = int(terms_.size());
  prior_.resize(m);
  required_.resize(m);
  for (int k = 0; k < m; ++k) {
    prior_(k) = prior(terms_[std::size_t(k)]);
    required_(k) = std::pow(tree.target().degree()(terms_[std::size_t(k)]), 2);
  }
}

Eigen::MatrixXd GainBound::termsGivenNavigation(const StateMatrix& P) const {
  const int m = int(terms_.size());
  Eigen::MatrixXd Pss(m, m), Pns(kNavStateCount, m);
  for (int a = 0; a < m; ++a) {
    const int i = states::kSensor + terms_[std::size_t(a)];
    Pns.col(a) = P.block<kNavStateCount, 1>(0, i);
    for (int b = 0; b < m; ++b) Pss(a, b) = P(i, states::kSensor + terms_[std::size_t(b)]);
  }
  const Eigen::LLT<NavMatrix> nav(P.topLeftCorner<kNavStateCount, kNavStateCount>());
  Eigen::MatrixXd S = Pss - Pns.transpose() * nav.solve(Pns);
  const Eigen::VectorXd scale = prior_.cwiseInverse();
  return scale.asDiagonal() * S * scale.asDiagonal();
}

const Eigen::MatrixXd& GainBound::information(const Quaternion& attitude, std::size_t candidate) const {
  const Eigen::Matrix3d R = (start_.conjugate() * attitude).toRotationMatrix();
  SegmentKey key{{}, candidate};
  for (int i = 0; i < 9; ++i) key.first[std::size_t(i)] = int(std::lround(R(i / 3, i % 3)));
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = segments_.find(key);
    if (found != segments_.end()) return found->second;
  }
  CovarianceState state;  // n known (0), the terms at their prior
  for (std::size_t a = 0; a < terms_.size(); ++a) {
    const int i = states::kSensor + terms_[a];
    state.P(i, i) = prior_(Eigen::Index(a)) * prior_(Eigen::Index(a));
  }
  const Trajectory t = tree_.turnTrajectory(attitude, tree_.candidates()[candidate]);
  tree_.analysis().propagate(state, t, 0.0, t.duration());
  const Eigen::MatrixXd S = termsGivenNavigation(state.P);
  const Eigen::Index m = S.rows();
  Eigen::MatrixXd J = S.llt().solve(Eigen::MatrixXd::Identity(m, m)) - Eigen::MatrixXd::Identity(m, m);
  J = 0.5 * (J + J.transpose()).eval();
  const std::lock_guard<std::mutex> lock(mutex_);
  return segments_.emplace(key, std::move(J)).first->second;
}

bool GainBound::anyReaches(const Quaternion& attitude, const Eigen::MatrixXd& information, int turns) const {
  if (turns == 0) {
    const Eigen::LLT<Eigen::MatrixXd> llt(information);
    if (llt.info() != Eigen::Success) return true;  // no bound where the numbers fail
    const Eigen::MatrixXd covariance = llt.solve(Eigen::MatrixXd::Identity(information.rows(), information.cols()));
    // Degree o_p = 1 / sqrt(covariance_pp) in prior units: o_p^2 >= r_p^2 for all p.
    for (Eigen::Index p = 0; p < covariance.rows(); ++p)
      if (required_(p) * covariance(p, p) > 1.0) return false;
    return true;
  }
  for (std::size_t c = 0; c < tree_.candidates().size(); ++c)
    if (anyReaches(tree_.after(attitude, c), information + this->information(attitude, c), turns - 1)) return true;
  return false;
}

std::vector<bool> GainBound::worthTrying(const PlanNode& node, int turns) const {
  const std::size_t n = tree_.candidates().size();
  if (turns > kMaxTurns || turns < 1) return std::vector<bool>(n, true);
  const Eigen::MatrixXd S = termsGivenNavigation(node.state.P);
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) return std::vector<bool>(n, true);
  const Eigen::MatrixXd now = llt.solve(Eigen::MatrixXd::Identity(S.rows(), S.cols()));
  std::vector<bool> worth(n);
  for (std::size_t c = 0; c < n; ++c)
    worth[c] = anyReaches(tree_.after(node.attitude, c), now + information(node.attitude, c), turns - 1);
  return worth;
}

}  // namespace imucal
