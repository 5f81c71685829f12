// Beam search that cannot lose to greedy (plan_search.h).
#include <algorithm>
#include <limits>

#include "imucal/plan/parallel_for.h"
#include "imucal/plan/plan_search.h"

namespace imucal {

namespace {

/// The best finished plan so far: by total time, then by the weakest share.
class BestPlan {
 public:
  explicit BestPlan(const PlanTree& tree) : tree_(tree) {}

  void offer(const NodePtr& node) {
    if (!tree_.reachedTarget(*node)) return;
    const double time = tree_.finishTime(*node);
    const double share = tree_.target().weakestShare(node->observability);
    const double slack = 1e-9;  // times are sums of the same durations
    if (node_ && (time > time_ + slack || (time > time_ - slack && share <= share_))) return;
    node_ = node;
    time_ = time;
    share_ = share;
  }

  const NodePtr& node() const { return node_; }
  /// Its total time; infinite while there is none.
  double time() const { return node_ ? time_ : std::numeric_limits<double>::infinity(); }

 private:
  const PlanTree& tree_;
  NodePtr node_;
  double time_ = 0.0;
  double share_ = 0.0;
};

/// The best score reachable from `node` in `depth` more turns (its own at 0).
double lookahead(const PlanTree& tree, const NodePtr& node, int depth) {
  if (depth <= 0 || tree.reachedTarget(*node)) return node->score;
  double best = -std::numeric_limits<double>::infinity();
  for (const NodePtr& c : tree.children(node, true)) best = std::max(best, lookahead(tree, c, depth - 1));
  return best;
}

}  // namespace

Continuation beamSearch(const PlanTree& tree, Deadline deadline) {
  const PlanOptions& options = tree.options();
  const std::size_t width = std::size_t(std::max(1, options.beamWidth));
  const int depth = std::max(1, options.lookahead);
  const bool serial = tree.serial();
  const std::size_t n = tree.candidates().size();
  const double finalStill = tree.spec().plan.finalStill;
  BestPlan best(tree);
  std::vector<NodePtr> beam{tree.root()};
  std::string termination = "max_rotations";

  const auto late = [&] { return std::chrono::steady_clock::now() > deadline; };
  // The greedy continuations of the kept plans, offered in beam order; the first, the
  // root's, is the greedy plan (to the deadline, as greedy itself stops there).
  const auto offerContinuations = [&]() {
    std::vector<NodePtr> ends(beam.size());
    const double cutoff = best.time();  // the same for every continuation of the round
    parallelFor(beam.size(), serial, [&](std::size_t i) {
      ends[i] = greedyContinuation(tree, beam[i], serial || beam.size() > 1, cutoff, deadline).node;
    });
    for (const NodePtr& e : ends) best.offer(e);
    return ends.empty() ? nullptr : ends.front();
  };
  best.offer(beam.front());
  // Where no plan reaches the target, the greedy plan's end is the one to beat.
  NodePtr greedyEnd = best.node() ? best.node() : offerContinuations();

  for (int r = 0; r < tree.spec().plan.maxRotations && !beam.empty() && !late(); ++r) {
    // Every child of every kept plan, ranked by its best continuation d - 1 deeper.
    struct Ranked {
      double rank;
      NodePtr node;
    };
    std::vector<Ranked> kids(beam.size() * n);
    parallelFor(kids.size(), serial, [&](std::size_t i) {
      const NodePtr kid = tree.child(beam[i / n], i % n);
      kids[i] = {late() ? kid->score : lookahead(tree, kid, depth - 1), kid};
    });
    // Stable: equal ranks keep the fixed candidate order, so plans are reproducible.
    std::stable_sort(kids.begin(), kids.end(), [](const Ranked& a, const Ranked& b) { return a.rank > b.rank; });
    if (!best.node() && kids.front().node->score - beam.front()->score <= kStagnation) {
      termination = "stagnation";
      break;
    }
    // The k best: a finished one is offered, a partial one kept unless it cannot win
    // (it needs another turn and the final still).
    beam.clear();
    for (std::size_t i = 0; i < std::min(width, kids.size()); ++i) {
      const NodePtr& k = kids[i].node;
      if (tree.reachedTarget(*k))
        best.offer(k);
      else if (k->time + tree.shortestTurn() + finalStill <= best.time())
        beam.push_back(k);
    }
    offerContinuations();
    tree.keepOnly(beam);
  }
  if (best.node()) return {best.node(), "target"};
  if (late() && termination != "stagnation") termination = "time_limit";
  const NodePtr& partial = !beam.empty() && beam.front()->score > greedyEnd->score ? beam.front() : greedyEnd;
  return {partial, termination};
}

Plan beamPlan(const PlanTree& tree) {
  const Continuation c = beamSearch(tree, deadlineOf(tree));
  return tree.conclude(c.node, c.termination);
}

}  // namespace imucal
