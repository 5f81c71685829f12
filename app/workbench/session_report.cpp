#include "workbench/session_report.h"

#include "report/report_writer.h"

namespace imucal::workbench {

report::ReportInput sessionReport(const SessionController& controller,
                                  const std::optional<report::DiscreteInput>& discrete) {
  const Session& session = controller.session();
  report::ReportInput input;
  input.spec = session.spec();
  if (session.plan()) input.plan = *session.plan();
  input.run = controller.result()->run;
  input.stages = stagesOf(*controller.result());
  input.discrete = discrete;
  input.truth = controller.truth();
  input.date = QDateTime::currentDateTime();
  const QString folder = controller.folder();
  if (!folder.isEmpty()) {
    input.specSource = sessionFile(folder, session_files::kSpec);
    input.planSource = sessionFile(folder, session_files::kPlan);
    input.resultSource = sessionFile(folder, session_files::kResult);
    input.logSource = sessionFile(folder, session_files::kLog);
  }
  return input;
}

int writeSessionReport(const SessionController& controller, const std::optional<report::DiscreteInput>& discrete,
                       const QString& path) {
  return report::writeReportPdf(sessionReport(controller, discrete), path);
}

}  // namespace imucal::workbench
