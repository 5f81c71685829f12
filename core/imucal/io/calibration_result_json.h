#pragma once
// The result file of `imucal calibrate` (DESIGN.md section 9): the terms file form
// {"units": "SI", "terms": {"Bgx": {"value", "sigma"}, ...}} followed by
//   "observability": {"Bgx": o, ...}          sqrt(P0 / P) at the end (paper eq. 3)
//   "status": {"at_target": [...], "below_target": [...], "not_observable": [...]}
//               each term against its target (plan_target.h) at its inflated sigma
//               (resultStatus)
//   "compensation": the form of DESIGN.md section 5 with its numbers:
//       w = gyro_correction (w~ - gyro_bias_rad_s), f = accel_correction (f~ - accel_bias_m_s2)
//       gyro_correction = (I + dKg)^-1, accel_correction = (I + dKa)^-1 (rows)
//   "events": [{"t_s", "severity", "message"}], "turns": [[start_s, end_s], ...]
//   "history": {"t_s": [...], "estimate": {"Bgx": [...]}, "sigma": {...},
//               "observability": {...}}   at about 10 Hz
//   "sigma_inflation": f   the sigmas above are the filter's times f (1: the model fits)
//   "stages": {"coarse": "gravity norm" | "face vectors" | "not needed" | "skipped",
//              "coarse_notes": [...], "passes", "last_change_sigma", "converged"}
//   "model_check": {"mismatch", "sigma_inflation", "findings": [...],
//                   "noise": {"measured", "arw_deg_sqrt_h", "vrw_ug_sqrt_hz", "gyro_ratio",
//                             "accel_ratio"},
//                   "still_residuals": {"poses", "gravity_norm_rms_m_s2", "rate_rms_deg_h",
//                                       "chi_square", "degrees_of_freedom", "bound_99"},
//                   "nis": {"mean", "updates", "bound_99"}}
//   "coarse_stage": the keys of multi_position_json.h with its own "terms", when it ran
//   "spec", "log", "generator"

#include <string>
#include <vector>

#include "imucal/calibration/unit_calibration.h"

namespace imucal::io {

/// A term below this observability degree barely moved from its prior: the log does
/// not determine it.
inline constexpr double kNotObservableBelow = 2.0;

/// Where a term with this observability degree stands against the spec's target.
enum class TermStatus { AtTarget, BelowTarget, NotObservable };
TermStatus termStatus(double observability, double target);

/// The degree a result's sigma stands for: the filter's degree over the model check's
/// inflation (an inflated sigma is prior / (degree / inflation)).
TermVector resultDegree(const TermVector& observability, double inflation);
/// A result's term: not observable where the filter's degree says the log leaves it at
/// its prior; else at or below its `required` degree by resultDegree, so that a term
/// whose inflated sigma misses its target is below it. The result file's "status", the
/// command line's table, the workbench and the report judge a result by this one rule.
TermStatus resultStatus(double observability, double inflation, double required);
/// The first `termCount` terms whose observability is below kNotObservableBelow.
std::vector<int> notObservableTerms(const TermVector& observability, int termCount);
/// Their names, "Kgxx, Kgyy".
std::string termNameList(const std::vector<int>& terms);

/// Writes the result atomically.
void writeCalibrationResult(const std::string& path, const UnitCalibration& calibration, const SensorSpec& spec,
                            const std::string& logPath);

}  // namespace imucal::io
