#pragma once
// The workbench's export of a session's calibration in other software's files
// (io/calibration_export.h, README "Command line", `imucal export`): the save dialog's
// filters, one per format beside the report and the result file, and the export itself.

#include <QString>
#include <QStringList>
#include <optional>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/calibration_export.h"

namespace imucal::workbench {

/// The dialog's filters for the four formats ("Kalibr / OpenVINS imu yaml (*.yaml)", ...),
/// in io::exportFormats()' order.
QStringList calibrationExportFilters();
/// The format of one of those filters; none for any other (the report, the result file).
std::optional<io::ExportFormat> calibrationExportFormat(const QString& filter);

/// Writes `calibration` (its spec's noise and rate for kalibr) as `format` at `path`
/// (imutk: two files named after it); returns the paths written. Throws io::InputError
/// where a term is not observable in the session's log (the command line's
/// --allow-unobservable writes it anyway) or the format cannot hold the terms.
QStringList writeCalibrationExport(const UnitCalibration& calibration, io::ExportFormat format, const QString& path,
                                   const QString& source);

}  // namespace imucal::workbench
