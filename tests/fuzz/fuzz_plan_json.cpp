// libFuzzer target: the plan reader, as simulate and analyze read a plan (the turns)
// and as the report reads it (every step). An accepted plan is finite, lasts at most a
// day, and reads back to the same turns after writing.
#include <cstdint>

#include "fuzz_support.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/plan_steps_reader.h"

using namespace imucal;

namespace {

bool sameTurn(const Turn& a, const Turn& b) {
  return a.axis.axis == b.axis.axis && a.axis.sign == b.axis.sign && fuzz::same(a.angle, b.angle) &&
         fuzz::same(a.rate, b.rate) && a.dwell == b.dwell;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string in = fuzz::scratchPath("plan.json"), out = fuzz::scratchPath("plan-back.json");
  static const SensorSpec spec = SensorSpec::defaults();
  fuzz::writeInput(in, data, size);
  RotationSequence sequence;
  if (!fuzz::accepts(in, [&] { sequence = io::readPlanFile(in, spec); })) return 0;
  const double total = sequence.totalTime();
  fuzz::require(std::isfinite(total) && total <= io::limits::kPlanSeconds, "a plan longer than a day");
  for (const Turn& turn : sequence.turns)
    fuzz::require(std::isfinite(turn.angle) && std::isfinite(turn.rate) && std::isfinite(turn.dwell) && turn.rate > 0.0,
                  "a turn that is not finite");
  io::PlanFile file;
  if (!fuzz::accepts(in, [&] { file = io::readPlanSteps(in, spec); })) return 0;  // the report's reader checks more
  fuzz::require(file.plan.sequence.turns.size() == sequence.turns.size(), "the two readers see different turns");
  io::writePlanFile(out, file.plan, file.method);
  RotationSequence back;
  fuzz::require(fuzz::accepts(out, [&] { back = io::readPlanFile(out, spec); }), "the plan written back is refused");
  fuzz::require(back.turns.size() == sequence.turns.size() && back.initialStill == sequence.initialStill &&
                    back.finalStill == sequence.finalStill,
                "the plan read back differs");
  for (std::size_t i = 0; i < back.turns.size(); ++i)
    fuzz::require(sameTurn(back.turns[i], sequence.turns[i]), "turn " + std::to_string(i) + " read back differs");
  return 0;
}
