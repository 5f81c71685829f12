// The first page: what was calibrated, where and when, from which files, the verdict
// and the spec the run used.
#include <QPainter>
#include <QStringList>

#include "imucal/io/calibration_result_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/spec_fields.h"
#include "report/report_sections.h"
#include "report/report_text.h"
#include "report/report_verdict.h"

namespace imucal::report {

namespace {

/// "Kgzy (6.2), Kazy (4.0)": terms with their observability degree.
QString termList(const std::vector<int>& terms, const TermVector& observability, const QLocale& locale) {
  QStringList names;
  for (const int i : terms) names << Report::tr("%1 (%2)").arg(termName(i), observabilityText(observability(i), locale));
  return names.join(QStringLiteral(", "));
}

/// The verdict's headline and its details.
QStringList verdictLines(const ReportInput& input) {
  const TermVector o = resultDegree(input.run.final.observability, input.stages.inflation);
  const Verdict verdict = resultVerdict(input.run.final.observability, input.stages.inflation, PlanTarget(input.spec));
  QStringList lines;
  if (input.stages.mismatch())
    lines << Report::tr("Model mismatch: the data do not fit the error model; every sigma is inflated by %1.")
                 .arg(widgets::fixedText(input.stages.inflation, 2, input.locale));
  if (input.run.failed)
    lines << Report::tr("Verdict: the filter diverged; the estimates are not trustworthy.");
  else if (!input.stages.converged)
    lines << Report::tr("Verdict: not converged; the filter passes reached no fixed point (the last moved a term by "
                        "%1 σ), and the sigmas do not count what a further pass would move.")
                 .arg(widgets::fixedText(input.stages.lastChange, 2, input.locale));
  else if (verdict.reached())
    lines << Report::tr("Verdict: every term reached its target.");
  else
    lines << Report::tr("Verdict: target not reached; %1 of %2 terms reached their target.")
                 .arg(verdict.atTarget.size())
                 .arg(input.spec.termCount());
  if (!verdict.belowTarget.empty())
    lines << Report::tr("Below target: %1.").arg(termList(verdict.belowTarget, o, input.locale));
  if (!verdict.notObservable.empty())
    lines << Report::tr("Not observable (degree below %1): %2.")
                 .arg(widgets::significantText(io::kNotObservableBelow, 2, input.locale),
                      termList(verdict.notObservable, input.run.final.observability, input.locale));
  for (const std::string& finding : input.stages.findings) lines << QString::fromStdString(finding) + QLatin1Char('.');
  return lines;
}

/// The verdict in a ruled box, the headline larger.
void paintVerdict(ReportCanvas& canvas, const ReportInput& input) {
  const QStringList lines = verdictLines(input);
  const double top = canvas.y();
  canvas.skip(2.5);
  canvas.paragraph(lines.front(), TextStyle::Heading, 3.0);
  for (const QString& line : lines.mid(1)) canvas.paragraph(line, TextStyle::Body, 3.0);
  canvas.skip(2.5);
  QPainter& painter = canvas.painter();
  painter.save();
  painter.setPen(QPen(QColor(20, 20, 20), canvas.mm(0.6)));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(QRectF(canvas.body().left(), top, canvas.body().width(), canvas.y() - top));
  painter.restore();
  canvas.skip(4.0);
}

/// How long the log ran, the turns seen against those planned, and what the filter said.
void paintRun(ReportCanvas& canvas, const ReportInput& input) {
  const CalibrationRun& run = input.run;
  int warnings = reportWarnings(input).count(), errors = 0;
  for (const FilterEvent& e : run.events) {
    if (e.severity == FilterEvent::Severity::Warning) ++warnings;
    if (e.severity == FilterEvent::Severity::Error) ++errors;
  }
  const double start = run.history.empty() ? 0.0 : run.history.front().t;
  const int planned = static_cast<int>(input.plan.steps.size()), seen = static_cast<int>(run.turns.size());
  const QString path =
      input.logPath ? Report::tr("%1 in the log's path").arg(planned) : Report::tr("%1 planned").arg(planned);
  canvas.paragraph(Report::tr("Run: %1 of log from t = %2; %3, %4; %5 and %6 (last page).")
                       .arg(secondsText(run.final.t - start, input.locale), secondsText(start, input.locale),
                            widgets::countText(seen, Report::tr("%1 turn seen"), Report::tr("%1 turns seen")), path,
                            widgets::countText(warnings, Report::tr("%1 warning"), Report::tr("%1 warnings")),
                            widgets::countText(errors, Report::tr("%1 error"), Report::tr("%1 errors"))));
}

/// The stages: coarse stage, filter passes, the fixed point.
void paintStages(ReportCanvas& canvas, const ReportInput& input) {
  const CalibrationStages& s = input.stages;
  const QString coarse = s.coarse == "gravity norm"   ? Report::tr("coarse stage from the gravity norm of the still poses")
                         : s.coarse == "face vectors" ? Report::tr("coarse stage from the still poses on the six faces")
                         : s.coarse == "skipped"      ? Report::tr("coarse stage skipped (see the last page)")
                                                      : Report::tr("no coarse stage (the prior is within the filter's "
                                                                   "linear range)");
  const QString count = widgets::countText(s.passes, Report::tr("%1 filter pass"), Report::tr("%1 filter passes"));
  const QString passes =
      s.converged ? Report::tr("%1 to the fixed point (the last moved no term by more than %2 σ)")
                        .arg(count, widgets::fixedText(s.lastChange, 2, input.locale))
                  : Report::tr("%1, no fixed point (the last moved a term by %2 σ)")
                        .arg(count, widgets::fixedText(s.lastChange, 2, input.locale));
  canvas.paragraph(Report::tr("Calibration: %1; %2.").arg(coarse, passes));
}

void paintSources(ReportCanvas& canvas, const ReportInput& input) {
  const std::pair<QString, QString> sources[] = {
      {Report::tr("Spec"), input.specSource},          {Report::tr("Plan"), input.planSource},
      {Report::tr("Log"), input.logSource},            {Report::tr("Result"), input.resultSource},
      {Report::tr("Discrete result"), input.discreteSource},
      {Report::tr("Multi-position result"), input.multiPositionSource},
      {Report::tr("Noise"), input.noiseSource}};
  for (const auto& [what, source] : sources)
    if (!source.isEmpty()) canvas.paragraph(Report::tr("%1: %2").arg(what, source), TextStyle::Small);
}

/// The spec as the panel shows it, a paragraph per group.
void paintSpec(ReportCanvas& canvas, const ReportInput& input) {
  canvas.heading(Report::tr("Sensor spec"));
  const std::vector<widgets::SpecField>& fields = widgets::specFields();
  for (std::size_t k = 0; k < fields.size();) {
    const widgets::SpecGroup group = fields[k].group;
    QStringList entries;
    for (; k < fields.size() && fields[k].group == group; ++k) {
      const widgets::SpecField& field = fields[k];
      const QString label = QCoreApplication::translate("imucal::widgets::SpecPanel", field.label);
      entries << Report::tr("%1 %2").arg(label, widgets::specValueText(field, input.spec, input.locale));
    }
    canvas.paragraph(QCoreApplication::translate("imucal::widgets::SpecPanel", widgets::specGroupTitle(group)),
                     TextStyle::TableHeader);
    canvas.paragraph(entries.join(QStringLiteral(";  ")), TextStyle::Body, 4.0);
    canvas.skip(1.5);
  }
}

}  // namespace

QString reportTitle(const ReportInput& input) {
  return input.title.isEmpty() ? Report::tr("IMU calibration report") : input.title;
}

void paintTitlePage(ReportCanvas& canvas, const ReportInput& input) {
  canvas.paragraph(reportTitle(input), TextStyle::Title);
  canvas.skip(3.0);
  const SensorSpec& spec = input.spec;
  canvas.paragraph(Report::tr("Sensor: %1").arg(QString::fromStdString(spec.name)));
  canvas.paragraph(Report::tr("Date: %1").arg(input.locale.toString(input.date, QStringLiteral("yyyy-MM-dd HH:mm"))));
  canvas.paragraph(Report::tr("Site: latitude %1°, height %2 m; heading of body x at the start %3° (from north "
                              "towards east)")
                       .arg(widgets::fixedText(spec.site.latitude / units::kDeg, 4, input.locale),
                            widgets::fixedText(spec.site.height, 1, input.locale),
                            widgets::fixedText(spec.site.heading / units::kDeg, 1, input.locale)));
  paintRun(canvas, input);
  paintStages(canvas, input);
  paintSources(canvas, input);
  canvas.skip(4.0);
  paintVerdict(canvas, input);
  paintSpec(canvas, input);
}

}  // namespace imucal::report
