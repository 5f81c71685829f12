#include "imucal/discrete/comparison.h"

#include <cmath>
#include <limits>

namespace imucal {

bool ComparisonRow::beyondThreeSigma() const {
  return std::isfinite(differenceSigma) && std::abs(difference) > 3.0 * differenceSigma;
}

std::vector<ComparisonRow> compareCalibrations(const TermEstimates& system,
                                               const TermEstimates& discrete,
                                               const std::optional<TermVector>& truth) {
  constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<ComparisonRow> rows(kBaseTermCount);  // the discrete methods have no G
  for (int i = 0; i < kBaseTermCount; ++i) {
    ComparisonRow& row = rows[static_cast<std::size_t>(i)];
    row.term = i;
    row.discrete = discrete.value(i);
    row.system = system.value(i);
    row.difference = row.system - row.discrete;
    row.discreteSigma = discrete.sigma ? (*discrete.sigma)(i) : unknown;
    row.systemSigma = system.sigma ? (*system.sigma)(i) : unknown;
    row.differenceSigma = std::hypot(row.discreteSigma, row.systemSigma);
    if (truth) row.truth = (*truth)(i);
  }
  return rows;
}

}  // namespace imucal
