#include "workbench/session_report.h"

#include "imucal/calibration/unit_calibration.h"
#include "report/report_writer.h"

namespace imucal::workbench {

std::optional<StillPeriodNoise> sessionNoise(const SessionController& controller) {
  try {
    return firstStillNoise(controller.samples(), controller.session().spec());
  } catch (const CalibrationInputError&) {
    return std::nullopt;  // no still start: the calibration said so already
  }
}

report::ReportInput sessionReport(const SessionController& controller,
                                  const std::optional<report::DiscreteInput>& discrete) {
  const Session& session = controller.session();
  report::ReportInput input;
  input.spec = session.spec();
  if (session.plan()) input.plan = *session.plan();
  input.logPath = session.logPath();  // a replay: the plan pages show the path made
  input.run = controller.result()->run;
  input.stages = stagesOf(*controller.result());
  input.discrete = discrete;
  input.truth = controller.truth();
  if (const std::optional<StillPeriodNoise> noise = sessionNoise(controller)) {
    input.noise = noise->report;
    input.noiseOf.stillPeriod = std::make_pair(noise->still.startTime, noise->still.endTime);
  }
  input.date = QDateTime::currentDateTime();
  const bool partial = controller.resultIsPartial();
  if (partial)
    input.title = SessionController::tr("IMU calibration report, partial: the session was stopped at %1 s")
                      .arg(session.time(), 0, 'f', 0);
  const QString folder = controller.folder();
  if (!folder.isEmpty()) {
    input.specSource = sessionFile(folder, session_files::kSpec);
    input.planSource = sessionFile(folder, session_files::kPlan);
    input.resultSource = sessionFile(folder, partial ? session_files::kPartialResult : session_files::kResult);
    input.logSource = sessionFile(folder, session_files::kLog);
  }
  return input;
}

int writeSessionReport(const SessionController& controller, const std::optional<report::DiscreteInput>& discrete,
                       const QString& path) {
  return report::writeReportPdf(sessionReport(controller, discrete), path);
}

int writeFolderReport(const SessionController& controller) {
  if (!controller.recording()) return 0;
  return writeSessionReport(controller, std::nullopt, sessionFile(controller.folder(), session_files::kReport));
}

}  // namespace imucal::workbench
