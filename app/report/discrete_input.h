#pragma once
// A discrete result file of `imucal sixpos` (core/imucal/io/discrete_result_json.h) or
// `imucal multipos` (multi_position_json.h) as the report and the workbench's
// comparison take it: its terms and its notes.

#include <string>

#include "report/report_input.h"

namespace imucal::report {

/// Throws io::InputError for what io::readTermsFile refuses.
DiscreteInput readDiscreteInput(const std::string& path);

}  // namespace imucal::report
