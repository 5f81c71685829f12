#pragma once
// The PDF report of the session a controller holds (DESIGN.md section 10): its spec,
// plan, result and truth, and a discrete calibration when one was loaded for the
// comparison. The workbench's export and the headless run both write it.

#include <QString>
#include <optional>

#include "report/report_input.h"
#include "workbench/session_controller.h"

namespace imucal::workbench {

/// Needs a finished session (controller.result()).
report::ReportInput sessionReport(const SessionController& controller,
                                  const std::optional<report::DiscreteInput>& discrete);

/// Writes it to `path`; returns the page count. Throws io::InputError.
int writeSessionReport(const SessionController& controller, const std::optional<report::DiscreteInput>& discrete,
                       const QString& path);

}  // namespace imucal::workbench
