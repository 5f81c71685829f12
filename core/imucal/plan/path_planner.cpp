#include "imucal/plan/path_planner.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <limits>
#include <thread>

#include "imucal/plan/coarse_coverage.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/discrete/six_position.h"
#include "imucal/model/units.h"

namespace imucal {

namespace {

/// A partial plan: where the unit is, its covariance, and how it got there.
struct Node {
  CovarianceState state;
  Quaternion attitude = Quaternion::Identity();
  double time = 0.0;        ///< s since the start of the session
  double score = 0.0;       ///< sum of the step weights so far
  TermVector observability = TermVector::Ones();
  std::vector<PlannedStep> steps;
};

/// Calls f(0) .. f(n - 1) on all cores; each index exactly once, results by index, so
/// the outcome does not depend on the scheduling (candidates are independent).
template <typename F>
void parallelFor(std::size_t n, bool serial, F&& f) {
  const std::size_t cores = serial ? 1 : std::thread::hardware_concurrency();
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(cores, n));
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) f(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
}

std::vector<Turn> candidates(const SensorSpec& spec, const PlanOptions& options) {
  std::vector<Turn> turns;
  std::vector<double> angles{spec.plan.rotationAngle};
  if (options.halfTurns) angles.push_back(units::kPi);
  for (double angle : angles)
    for (int axis = 0; axis < 3; ++axis)
      for (int sign : {1, -1}) turns.push_back({SignedAxis{axis, sign}, angle, spec.plan.rotationRate, spec.plan.dwell});
  return turns;
}

class Planner {
 public:
  Planner(const SensorSpec& spec, const PlanOptions& options)
      : spec_(spec),
        options_(options),
        analysis_(spec, options.reference ? 0.0 : options.step, options.reference),
        candidates_(candidates(spec, options)) {}

  Node root() const {
    Trajectory still(siteOf(spec_), levelAttitude(spec_.site.heading));
    still.addStill(spec_.plan.initialStill);
    Node n;
    n.state = analysis_.start(still, spec_.plan.initialStill);
    analysis_.propagate(n.state, still, 0.0, still.duration());
    n.attitude = still.endAttitude();
    n.time = still.duration();
    n.observability = analysis_.observability(n.state);
    return n;
  }

  /// The node after turn `turn` (and its dwell) from `from`, weighed by the increase of
  /// the capped observability (per second when asked).
  Node expand(const Node& from, const Turn& turn) const {
    Trajectory t(siteOf(spec_), from.attitude);
    t.addTurn(turn.axis.vector(), turn.angle, turn.duration(), nominalTurnProfile(turn.duration()));
    t.addStill(turn.dwell);
    Node n = from;
    analysis_.propagate(n.state, t, 0.0, t.duration());
    n.attitude = t.endAttitude();
    n.observability = analysis_.observability(n.state);
    double weight = capped(n.observability) - capped(from.observability);
    if (options_.perSecond) weight /= t.duration();
    n.score = from.score + weight;
    n.steps.push_back({turn, from.time, downAxis(n.attitude), n.observability});
    n.time = from.time + t.duration();
    return n;
  }

  /// The best score reachable from `node` in `depth` more turns (the node's own at 0).
  double lookahead(const Node& node, int depth) const {
    if (depth <= 0 || reachedTarget(node)) return node.score;
    double best = -std::numeric_limits<double>::infinity();
    for (const Turn& c : candidates_) best = std::max(best, lookahead(expand(node, c), depth - 1));
    return best;
  }

  bool reachedTarget(const Node& n) const {
    return n.observability.head(spec_.termCount()).minCoeff() >= spec_.plan.targetObservability;
  }

  Plan finish(const Node& node, const std::string& termination) const {
    Trajectory still(siteOf(spec_), node.attitude);
    still.addStill(spec_.plan.finalStill);
    CovarianceState state = node.state;
    analysis_.propagate(state, still, 0.0, still.duration());
    Plan plan;
    plan.steps = node.steps;
    plan.totalTime = node.time + still.duration();
    plan.termination = termination;
    plan.termCount = spec_.termCount();
    plan.finalObservability = analysis_.observability(state);
    plan.sequence.name = "planned";
    plan.sequence.initialStill = spec_.plan.initialStill;
    plan.sequence.finalStill = spec_.plan.finalStill;
    for (const PlannedStep& s : plan.steps) plan.sequence.turns.push_back(s.turn);
    return plan;
  }

  /// The node with the turns appended that put every face down (fewest turns to the
  /// nearest missing face, repeated), for a spec whose coarse stage needs them.
  Node coverFaces(Node node) const {
    if (!coarseStageNeeded(spec_)) return node;
    for (;;) {
      std::array<bool, kPoseCount> seen{};
      seen[static_cast<std::size_t>(poseIndex(downAxis(levelAttitude(spec_.site.heading))))] = true;
      for (const PlannedStep& s : node.steps) seen[static_cast<std::size_t>(poseIndex(s.downAfter))] = true;
      const auto missing = [&](const Quaternion& q) { return !seen[static_cast<std::size_t>(poseIndex(downAxis(q)))]; };
      const auto after = [](const Quaternion& q, const Turn& t) {
        return Quaternion(q * rotationVectorToQuaternion(t.axis.vector() * t.angle)).normalized();
      };
      std::vector<Turn> route;
      for (const Turn& a : candidates_)  // one turn, in the fixed order
        if (route.empty() && missing(after(node.attitude, a))) route = {a};
      for (const Turn& a : candidates_)  // else two (any face is two 90 deg turns away)
        for (const Turn& b : candidates_)
          if (route.empty() && missing(after(after(node.attitude, a), b))) route = {a, b};
      if (route.empty()) return node;
      for (const Turn& t : route) node = expand(node, t);
    }
  }

  Plan conclude(const Node& node, const std::string& termination) const {
    return finish(coverFaces(node), termination);
  }

  Plan run() const {
    std::vector<Node> beam{root()};
    const int width = options_.method == PlanOptions::Method::Greedy ? 1 : std::max(1, options_.beamWidth);
    const int depth = options_.method == PlanOptions::Method::Greedy ? 1 : std::max(1, options_.lookahead);
    if (reachedTarget(beam.front())) return conclude(beam.front(), "target");
    for (int r = 0; r < spec_.plan.maxRotations; ++r) {
      // Every child of every node of the beam, ranked by its best continuation.
      struct Ranked {
        double rank;
        Node node;
      };
      std::vector<Ranked> children(beam.size() * candidates_.size());
      parallelFor(children.size(), options_.reference, [&](std::size_t i) {
        Node child = expand(beam[i / candidates_.size()], candidates_[i % candidates_.size()]);
        const double rank = lookahead(child, depth - 1);
        children[i] = {rank, std::move(child)};
      });
      // Stable: equal ranks keep the fixed candidate order, so plans are reproducible.
      std::stable_sort(children.begin(), children.end(),
                       [](const Ranked& a, const Ranked& b) { return a.rank > b.rank; });
      const double bestGain = children.front().node.score - beam.front().score;
      if (width == 1 && bestGain <= kStagnation) return conclude(beam.front(), "stagnation");
      beam.clear();
      for (std::size_t i = 0; i < children.size() && int(beam.size()) < width; ++i)
        beam.push_back(std::move(children[i].node));
      // The shortest finished plan of this round (all children have the same number of
      // turns); ties go to the higher rank.
      for (const Node& n : beam)
        if (reachedTarget(n)) return conclude(n, "target");
    }
    return conclude(beam.front(), "max_rotations");
  }

 private:
  double capped(const TermVector& observability) const {
    return observability.cwiseMin(spec_.plan.targetObservability).sum();
  }

  /// A best weight at or below this (in capped observability) gains nothing.
  static constexpr double kStagnation = 1e-6;

  const SensorSpec& spec_;
  PlanOptions options_;
  CovarianceAnalysis analysis_;
  std::vector<Turn> candidates_;
};

}  // namespace

std::vector<std::string> planningProblems(const SensorSpec& spec) {
  std::vector<std::string> problems;
  for (const SpecProblem& p : validateSpec(spec)) problems.push_back(p.key + ": " + p.reason);
  if (!(spec.plan.targetObservability > 1.0))
    problems.push_back("plan.target_observability: must be greater than 1 (1 is the prior itself)");
  if (spec.plan.maxRotations < 1) problems.push_back("plan.max_rotations: must allow at least one rotation");
  if (!(spec.plan.rotationRate > 0.0)) problems.push_back("plan.rotation_rate_deg_s: must be greater than 0");
  if (!(spec.plan.rotationAngle > 0.0)) problems.push_back("plan.rotation_angle_deg: must be greater than 0");
  // The planned rate is a turn's mean; its plateau runs faster: with raised-cosine ramps
  // of a share r at each end, angle = peak T (1 - r) (trajectory.h).
  const double turnTime = spec.plan.rotationRate > 0.0 ? spec.plan.rotationAngle / spec.plan.rotationRate : 0.0;
  const double peakRate =
      turnTime > 0.0 ? spec.plan.rotationAngle / (turnTime * (1.0 - nominalTurnProfile(turnTime).rampFraction)) : 0.0;
  if (spec.gyro.range > 0.0 && peakRate >= spec.gyro.range) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "plan.rotation_rate_deg_s: the turns would peak at %.1f deg/s, beyond the gyro's full scale of "
                  "%.1f deg/s (gyro.range_deg_s), which clips them",
                  peakRate / units::kDeg, spec.gyro.range / units::kDeg);
    problems.push_back(text);
  }
  if (coarseStageNeeded(spec) && spec.plan.dwell < coarsePoseTime()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "plan.dwell_s: the spec's prior is too wide for the filter alone, and its coarse stage needs "
                  "still poses of at least %.1f s between turns",
                  coarsePoseTime());
    problems.push_back(text);
  }
  return problems;
}

Plan planPath(const SensorSpec& spec, const PlanOptions& options) {
  const std::vector<std::string> problems = planningProblems(spec);
  if (!problems.empty()) {
    std::string message = "the spec cannot be planned:";
    for (const std::string& p : problems) message += " " + p + ";";
    message.pop_back();
    throw PlanError(message);
  }
  SensorSpec ideal = spec;
  ideal.handMotion = {};  // the planned turns; the filter's model of a carried unit stays
  ideal.handMotion.carry = spec.handMotion.carry;
  return Planner(ideal, options).run();
}

Plan planOfPath(const RotationSequence& sequence, double heading) {
  Plan plan;
  plan.sequence = sequence;
  plan.termination = "file";
  const std::vector<Quaternion> attitudes = nominalAttitudes(sequence, heading);
  double t = sequence.initialStill;
  for (std::size_t i = 0; i < sequence.turns.size(); ++i) {
    PlannedStep step;
    step.turn = sequence.turns[i];
    step.start = t;
    step.downAfter = downAxis(attitudes[i + 1]);
    plan.steps.push_back(step);
    t += step.turn.duration() + step.turn.dwell;
  }
  plan.totalTime = sequence.totalTime();
  return plan;
}

}  // namespace imucal
