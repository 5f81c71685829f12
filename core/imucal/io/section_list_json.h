#pragma once
// A section list: where the poses and turns of a six-position session are in its log,
// in the form mad-lab-fau/imucal writes for the Ferraris procedure:
//   {"x_p": {"start": 540, "end": 1271}, "x_a": {...}, "y_p", "y_a", "z_p", "z_a",
//    "x_rot", "y_rot", "z_rot"}
// x_p: x pointing up, x_a: x pointing down ("against"); x_rot: the turn about x.
// start and end are sample indices from 0, end excluded (Python slicing).

#include <string>

#include "imucal/discrete/six_position.h"

namespace imucal::io {

/// Throws InputError (file, line, section, reason) for an unknown section name, a
/// range that is not two whole numbers with 0 <= start < end, or a syntax error.
/// Sections not in the file stay empty (the calibration names what is missing).
SixPositionSections readSectionList(const std::string& path);

}  // namespace imucal::io
