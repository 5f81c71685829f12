#pragma once
// A calibration to apply (`imucal apply`): any terms file of DESIGN.md section 9 (a
// result of `imucal calibrate`, a discrete result of `imucal sixpos`, or a truth file),
// with its compensation block checked against its terms when it has one, and the terms
// its log left not observable (a result's "status": {"not_observable": [...]}).

#include <string>
#include <vector>

#include "imucal/model/error_model.h"

namespace imucal::io {

struct CalibrationFile {
  ErrorTerms terms;
  std::string generator;  ///< who wrote it ("imucal calibrate", ...); empty if not said
  std::vector<int> notObservable;  ///< terms the file marks not observable, in file order
};

/// Throws InputError (file, line, field, reason) for what readTermsFile refuses, for
/// scale or misalignment terms too large to be a calibration (|term| >= 0.5), and for a
/// compensation block that is malformed or does not agree with the terms, and for a
/// status.not_observable that is not a list of term names.
CalibrationFile readCalibrationFile(const std::string& path);

}  // namespace imucal::io
