#pragma once
// The PDF report of the session a controller holds (DESIGN.md section 10): its spec,
// plan, result (marked partial when the session was stopped early), noise and truth, and a
// discrete calibration when one was loaded for the comparison. The workbench's export and the headless run both write it.

#include <QString>
#include <optional>

#include "imucal/calibration/first_still_noise.h"
#include "report/report_input.h"
#include "workbench/session_controller.h"

namespace imucal::workbench {

/// The noise of the session's first still period (its samples with its spec), for the
/// Noise tab and the report's noise page; none where the samples have no still start.
std::optional<StillPeriodNoise> sessionNoise(const SessionController& controller);

/// Needs a finished session (controller.result()).
report::ReportInput sessionReport(const SessionController& controller,
                                  const std::optional<report::DiscreteInput>& discrete);

/// Writes it to `path`; returns the page count. Throws io::InputError.
int writeSessionReport(const SessionController& controller, const std::optional<report::DiscreteInput>& discrete,
                       const QString& path);

/// Writes report.pdf into the session's folder, as every recorded session does when it
/// ends (the window's and the headless run's); returns the page count, 0 when the
/// session writes no folder (a replay leaves the saved folder as it was). Throws
/// io::InputError.
int writeFolderReport(const SessionController& controller);

}  // namespace imucal::workbench
