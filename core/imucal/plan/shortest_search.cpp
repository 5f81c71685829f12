// The shortest search (plan_search.h): the fewest turns that reach the target.
//
// Iterative deepening: for n = 1, 2, ... every plan of n turns is tried, depth first in
// the fixed candidate order, until one reaches the target (then n is proved the
// fewest: every shorter plan was tried) or n reaches the beam plan's turns (then the
// beam plan is proved shortest). A partial plan with r turns to go is dropped when the
// bound of gain_bound.h proves that no r turns can bring every term to its target.
// Nodes of the first kCachedDepth turns stay in the tree's cache between depths.
#include <atomic>
#include <chrono>
#include <climits>

#include "imucal/plan/gain_bound.h"
#include "imucal/plan/parallel_for.h"
#include "imucal/plan/plan_search.h"

namespace imucal {

namespace {

using Clock = std::chrono::steady_clock;

/// 6^4 nodes of about 8 kB: a few megabytes.
constexpr std::size_t kCachedDepth = 4;

/// One depth of the iterative deepening.
class DepthSearch {
 public:
  DepthSearch(const PlanTree& tree, const GainBound& bound, Deadline deadline)
      : tree_(tree), bound_(bound), deadline_(deadline) {}

  bool timedOut() const { return timedOut_; }

  /// The first plan of `turns` turns (in candidate order) that reaches the target;
  /// null when none does or the time ran out.
  NodePtr first(const NodePtr& root, int turns) {
    // Subtrees two turns deep run on all cores; the first in order that finds a plan
    // wins, so the result does not depend on the scheduling.
    std::vector<NodePtr> tops{root};
    const int split = std::min(turns, 2);
    for (int level = 0; level < split; ++level) {
      std::vector<NodePtr> next;
      for (const NodePtr& t : tops) {
        if (Clock::now() > deadline_) {  // 36 nodes take a while on a slow machine
          timedOut_ = true;
          return nullptr;
        }
        for (std::size_t c = 0; c < tree_.candidates().size(); ++c) next.push_back(tree_.child(t, c));
      }
      tops = std::move(next);
    }
    std::vector<NodePtr> found(tops.size());
    std::atomic<std::size_t> firstFound{SIZE_MAX};
    parallelFor(tops.size(), tree_.serial(), [&](std::size_t i) {
      if (i > firstFound) return;
      found[i] = search(tops[i], turns - split, [&] { return i > firstFound; });
      if (found[i]) {
        std::size_t seen = firstFound;
        while (i < seen && !firstFound.compare_exchange_weak(seen, i)) {
        }
      }
    });
    return firstFound == SIZE_MAX ? nullptr : found[firstFound];
  }

 private:
  template <typename Cancelled>
  NodePtr search(const NodePtr& node, int turns, const Cancelled& cancelled) {
    if (tree_.reachedTarget(*node)) return node;
    if (turns == 0 || cancelled() || timedOut_) return nullptr;
    if (Clock::now() > deadline_) {
      timedOut_ = true;
      return nullptr;
    }
    const std::vector<bool> worth = bound_.worthTrying(*node, turns);
    const bool cache = static_cast<std::size_t>(node->depth) < kCachedDepth;
    for (std::size_t c = 0; c < worth.size(); ++c)
      if (worth[c])
        if (NodePtr hit = search(tree_.child(node, c, cache), turns - 1, cancelled)) return hit;
    return nullptr;
  }

  const PlanTree& tree_;
  const GainBound& bound_;
  Deadline deadline_;
  std::atomic<bool> timedOut_{false};
};

}  // namespace

Plan shortestPlan(const PlanTree& tree) {
  const Deadline deadline = deadlineOf(tree);
  const Continuation beam = beamSearch(tree, deadline);
  const NodePtr& root = tree.root();
  const bool beamReached = beam.termination == "target";
  const int ceiling = beamReached ? beam.node->depth : tree.spec().plan.maxRotations;
  NodePtr best = beamReached ? beam.node : nullptr;
  int proved = tree.reachedTarget(*root) ? 0 : 1;  // no plan of fewer turns reaches the target
  const GainBound bound(tree);
  DepthSearch search(tree, bound, deadline);
  for (int n = proved; n < ceiling + (beamReached ? 0 : 1) && n > 0; ++n) {
    const NodePtr found = search.first(root, n);
    if (search.timedOut()) break;
    if (found) {
      best = found;
      proved = n;
      break;
    }
    proved = n + 1;
  }
  Plan plan = best ? tree.conclude(best, "target") : tree.conclude(beam.node, beam.termination);
  plan.fewestTurnsProved = proved;
  return plan;
}

}  // namespace imucal
