#pragma once
// Reading the result file of `imucal calibrate` (calibration_result_json.h) back into a
// CalibrationRun, for the report (DESIGN.md section 10): the final estimates, sigmas and
// observability, the 10 Hz history, the events and the turns. The numbers come back
// exactly as written (the history was rounded to 7 significant digits when written).

#include <string>

#include "imucal/calibration/unit_calibration.h"

namespace imucal::io {

struct CalibrationResultFile {
  /// final: the terms with sigma and observability, at the time of the last history
  /// entry; failed when an event has severity "error".
  CalibrationRun run;
  /// "stages" and "model_check" (the defaults of one pass with no coarse stage and no
  /// mismatch where a file has neither).
  CalibrationStages stages;
  std::string specName;  ///< "spec": the name of the spec it was calibrated with
  std::string logPath;   ///< "log": the log it was calibrated from
};

/// Throws InputError (file, line, field such as "history.sigma.Bgx[12]", reason) for a
/// malformed result: a missing sigma or observability, history columns of different
/// lengths, an unknown event severity, a turn that ends before it starts.
CalibrationResultFile readCalibrationResult(const std::string& path);

}  // namespace imucal::io
