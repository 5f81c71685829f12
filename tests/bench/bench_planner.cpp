// Greedy plan of the paper's Table 1 scenario: the planner against the plain reference
// planner (dense 30x30 at every filter update, candidates one after another), which
// must give the same plan; and beam search k = 6, d = 2. One JSON object per line.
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

void report(const char* name, double seconds, const Plan& plan) {
  std::printf("{\"benchmark\": \"%s\", \"seconds\": %.4f, \"turns\": %zu, \"total_time_s\": %.1f, \"plan\": \"%s\"}\n",
              name, seconds, plan.steps.size(), plan.totalTime, axes(plan).c_str());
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
  const double tBeam = bestOf(1, spec, wide, beam);
  report("plan_greedy_table1", tFast, fast);
  report("plan_greedy_table1_reference_dense", tReference, reference);
  report("plan_beam_k6_d2_table1", tBeam, beam);
  std::printf("{\"ratio\": \"reference / greedy\", \"value\": %.1f, \"target\": 20, \"same_plan\": %s, "
              "\"greedy_target_seconds\": 0.05}\n",
              tReference / tFast, axes(fast) == axes(reference) ? "true" : "false");
  return 0;
}
