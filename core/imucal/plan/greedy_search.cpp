// The greedy search and its continuation (plan_search.h).
#include "imucal/plan/plan_search.h"

#include <limits>

namespace imucal {

Deadline deadlineOf(const PlanTree& tree) {
  const std::chrono::duration<double> limit(tree.options().timeLimit);
  return std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit);
}

Continuation greedyContinuation(const PlanTree& tree, NodePtr from, bool serial, double cutoff, Deadline deadline,
                                bool cache) {
  for (;;) {
    if (tree.reachedTarget(*from)) return {from, "target"};
    if (tree.atMaxTurns(*from)) return {from, "max_rotations"};
    if (from->time + tree.shortestTurn() + tree.spec().plan.finalStill > cutoff) return {from, "cutoff"};
    if (std::chrono::steady_clock::now() > deadline) return {from, "time_limit"};
    const std::vector<NodePtr> kids = tree.children(from, serial, cache);
    NodePtr best = kids.front();
    for (const NodePtr& k : kids)  // the first of equal weights
      if (k->score > best->score) best = k;
    if (best->score - from->score <= kStagnation) return {from, "stagnation"};
    from = best;
  }
}

Plan greedyPlan(const PlanTree& tree) {
  // Nothing comes back to a node: none is cached, and only the path so far is held.
  const Continuation c = greedyContinuation(tree, tree.root(), false, std::numeric_limits<double>::infinity(),
                                            deadlineOf(tree), false);
  return tree.conclude(c.node, c.termination);
}

}  // namespace imucal
