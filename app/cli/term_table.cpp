#include "cli/term_table.h"

#include <cstdio>
#include <string>

#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"

namespace imucal::cli {

int printTermTable(const SensorSpec& spec, const TermVector& observability, const TermVector& sigma) {
  const PlanTarget target(spec);
  const TermVector targetSigma = target.sigma();
  std::printf("  term   observability  (target)       1-sigma    (target)  unit\n");
  int below = 0, required = 0;
  const TermVector prior = spec.termPriorSigma();
  for (int i = 0; i < kTermCount; ++i) {
    if (!(prior(i) > 0.0)) continue;  // a term the spec leaves out
    const units::Unit& unit = termDisplayUnit(i);
    const bool hasTarget = target.degree()(i) > 0.0;
    const bool short_ = !target.met(observability, i);
    below += short_;
    required += hasTarget;
    char degree[32] = "", sigmaTarget[32] = "";
    if (hasTarget) {
      std::snprintf(degree, sizeof degree, "(%.1f)", target.degree()(i));
      std::snprintf(sigmaTarget, sizeof sigmaTarget, "(%.3f)", units::fromSi(targetSigma(i), unit));
    }
    std::printf("  %-5s  %13.2f  %-9s %12.3f  %10s  %-7s%s\n", std::string(kTermNames[i]).c_str(), observability(i),
                degree, units::fromSi(sigma(i), unit), sigmaTarget, std::string(unit.symbol).c_str(),
                short_ ? "  below target" : "");
  }
  std::printf("\n  verdict: %s; %d of %d terms with a target below it\n", below == 0 ? "every target met" : "target not met",
              below, required);
  return below;
}

}  // namespace imucal::cli
