#pragma once
// A calibration to apply (`imucal apply`): any terms file of DESIGN.md section 9 (a
// result of `imucal calibrate`, a discrete result of `imucal sixpos`, or a truth file),
// with its compensation block checked against its terms when it has one.

#include <string>

#include "imucal/model/error_model.h"

namespace imucal::io {

struct CalibrationFile {
  ErrorTerms terms;
  std::string generator;  ///< who wrote it ("imucal calibrate", ...); empty if not said
};

/// Throws InputError (file, line, field, reason) for what readTermsFile refuses, for
/// scale or misalignment terms too large to be a calibration (|term| >= 0.5), and for a
/// compensation block that is malformed or does not agree with the terms.
CalibrationFile readCalibrationFile(const std::string& path);

}  // namespace imucal::io
