#include "imucal/plan/plan_target.h"

#include <algorithm>
#include <limits>

namespace imucal {

PlanTarget::PlanTarget(const SensorSpec& spec)
    : prior_(spec.termPriorSigma()), degree_(TermVector::Zero()), termCount_(spec.termCount()) {
  const TermVector sigma = spec.plan.targetSigma.perTerm();
  for (int i = 0; i < kTermCount; ++i) {
    if (!(prior_(i) > 0.0)) continue;
    if (spec.plan.targetObservability > 0.0) degree_(i) = spec.plan.targetObservability;
    if (sigma(i) > 0.0) degree_(i) = std::max(degree_(i), prior_(i) / sigma(i));
  }
}

TermVector PlanTarget::sigma() const {
  TermVector s = TermVector::Zero();
  for (int i = 0; i < kTermCount; ++i)
    if (degree_(i) > 0.0) s(i) = prior_(i) / degree_(i);
  return s;
}

bool PlanTarget::met(const TermVector& observability, int i) const { return observability(i) >= degree_(i); }

bool PlanTarget::met(const TermVector& observability) const {
  for (int i = 0; i < kTermCount; ++i)
    if (!met(observability, i)) return false;
  return true;
}

double PlanTarget::progress(const TermVector& observability) const {
  double sum = 0.0;
  for (int i = 0; i < kTermCount; ++i)
    if (degree_(i) > 0.0) sum += std::min(observability(i) / degree_(i), 1.0);
  return sum;
}

double PlanTarget::weakestShare(const TermVector& observability) const {
  double weakest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kTermCount; ++i)
    if (degree_(i) > 0.0) weakest = std::min(weakest, observability(i) / degree_(i));
  return weakest;
}

}  // namespace imucal
