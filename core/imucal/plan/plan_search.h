#pragma once
// The planner's searches over the plan tree (plan_tree.h, DESIGN.md section 6).
//
// Finished plans are ranked by their total time to the target (face-cover turns and the
// final still included), then by the weakest term's share of its target (the larger,
// the better).

#include <chrono>
#include <string>

#include "imucal/plan/plan_tree.h"

namespace imucal {

/// A best weight at or below this (in shares of the target) gains nothing.
inline constexpr double kStagnation = 1e-7;

/// Where a greedy continuation ended, and why ("target", "max_rotations",
/// "stagnation" when no candidate gains anything any more, "cutoff", "time_limit").
struct Continuation {
  NodePtr node;
  std::string termination;
};

using Deadline = std::chrono::steady_clock::time_point;

/// The end of the tree's time limit (PlanOptions::timeLimit) from now.
Deadline deadlineOf(const PlanTree& tree);

/// The paper's greedy search from `from`: the candidate of the largest weight, turn
/// after turn. Stops early once a plan through the next turn would end after `cutoff` s
/// (termination "cutoff"), or at `deadline` ("time_limit"). `serial`: this thread only
/// (for callers that already run on all cores); `cache`: keep the nodes in the tree's
/// cache.
Continuation greedyContinuation(const PlanTree& tree, NodePtr from, bool serial, double cutoff,
                                Deadline deadline = Deadline::max(), bool cache = true);

/// The greedy plan; at the tree's time limit the plan so far ("time_limit").
Plan greedyPlan(const PlanTree& tree);

/// Beam search, width k and look-ahead d (the tree's options): each round the children
/// of the kept partial plans are ranked by the best score d - 1 turns further, the k
/// best are kept, and the greedy continuation of each kept plan is a finished plan
/// among the others. The root's continuation is the greedy plan, so the result is
/// never longer; k = d = 1 gives exactly the greedy plan. At `deadline` the search
/// stops with the best plan so far (the greedy plan at least, as far as greedy got by
/// then; where none reaches the target, the partial plan of the highest score); a plan
/// found that way depends on the machine's speed.
Plan beamPlan(const PlanTree& tree);
/// The same, before the face-cover turns and the final still.
Continuation beamSearch(const PlanTree& tree, Deadline deadline);

/// The fewest turns (shortest_search.cpp): iterative deepening up to the beam plan
/// (the tree's k and d), each depth searched whole except where the bound
/// (gain_bound.h) proves that the remaining turns cannot reach the target; within the
/// tree's time limit. Plan::fewestTurnsProved says what it proved.
Plan shortestPlan(const PlanTree& tree);

}  // namespace imucal
