#pragma once
// The tree the planner's searches walk (DESIGN.md section 6): a node is a partial plan,
// the turns from the start attitude with the covariance they leave; its children are
// the candidate turns, in the fixed order +x, -x, +y, -y, +z, -z (then the half turns),
// so that ties go to the first and plans are reproducible.
//
// The covariance of a node depends only on its path, so nodes are cached by path: a
// search that comes back to a prefix (beam search's look-ahead and greedy continuations,
// iterative deepening's shallower levels) takes it from the cache. The tree is safe to
// use from several threads.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "imucal/plan/path_planner.h"
#include "imucal/plan/plan_target.h"

namespace imucal {

struct PlanNode {
  std::vector<std::uint8_t> path;  ///< candidate indices from the root
  CovarianceState state;
  Quaternion attitude = Quaternion::Identity();
  double time = 0.0;   ///< s since the start of the session
  double score = 0.0;  ///< sum of the step weights so far
  TermVector observability = TermVector::Ones();
  std::vector<PlannedStep> steps;
};
using NodePtr = std::shared_ptr<const PlanNode>;

class PlanTree {
 public:
  /// `start`: a plan made during a session (planPathFrom); the session's start if none.
  PlanTree(const SensorSpec& spec, const PlanOptions& options, std::optional<PlanStart> start = std::nullopt);

  const SensorSpec& spec() const { return spec_; }
  const PlanOptions& options() const { return options_; }
  /// Whether the searches keep to one thread (PlanOptions::serial, or the reference).
  bool serial() const { return options_.serial || options_.reference; }
  const PlanTarget& target() const { return target_; }
  const CovarianceAnalysis& analysis() const { return analysis_; }
  const std::vector<Turn>& candidates() const { return candidates_; }
  /// The shortest candidate turn with its dwell and the options' settle (s).
  double shortestTurn() const { return shortestTurn_; }
  /// How long a step of `turn` takes: the turn, its dwell and the options' settle (s).
  double stepTime(const Turn& turn) const { return turn.duration() + turn.dwell + options_.settle; }

  /// The attitude after candidate `candidate` from `attitude`.
  Quaternion after(const Quaternion& attitude, std::size_t candidate) const;
  /// The motion of one candidate turn and its dwell (and the options' settle) from
  /// `attitude`, starting at t = 0.
  Trajectory turnTrajectory(const Quaternion& attitude, const Turn& turn) const;

  /// The initial still period, or the start given.
  NodePtr root() const;
  /// The node after candidate `candidate` from `from`, weighed by the increase of the
  /// capped progress (per second when asked); cached when `cache`.
  NodePtr child(const NodePtr& from, std::size_t candidate, bool cache = true) const;
  /// Every child of `from`, in candidate order, on all cores unless `serial`.
  std::vector<NodePtr> children(const NodePtr& from, bool serial = false) const;
  /// Drops the cached nodes whose path does not start with one of `kept`'s.
  void keepOnly(const std::vector<NodePtr>& kept) const;

  bool reachedTarget(const PlanNode& node) const { return target_.met(node.observability); }
  /// The turns after `node` that put every face down (none unless the spec's coarse
  /// stage needs them): the fewest to the nearest missing face, repeated.
  std::vector<std::size_t> faceCover(const PlanNode& node) const;
  /// The plan's total time if it ended at `node`: its time, the face-cover turns, the
  /// final still.
  double finishTime(const PlanNode& node) const;
  /// The plan that ends at `node`: the face-cover turns, then the final still.
  Plan conclude(const NodePtr& node, const std::string& termination) const;

 private:
  SensorSpec spec_;
  PlanOptions options_;
  std::optional<PlanStart> start_;
  PlanTarget target_;
  CovarianceAnalysis analysis_;
  std::vector<Turn> candidates_;
  double shortestTurn_ = 0.0;
  mutable std::mutex mutex_;
  mutable std::map<std::vector<std::uint8_t>, NodePtr> cache_;
};

}  // namespace imucal
