#pragma once
// The comparison of a system-level and a discrete calibration, term by term, in the
// layout of the paper's Table 5 (DESIGN.md section 8): discrete, system-level, their
// difference, each with its 1-sigma, and the truth where it is known.
//
// The discrete result must already be in the system-level frame (lower-triangular dKa,
// gyro terms in that frame): sixPositionCalibration() delivers it so.

#include <optional>
#include <vector>

#include "imucal/model/error_model.h"

namespace imucal {

/// A calibration's 21 terms with their 1-sigma (SI); sigma absent where not known.
struct TermEstimates {
  TermVector value = TermVector::Zero();
  std::optional<TermVector> sigma;
};

struct ComparisonRow {
  int term = 0;                 ///< index into kTermNames
  double discrete = 0.0;        ///< SI
  double system = 0.0;          ///< SI
  double difference = 0.0;      ///< system - discrete
  /// 1-sigma of each and of the difference; NaN where the input had no sigma. The
  /// difference's sigma treats the two as independent, which overstates it when both
  /// came from the same recording.
  double discreteSigma = 0.0, systemSigma = 0.0, differenceSigma = 0.0;
  std::optional<double> truth;  ///< SI, when a truth file was given

  /// |difference| > 3 sigma of the difference (false when that sigma is unknown).
  bool beyondThreeSigma() const;
};

/// Twenty-one rows in state order.
std::vector<ComparisonRow> compareCalibrations(const TermEstimates& system,
                                               const TermEstimates& discrete,
                                               const std::optional<TermVector>& truth = {});

}  // namespace imucal
