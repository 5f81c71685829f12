#pragma once
// An upper bound on what the remaining turns of a plan can still give, for the
// shortest search (plan_search.h, DESIGN.md section 6).
//
// Information adds. Let n be the navigation error (attitude, velocity, position) and
// theta the sensor terms. Given n at the start of a turn, what the turn's measurements
// and its end state n' tell about theta depends only on the turn and on the attitude
// it starts from:
//     J(attitude, turn) = information(theta | n, the turn's data, n').
// An oracle that told n at every turn boundary could only add information, so after
// turns 1..r from a node with covariance P,
//     I(theta) <= I_c + J_1 + ... + J_r,   I_c = (P_tt - P_tn P_nn^-1 P_nt)^-1
// (I_c: what the data so far tell about theta once n is known now), and therefore
// sigma_p^2 >= [(I_c + sum J_k)^-1]_pp for every term p. J comes from the covariance
// analysis itself: propagate P = diag(0, P0) over the turn, then J = S'^-1 - P0^-1 with
// S' the terms' covariance given n' (the same Schur complement). All of it is in units
// of the prior sigma, over the terms that have a prior.

#include <array>
#include <cstddef>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "imucal/plan/plan_tree.h"

namespace imucal {

class GainBound {
 public:
  /// Sequences longer than this are not bounded (6^r of them): worthTrying is then true.
  static constexpr int kMaxTurns = 5;

  explicit GainBound(const PlanTree& tree);

  /// For each candidate, in the tree's order, whether a sequence of `turns` more turns
  /// from `node` that starts with it may bring every term to its target; false where
  /// the bound above proves that none can.
  std::vector<bool> worthTrying(const PlanNode& node, int turns) const;

 private:
  /// The body rotation since the start, rounded (a cube orientation), and a candidate.
  using SegmentKey = std::pair<std::array<int, 9>, std::size_t>;

  const Eigen::MatrixXd& information(const Quaternion& attitude, std::size_t candidate) const;
  /// The covariance of the terms given the navigation error, in prior units.
  Eigen::MatrixXd termsGivenNavigation(const StateMatrix& P) const;
  bool anyReaches(const Quaternion& attitude, const Eigen::MatrixXd& information, int turns) const;

  const PlanTree& tree_;
  std::vector<int> terms_;       ///< the terms with a prior, in state order
  Eigen::VectorXd prior_;        ///< their prior sigma
  Eigen::VectorXd required_;     ///< their required degree squared (0: none)
  Quaternion start_;
  mutable std::mutex mutex_;
  mutable std::map<SegmentKey, Eigen::MatrixXd> segments_;
};

}  // namespace imucal
