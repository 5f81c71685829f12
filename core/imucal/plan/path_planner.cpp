#include "imucal/plan/path_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "imucal/plan/coarse_coverage.h"
#include "imucal/plan/plan_target.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_search.h"
#include "imucal/signal/log_checks.h"

namespace imucal {

namespace {

/// The peak rate of a turn of `angle` at the mean rate `rate` (rad/s): its plateau runs
/// faster than the mean, with raised-cosine ramps of a share r at each end (angle = peak
/// T (1 - r), trajectory.h), and a hand's uneven rate adds its amplitude.
double peakTurnRate(double angle, double rate, double unevenness) {
  if (!(rate > 0.0) || !(angle > 0.0)) return 0.0;
  const double turnTime = angle / rate;
  return angle / (turnTime * (1.0 - nominalTurnProfile(turnTime).rampFraction)) * (1.0 + unevenness);
}

/// The problem of turns at the mean rate `rate` that peak at `peak` (rad/s), for the
/// spec's sample rate, if any.
std::optional<std::string> samplingProblem(double rate, double peak, const SensorSpec& spec) {
  if (!(spec.sampleRate > 0.0) || peak / spec.sampleRate <= kMaxTurnPerSample) return std::nullopt;
  char text[320];
  std::snprintf(text, sizeof text,
                "the turns would peak at %.0f deg/s, %.1f deg between samples at %.6g Hz (sample_rate_hz): beyond %.0f "
                "deg a sample the filter cannot follow a turn, and the result would be wrong; turn at most at %.0f "
                "deg/s, or sample at %.0f Hz or more",
                peak / units::kDeg, peak / spec.sampleRate / units::kDeg, spec.sampleRate,
                kMaxTurnPerSample / units::kDeg, spec.sampleRate * kMaxTurnPerSample / peak * rate / units::kDeg,
                std::ceil(peak / kMaxTurnPerSample));
  return std::string(text);
}

}  // namespace

std::vector<std::string> turnSamplingProblems(const RotationSequence& sequence, const SensorSpec& spec) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < sequence.turns.size(); ++i) {
    const Turn& t = sequence.turns[i];
    if (const auto problem = samplingProblem(t.rate, peakTurnRate(t.angle, t.rate, spec.handMotion.rateUnevenness), spec))
      problems.push_back("turn " + std::to_string(i + 1) + " (" + t.axis.name() + "): " + *problem);
  }
  return problems;
}

std::vector<std::string> planningProblems(const SensorSpec& spec) {
  std::vector<std::string> problems;
  for (const SpecProblem& p : validateSpec(spec)) problems.push_back(p.key + ": " + p.reason);
  if (!(spec.plan.targetObservability > 1.0) && spec.plan.targetObservability != 0.0)
    problems.push_back("plan.target_observability: must be greater than 1 (1 is the prior itself), or 0 for none");
  else if (!PlanTarget(spec).any())
    problems.push_back("plan.target_observability: no target: 0 here and no plan.target_sigma");
  if (spec.plan.maxRotations < 1) problems.push_back("plan.max_rotations: must allow at least one rotation");
  if (!(spec.plan.rotationRate > 0.0)) problems.push_back("plan.rotation_rate_deg_s: must be greater than 0");
  if (!(spec.plan.rotationAngle > 0.0)) problems.push_back("plan.rotation_angle_deg: must be greater than 0");
  // The planned rate is a turn's mean; its plateau runs faster.
  const double peakRate = peakTurnRate(spec.plan.rotationAngle, spec.plan.rotationRate, 0.0);
  if (spec.gyro.range > 0.0 && peakRate >= spec.gyro.range) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "plan.rotation_rate_deg_s: the turns would peak at %.1f deg/s, beyond the gyro's full scale of "
                  "%.1f deg/s (gyro.range_deg_s), which clips them",
                  peakRate / units::kDeg, spec.gyro.range / units::kDeg);
    problems.push_back(text);
  }
  const double handPeak = peakTurnRate(spec.plan.rotationAngle, spec.plan.rotationRate, spec.handMotion.rateUnevenness);
  if (const auto problem = samplingProblem(spec.plan.rotationRate, handPeak, spec)) problems.push_back("plan.rotation_rate_deg_s: " + *problem);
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

namespace {

Plan search(const SensorSpec& spec, const PlanOptions& options, const std::optional<PlanStart>& start) {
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
  const PlanTree tree(ideal, options, start);
  switch (options.method) {
    case PlanOptions::Method::Greedy: return greedyPlan(tree);
    case PlanOptions::Method::Beam: return beamPlan(tree);
    case PlanOptions::Method::Shortest: break;
  }
  return shortestPlan(tree);
}

}  // namespace

PlanOptions defaultPlanOptions() {
  PlanOptions options;
  options.method = PlanOptions::Method::Beam;
  options.beamWidth = 6;
  options.lookahead = 2;
  return options;
}

Plan planPath(const SensorSpec& spec, const PlanOptions& options) { return search(spec, options, std::nullopt); }

Plan planPathFrom(const SensorSpec& spec, const PlanStart& start, const PlanOptions& options) {
  return search(spec, options, start);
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

std::string planShortfall(const Plan& plan, const SensorSpec& spec) {
  if (plan.termination == "target") return {};
  const PlanTarget target(spec);
  std::vector<int> below;
  for (int i = 0; i < spec.termCount(); ++i)
    if (!target.met(plan.finalObservability, i)) below.push_back(i);
  const auto share = [&](int i) { return plan.finalObservability(i) / target.degree()(i); };
  std::sort(below.begin(), below.end(), [&](int a, int b) { return share(a) < share(b); });
  char line[160];
  std::snprintf(line, sizeof line, "the plan does not reach its target: it ends on %s after %zu turns (%.0f s) with %zu "
                "terms below it",
                plan.termination.c_str(), plan.steps.size(), plan.totalTime, below.size());
  std::string text = line;
  for (std::size_t k = 0; k < below.size() && k < 3; ++k) {
    const int i = below[k];
    std::snprintf(line, sizeof line, "%s %s at degree %.2f of %.3g", k == 0 ? ":" : ",",
                  std::string(kTermNames[std::size_t(i)]).c_str(), plan.finalObservability(i), target.degree()(i));
    text += line;
  }
  return text + ". Check the spec's sigmas of those terms for a unit slip (a prior far below the sensor's makes "
                "the target out of reach), or allow more turns (plan.max_rotations) or a lower target";
}

}  // namespace imucal
