#include "workbench/calibration_export_files.h"

#include <QCoreApplication>

#include "imucal/io/calibration_result_json.h"
#include "imucal/io/input_error.h"

namespace imucal::workbench {

namespace {

struct ExportFilter {
  io::ExportFormat format;
  const char* text;  ///< translated in the dialog's context
};

constexpr ExportFilter kFilters[] = {
    {io::ExportFormat::Kalibr, QT_TRANSLATE_NOOP("CalibrationExport", "Kalibr / OpenVINS imu yaml (*.yaml)")},
    {io::ExportFormat::ImuTk, QT_TRANSLATE_NOOP("CalibrationExport", "imu_tk calibration files (*.calib)")},
    {io::ExportFormat::ImucalJson,
     QT_TRANSLATE_NOOP("CalibrationExport", "mad-lab-fau/imucal Ferraris calibration (*.json)")},
    {io::ExportFormat::CHeader, QT_TRANSLATE_NOOP("CalibrationExport", "C header for firmware (*.h)")},
};

QString filterText(const ExportFilter& f) { return QCoreApplication::translate("CalibrationExport", f.text); }

}  // namespace

QStringList calibrationExportFilters() {
  QStringList filters;
  for (const ExportFilter& f : kFilters) filters << filterText(f);
  return filters;
}

std::optional<io::ExportFormat> calibrationExportFormat(const QString& filter) {
  for (const ExportFilter& f : kFilters)
    if (filter == filterText(f)) return f.format;
  return std::nullopt;
}

QStringList writeCalibrationExport(const UnitCalibration& calibration, io::ExportFormat format, const QString& path,
                                   const QString& source) {
  const std::vector<int> hidden =
      io::notObservableTerms(calibration.run.final.observability, calibration.spec.termCount());
  if (!hidden.empty())
    throw io::InputError(path.toStdString(), 0, "terms",
                         io::termNameList(hidden) + ": not observable in this session's log, so their estimates are not measurements "
                                 "(imucal export --allow-unobservable writes them anyway)");
  io::ExportContext context;
  context.source = source.toStdString();
  context.noise = io::kalibrNoiseOf(calibration.spec);
  QStringList written;
  for (const std::string& f : io::writeExportedCalibration(
           format, ErrorTerms::fromVector(calibration.run.final.estimate), context, path.toStdString()))
    written << QString::fromStdString(f);
  return written;
}

}  // namespace imucal::workbench
