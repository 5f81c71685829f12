#pragma once
// The calibration of a unit from a log (DESIGN.md section 12), what `imucal calibrate`
// and the workbench's final result run:
//
//  0. the model options the spec leaves "auto", decided from the log (model_options.h):
//     noise, rotation during holds and g-sensitivity from the first still period and the
//     held poses, then the turn closure from the coarse stage's motions and again after
//     the first pass (step 3); every later step works with the spec in force;
//  1. the coarse stage (multi_position.h) where the spec's prior is too wide for the
//     filter's first-order model (coarseStageNeeded); skipped, and said why, where the
//     log's poses do not allow it;
//  2. the filter (calibration_filter.h) on the samples compensated with the current
//     terms; its estimates, residual terms of the compensated unit, composed exactly
//     with the current terms (compose(), error_model.h), covariance J P J';
//  3. step 2 again on the raw samples compensated with the new terms, until a pass moves
//     no term by more than kFixedPointChange of its sigma, or the passes shrink their
//     changes so fast (each by the ratio of the last two, at most a half) that the rest
//     of the way is below it; at most filter.max_passes. From the third pass on, the
//     next point takes a share of the pass's step that the last two changes call for
//     (nextStep): less where the passes oscillate, more where they creep. Passes that
//     reach no fixed point still leave the last pass's result, marked not converged, with
//     every pass's change in its events. After the first pass the turn closure (auto) is
//     sized again on that pass's accelerometer terms (sized there first where there is
//     no coarse stage), and a change of it takes one more pass;
//  4. the model checks of model_check.h, and the sigma inflation they call for.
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

#include "imucal/filter/calibration_filter.h"
#include "imucal/calibration/model_check.h"
#include "imucal/calibration/model_options.h"
#include "imucal/coarse/multi_position.h"

namespace imucal {

/// A pass is at the fixed point when it moves no term by more than this many sigmas.
inline constexpr double kFixedPointChange = 0.1;
/// The shares of a pass's step the next linearization point takes at least and at most
/// (nextStep).
inline constexpr double kSmallestStep = 0.125;
inline constexpr double kLargestStep = 3.0;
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
  enum class Coarse { NotNeeded, Done, Skipped };
  Coarse coarseStage = Coarse::NotNeeded;
  std::optional<MultiPositionResult> coarse;  ///< when Done
  std::vector<std::string> coarseNotes;  ///< why the coarse stage was skipped, what it lacked
  std::vector<CalibrationPass> passes;
  /// Whether the passes reached the fixed point; a result that did not is the last
  /// pass's, marked so (the result file's stages, the verdict, exit status 3).
  bool converged = false;
  double startTime = 0.0;  ///< the time of the first sample the filter used
  /// Whether the model fits; where it does not, run's sigmas (final, covariance and
  /// history) are multiplied by check.inflation.
  ModelCheck check;
  /// What the log decided of the model options, and the spec in force after it: the one
  /// the filter, the checks and a plan made from this session use.
  std::vector<ModelDecision> decisions;
  SensorSpec spec;
};

/// What the stages of a calibration did, as the result file, the report and the
/// workbench show it (and read back from a result file).
struct CalibrationStages {
  /// "gravity norm" | "face vectors" (the coarse stage's accelerometer method),
  /// "not needed" or "skipped".
  std::string coarse = "not needed";
  std::vector<std::string> coarseNotes;
  int passes = 1;
  double lastChange = 0.0;  ///< the last pass's largest change (sigma)
  bool converged = true;
  double inflation = 1.0;   ///< the sigmas' factor; 1: the model fits
  std::vector<std::string> findings;  ///< what the model checks found
  std::vector<ModelDecision> decisions;  ///< the model options, as the log decided them
  bool mismatch() const { return inflation > 1.0; }
};
CalibrationStages stagesOf(const UnitCalibration& calibration);

/// Calibrates. Throws CalibrationInputError when the filter cannot start (no still
/// period of filter.start_still_s); a pass that diverges ends the run marked failed with
/// an error event; passes that reach no fixed point leave the last one's result with
/// converged false.
UnitCalibration calibrateUnit(const std::vector<ImuSample>& samples, const SensorSpec& spec);

/// The share of its step the pass after `passes` moves the linearization point by, from
/// `step`, the share the last pass's point took. From the third pass (the first is far
/// outside the linear range) the ratio of the last pass's largest change to that term's
/// change in the pass before says how the passes go: at -0.3 or below they oscillate, from
/// 0.3 to 1 they creep, and the step becomes step / (1 - ratio), the one that would have
/// reached the fixed point had the term's gain been constant, within kSmallestStep and
/// kLargestStep (a change that reverses the one before by as much halves the step); else
/// it is kept.
double nextStep(const std::vector<CalibrationPass>& passes, double step);

/// The prior of the raw unit's terms for the filter: the spec's (mean 0) without a coarse
/// stage, else the coarse result with kCoarsePriorFactor times its sigma, at most the
/// spec's.
TermPrior unitPrior(const SensorSpec& spec, const MultiPositionResult* coarse);

/// `prior` of the raw unit's terms as residual terms of the unit compensated with
/// `point`: compose(point, r) = point + J r (composeJacobian), so r = J^-1 (mean - point),
/// the sigma carried by J^-1 term by term (J is within a few percent of I).
TermPrior residualPrior(const TermPrior& prior, const ErrorTerms& point);

/// A snapshot of residual terms (the filter on samples compensated with `point`) as
/// terms of the raw unit: estimate composed with `point`, sigma through J with P's
/// diagonal only (for plots; the final covariance is carried whole). J is
/// composeJacobian(point), taken once for all of a run's snapshots.
void composeSnapshot(CalibrationSnapshot& snapshot, const ErrorTerms& point, const TermMatrix& J);

/// The first still period of at least filter.start_still_s, where the filter starts.
/// Throws CalibrationInputError when there is none, naming the longest there is.
StillPeriod filterStartPeriod(const std::vector<ImuSample>& samples, const SensorSpec& spec);
/// The index of its first sample.
std::size_t filterStartIndex(const std::vector<ImuSample>& samples, const SensorSpec& spec);

}  // namespace imucal
