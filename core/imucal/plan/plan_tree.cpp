#include "imucal/plan/plan_tree.h"

#include <algorithm>
#include <array>
#include <limits>

#include "imucal/coarse/multi_position.h"
#include "imucal/discrete/six_position.h"
#include "imucal/model/units.h"
#include "imucal/plan/parallel_for.h"

namespace imucal {

namespace {

std::vector<Turn> candidateTurns(const SensorSpec& spec, const PlanOptions& options) {
  std::vector<Turn> turns;
  std::vector<double> angles{spec.plan.rotationAngle};
  if (options.halfTurns) angles.push_back(units::kPi);
  for (double angle : angles)
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {1, -1}) turns.push_back({SignedAxis{axis, sign}, angle, spec.plan.rotationRate, spec.plan.dwell});
  return turns;
}

}  // namespace

std::vector<PlannedStep> PlanNode::steps() const {
  std::vector<PlannedStep> steps(static_cast<std::size_t>(turns()));
  std::size_t i = steps.size();
  for (const StepLink* link = last.get(); link; link = link->previous.get()) steps[--i] = link->step;
  return steps;
}

PlanTree::PlanTree(const SensorSpec& spec, const PlanOptions& options, std::optional<PlanStart> start)
    : spec_(spec),
      options_(options),
      start_(std::move(start)),
      target_(spec),
      analysis_(spec, options.reference ? 0.0 : options.step, options.reference),
      candidates_(candidateTurns(spec, options)) {
  shortestTurn_ = std::numeric_limits<double>::infinity();
  for (const Turn& t : candidates_) shortestTurn_ = std::min(shortestTurn_, stepTime(t));
  root_ = makeRoot();
}

Quaternion PlanTree::after(const Quaternion& attitude, std::size_t candidate) const {
  const Turn& t = candidates_[candidate];
  return attitudeAfterTurn(attitude, t.axis, t.angle);
}

Trajectory PlanTree::turnTrajectory(const Quaternion& attitude, const Turn& turn) const {
  Trajectory t(siteOf(spec_), attitude);
  t.addTurn(turn.axis.vector(), turn.angle, turn.duration(), nominalTurnProfile(turn.duration()));
  t.addStill(turn.dwell + options_.settle);
  return t;
}

NodePtr PlanTree::makeRoot() const {
  if (start_) {
    auto n = std::make_shared<PlanNode>();
    n->state = start_->state;
    n->attitude = start_->attitude;
    n->time = start_->time;
    for (const PlannedStep& made : start_->steps) {
      auto link = std::make_shared<StepLink>();
      link->previous = n->last;
      link->step = made;
      link->count = n->turns() + 1;
      n->last = std::move(link);
    }
    if (start_->stillLeft > 0.0) {
      Trajectory still(siteOf(spec_), start_->attitude);
      still.addStill(start_->stillLeft);
      analysis_.propagate(n->state, still, 0.0, still.duration(), true);
      n->time += still.duration();
    }
    n->observability = analysis_.observability(n->state);
    return n;
  }
  Trajectory still(siteOf(spec_), levelAttitude(spec_.site.heading));
  still.addStill(spec_.plan.initialStill);
  auto n = std::make_shared<PlanNode>();
  n->state = analysis_.start(still, spec_.plan.initialStill);
  analysis_.propagate(n->state, still, 0.0, still.duration(), true);  // the first turn follows
  n->attitude = still.endAttitude();
  n->time = still.duration();
  n->observability = analysis_.observability(n->state);
  return n;
}

PlanTree::ChildKey PlanTree::keyOf(const PlanNode& from, std::size_t candidate) const {
  return {from.last.get(), candidate};
}

NodePtr PlanTree::child(const NodePtr& from, std::size_t candidate, bool cache) const {
  const ChildKey key = keyOf(*from, candidate);
  if (cache) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = cache_.find(key);
    if (found != cache_.end()) return found->second;
  }
  // Computed outside the lock; two threads that meet here compute the same node.
  const Turn& turn = candidates_[candidate];
  const Trajectory t = turnTrajectory(from->attitude, turn);
  auto n = std::make_shared<PlanNode>();
  n->state = from->state;
  n->depth = from->depth + 1;
  analysis_.propagate(n->state, t, 0.0, t.duration(), true);  // another turn follows, or the final still (README)
  n->attitude = t.endAttitude();
  n->observability = analysis_.observability(n->state);
  double weight = target_.progress(n->observability) - target_.progress(from->observability);
  if (options_.perSecond) weight /= t.duration();
  n->score = from->score + weight;
  auto link = std::make_shared<StepLink>();
  link->previous = from->last;
  link->step = {turn, from->time, downAxis(n->attitude), n->observability, start_.has_value()};
  link->count = from->turns() + 1;
  n->last = std::move(link);
  n->time = from->time + t.duration();
  if (!cache) return n;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (cache_.size() >= kMaxCachedNodes) {
    const auto found = cache_.find(key);
    return found != cache_.end() ? found->second : n;
  }
  return cache_.emplace(key, n).first->second;
}

std::vector<NodePtr> PlanTree::children(const NodePtr& from, bool serial, bool cache) const {
  std::vector<NodePtr> kids(candidates_.size());
  parallelFor(kids.size(), serial || this->serial(), [&](std::size_t i) { kids[i] = child(from, i, cache); });
  return kids;
}

void PlanTree::keepOnly(const std::vector<NodePtr>& kept) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  // A node is kept when it is one of `kept` or its parent is kept: decided parents
  // first, in the order of their turns.
  std::vector<std::pair<int, ChildKey>> entries;
  entries.reserve(cache_.size());
  for (const auto& [key, node] : cache_) entries.push_back({node->turns(), key});
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::unordered_map<const StepLink*, bool> keptLinks;
  for (const NodePtr& k : kept) keptLinks[k->last.get()] = true;
  for (const auto& [turns, key] : entries) {
    const auto entry = cache_.find(key);
    const StepLink* link = entry->second->last.get();
    if (keptLinks.count(link) > 0 || keptLinks.count(key.parent) > 0)
      keptLinks[link] = true;
    else
      cache_.erase(entry);
  }
}

std::size_t PlanTree::cachedNodes() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return cache_.size();
}

std::vector<std::size_t> PlanTree::faceCover(const PlanNode& node) const {
  std::vector<std::size_t> cover;
  if (!coarseStageNeeded(spec_)) return cover;
  std::array<bool, kPoseCount> seen{};
  const auto mark = [&](const SignedAxis& down) { seen[static_cast<std::size_t>(poseIndex(down))] = true; };
  mark(downAxis(levelAttitude(spec_.site.heading)));
  for (const StepLink* link = node.last.get(); link; link = link->previous.get()) mark(link->step.downAfter);
  const auto missing = [&](const Quaternion& q) { return !seen[static_cast<std::size_t>(poseIndex(downAxis(q)))]; };
  Quaternion q = node.attitude;
  for (;;) {
    std::vector<std::size_t> route;
    for (std::size_t a = 0; a < candidates_.size() && route.empty(); ++a)  // one turn, in the fixed order
      if (missing(after(q, a))) route = {a};
    for (std::size_t a = 0; a < candidates_.size() && route.empty(); ++a)  // else two (any face is two 90 deg turns away)
      for (std::size_t b = 0; b < candidates_.size() && route.empty(); ++b)
        if (missing(after(after(q, a), b))) route = {a, b};
    if (route.empty()) return cover;
    for (std::size_t c : route) {
      q = after(q, c);
      mark(downAxis(q));
      cover.push_back(c);
    }
  }
}

double PlanTree::finishTime(const PlanNode& node) const {
  double t = node.time + spec_.plan.finalStill;
  for (std::size_t c : faceCover(node)) t += stepTime(candidates_[c]);
  return t;
}

Plan PlanTree::conclude(const NodePtr& node, const std::string& termination) const {
  NodePtr last = node;
  for (std::size_t c : faceCover(*node)) last = child(last, c, false);
  Trajectory still(siteOf(spec_), last->attitude);
  still.addStill(spec_.plan.finalStill);
  CovarianceState state = last->state;
  analysis_.propagate(state, still, 0.0, still.duration());
  Plan plan;
  plan.steps = last->steps();
  plan.totalTime = last->time + still.duration();
  plan.termination = termination;
  plan.termCount = spec_.termCount();
  plan.finalObservability = analysis_.observability(state);
  plan.finalSigma = CovarianceAnalysis::sigma(state);
  plan.targetSigma = target_.sigma();
  plan.sequence.name = "planned";
  plan.sequence.initialStill = spec_.plan.initialStill;
  plan.sequence.finalStill = spec_.plan.finalStill;
  for (const PlannedStep& s : plan.steps) plan.sequence.turns.push_back(s.turn);
  return plan;
}

}  // namespace imucal
