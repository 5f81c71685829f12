#pragma once
// The calibration of a unit from a log (DESIGN.md section 12), what `imucal calibrate`
// and the workbench's final result run:
//
//  1. the coarse stage (multi_position.h) where the spec's prior is too wide for the
//     filter's first-order model (coarseStageNeeded); skipped, and said why, where the
//     log's poses do not allow it;
//  2. the filter (calibration_filter.h) on the samples compensated with the current
//     terms; its estimates, residual terms of the compensated unit, composed exactly
//     with the current terms (compose(), error_model.h), covariance J P J';
//  3. step 2 again on the raw samples compensated with the new terms, until a pass moves
//     no term by more than kFixedPointChange of its sigma, at most filter.max_passes.
//
// Every pass has the same prior of the raw unit's terms, expressed around its
// linearization point. Without a coarse stage it is the spec's (mean 0). After one, the
// spec's sigma would leave the filter as far outside its linear range as before (a
// 10,000 deg/h bias prior lets the heading sigma grow by 80 deg over a 30 s still), and
// the coarse sigma would count the poses twice (both stages read them): the prior is the
// coarse result with kCoarsePriorFactor times its sigma (at most the spec's), which
// counts the poses a ninth again and so understates a sigma by at most 5 %. A prior
// re-centred on each pass's result would instead drift, pass after pass, to where the
// data alone put the weakly observed terms. Re-running on the compensated
// log was chosen over an iterated smoother because it is the same code as one pass
// and its fixed point is, by construction, what the consistency test checks: the log
// compensated with the result calibrates to zero (docs/real-units.md).
//
// The filter starts at the first still period of filter.start_still_s, which need not
// be the start of the log.

#include <optional>
#include <string>
#include <vector>

#include "imucal/calibration_filter.h"
#include "imucal/multi_position.h"

namespace imucal {

/// A pass is at the fixed point when it moves no term by more than this many sigmas.
inline constexpr double kFixedPointChange = 0.1;
/// The fine stage's prior, in coarse sigmas.
inline constexpr double kCoarsePriorFactor = 3.0;

struct CalibrationPass {
  /// The pass's estimate of each residual term over its sigma: how far it moved the
  /// terms, in sigmas.
  TermVector change = TermVector::Zero();
  double largestChange() const { return change.cwiseAbs().maxCoeff(); }
  int largestTerm() const;
};

struct UnitCalibration {
  /// The last pass with its estimates, sigmas and history as terms of the raw unit
  /// (composed with the linearization point), events of the stages and of that pass.
  CalibrationRun run;
  std::optional<MultiPositionResult> coarse;
  std::vector<std::string> coarseNotes;  ///< why the coarse stage was skipped, what it lacked
  std::vector<CalibrationPass> passes;
  bool converged = false;
  double startTime = 0.0;  ///< the time of the first sample the filter used
};

/// Calibrates. Throws CalibrationInputError when the filter cannot start (no still
/// period of filter.start_still_s); a pass that diverges ends the run marked failed.
UnitCalibration calibrateUnit(const std::vector<ImuSample>& samples, const SensorSpec& spec);

/// The index of the first sample of the first still period of at least
/// filter.start_still_s (0 when there is none: the filter then says why it cannot start).
std::size_t filterStartIndex(const std::vector<ImuSample>& samples, const SensorSpec& spec);

}  // namespace imucal
