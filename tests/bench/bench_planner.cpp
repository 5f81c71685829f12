// Greedy plan of the paper's Table 1 scenario: the planner against the plain reference
// planner (dense 30x30 at every filter update, candidates one after another), which
// must give the same plan; and beam search k = 6, d = 2 beside greedy (issue 14's goals:
// greedy 0.02 s, beam 0.5 s); then the step: greedy at 0.2 s beside the default, and
// what each step costs in accuracy along classic-19-position and along the greedy plan
// (worst term's sigma against full rate). One JSON object per line.
#include <chrono>
#include <cstdio>
#include <string>

#include "imucal/plan/path_planner.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

namespace {

double bestOf(int repeats, const SensorSpec& spec, const PlanOptions& options, Plan& plan) {
  double best = 1e9;
  for (int i = 0; i < repeats; ++i) {  // best of a few: the machine is shared
    const auto t0 = Clock::now();
    plan = planPath(spec, options);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

std::string axes(const Plan& plan) {
  std::string s;
  for (const PlannedStep& step : plan.steps) s += step.turn.axis.name();
  return s;
}

void report(const char* name, double seconds, const Plan& plan, double goal) {
  std::printf("{\"benchmark\": \"%s\", \"seconds\": %.4f, \"goal_seconds\": %g, \"turns\": %zu, "
              "\"total_time_s\": %.1f, \"plan\": \"%s\"}\n",
              name, seconds, goal, plan.steps.size(), plan.totalTime, axes(plan).c_str());
}

}  // namespace

int main() {
  const SensorSpec spec = SensorSpec::defaults();  // paper Table 1
  Plan fast, reference, beam;
  const double tFast = bestOf(5, spec, PlanOptions{}, fast);
  PlanOptions plain;
  plain.reference = true;
  const double tReference = bestOf(1, spec, plain, reference);
  PlanOptions wide;
  wide.method = PlanOptions::Method::Beam;
  wide.beamWidth = 6;
  wide.lookahead = 2;
  const double tBeam = bestOf(2, spec, wide, beam);
  report("plan_greedy_table1", tFast, fast, 0.02);
  report("plan_greedy_table1_reference_dense", tReference, reference, 0.0);
  report("plan_beam_k6_d2_table1", tBeam, beam, 0.5);
  std::printf("{\"ratio\": \"reference / greedy\", \"value\": %.1f, \"target\": 20, \"same_plan\": %s}\n",
              tReference / tFast, axes(fast) == axes(reference) ? "true" : "false");
  std::printf("{\"ratio\": \"beam k=6 d=2 / greedy\", \"value\": %.1f, \"beam_not_longer\": %s}\n", tBeam / tFast,
              beam.totalTime <= fast.totalTime ? "true" : "false");

  PlanOptions fine;  // the step the planner had before its updates moved to the middle of a step
  fine.step = 0.2;
  Plan finePlan;
  const double tFine = bestOf(5, spec, fine, finePlan);
  std::printf("{\"ratio\": \"greedy step 0.2 s / step %.1f s\", \"value\": %.2f, \"seconds_at_0_2\": %.4f, "
              "\"same_plan\": %s}\n",
              PlanOptions{}.step, tFine / tFast, tFine, axes(fast) == axes(finePlan) ? "true" : "false");
  const RotationSequence classic = namedPath("classic-19-position", spec);
  const TermVector classicFull = analyzePath(classic, spec, 0.0).sigma;
  const TermVector greedyFull = analyzePath(fast.sequence, spec, 0.0).sigma;
  const auto worst = [](const TermVector& a, const TermVector& b) {
    return (a.cwiseQuotient(b) - TermVector::Ones()).cwiseAbs().maxCoeff();
  };
  for (double step : {0.1, 0.2, 0.5, 1.0})
    std::printf("{\"step_s\": %.1f, \"worst_sigma_error_classic_19\": %.4f, \"worst_sigma_error_greedy_plan\": %.4f, "
                "\"allowed\": 0.005}\n",
                step, worst(analyzePath(classic, spec, step).sigma, classicFull),
                worst(analyzePath(fast.sequence, spec, step).sigma, greedyFull));
  return 0;
}
