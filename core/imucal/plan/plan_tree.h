#pragma once
// The tree the planner's searches walk (DESIGN.md section 6): a node is a partial plan,
// the turns from the start attitude with the covariance they leave; its children are
// the candidate turns, in the fixed order +x, -x, +y, -y, +z, -z (then the half turns),
// so that ties go to the first and plans are reproducible.
//
// Memory: a node holds its own turn and a link to its parent's turns, not a copy of
// the path, so a plan of n turns is n links (kLinkBytes each) however many nodes share
// them; a node's covariance (kNodeBytes) lives only as long as the node. The covariance
// of a node depends only on its path, so nodes are cached by (parent, candidate): a
// search that comes back to a prefix (beam search's look-ahead and greedy continuations,
// iterative deepening's shallower levels) takes it from the cache. The cache holds at
// most kMaxCachedNodes; beyond that, nodes are computed again when asked for (the same
// numbers, more time). So the planner holds at most kMaxCachedNodes * kNodeBytes (51 MB)
// of cache, the few nodes each search works on, and the links of the plans they lead to
// (README, "Limits"). The tree is safe to use from several threads.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "imucal/plan/path_planner.h"
#include "imucal/plan/plan_target.h"

namespace imucal {

/// One turn of a partial plan and the turns before it: a chain, last turn first.
struct StepLink {
  std::shared_ptr<const StepLink> previous;  ///< null at the first turn
  PlannedStep step;
  int count = 1;  ///< turns up to and including this one
};

struct PlanNode {
  std::shared_ptr<const StepLink> last;  ///< the turns so far, last first; null for none
  int depth = 0;                         ///< turns chosen from the root (the root's made steps not counted)
  CovarianceState state;
  Quaternion attitude = Quaternion::Identity();
  double time = 0.0;   ///< s since the start of the session
  double score = 0.0;  ///< sum of the step weights so far
  TermVector observability = TermVector::Ones();

  /// Turns so far, the made steps of a re-planning start included.
  int turns() const { return last ? last->count : 0; }
  /// The turns so far, first to last.
  std::vector<PlannedStep> steps() const;
};
using NodePtr = std::shared_ptr<const PlanNode>;

class PlanTree {
 public:
  /// The cache's size: 4,096 nodes of kNodeBytes.
  static constexpr std::size_t kMaxCachedNodes = 4096;
  /// The memory of a node (its covariance, most of it) and of a link of a path.
  static constexpr std::size_t kNodeBytes = sizeof(PlanNode);
  static constexpr std::size_t kLinkBytes = sizeof(StepLink);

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

  /// The initial still period, or the start given (the same node at every call).
  const NodePtr& root() const { return root_; }
  /// The node after candidate `candidate` from `from`, weighed by the increase of the
  /// capped progress (per second when asked); cached when `cache` and there is room.
  NodePtr child(const NodePtr& from, std::size_t candidate, bool cache = true) const;
  /// Every child of `from`, in candidate order, on all cores unless `serial`; cached
  /// when `cache`.
  std::vector<NodePtr> children(const NodePtr& from, bool serial = false, bool cache = true) const;
  /// Drops the cached nodes that are not one of `kept` or below one.
  void keepOnly(const std::vector<NodePtr>& kept) const;
  /// Nodes in the cache now.
  std::size_t cachedNodes() const;

  bool reachedTarget(const PlanNode& node) const { return target_.met(node.observability); }
  /// Whether the plan can take no more turns (plan.max_rotations).
  bool atMaxTurns(const PlanNode& node) const { return node.turns() >= spec_.plan.maxRotations; }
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
  NodePtr root_;

  /// A child by its parent's turns (the parent's last link; null for the root, the one
  /// node without turns of its own) and its candidate. The link outlives the entry: the
  /// child's own link holds it.
  struct ChildKey {
    const StepLink* parent;
    std::size_t candidate;
    bool operator==(const ChildKey& o) const { return parent == o.parent && candidate == o.candidate; }
  };
  struct ChildKeyHash {
    std::size_t operator()(const ChildKey& k) const {
      return std::hash<const void*>()(k.parent) * 31u + k.candidate;
    }
  };
  NodePtr makeRoot() const;
  /// The key of `from`'s child `candidate`.
  ChildKey keyOf(const PlanNode& from, std::size_t candidate) const;

  mutable std::mutex mutex_;
  mutable std::unordered_map<ChildKey, NodePtr, ChildKeyHash> cache_;
};

}  // namespace imucal
