#pragma once
// The calibration report as a PDF (DESIGN.md section 10): A4, a page number on every
// page, vector graphics throughout, readable in grey. Needs a QApplication (the plots
// are Qwt widgets rendered off screen).

#include <QString>

#include "report/report_input.h"

namespace imucal::report {

/// Writes the report to `path` atomically (io::writeFileAtomically): the file appears
/// only when complete. Returns its page count. Throws io::WriteError (the path and the
/// reason) when it cannot be written.
int writeReportPdf(const ReportInput& input, const QString& path);

}  // namespace imucal::report
