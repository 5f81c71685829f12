// The result: the 21 terms in display units with sigma, observability and status,
// under it the observability plot; then the estimate plots of the six groups.
#include <QPainter>

#include "imucal/widgets/display_text.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/observability_plot.h"
#include "report/plot_labels.h"
#include "report/report_sections.h"
#include "report/report_text.h"
#include "report/report_verdict.h"

namespace imucal::report {

namespace {

constexpr double kPlotGapMm = 4.0;

std::vector<TableColumn> resultColumns(bool truth) {
  const Qt::Alignment right = Qt::AlignRight, left = Qt::AlignLeft;
  std::vector<TableColumn> columns = {{Report::tr("Term"), 12, left},         {Report::tr("Unit"), 12, left},
                                      {Report::tr("Estimate"), 21, right},    {Report::tr("1σ"), 17, right},
                                      {Report::tr("Observability"), 25, right}, {Report::tr("Predicted"), 19, right},
                                      {Report::tr("Status"), 25, left}};
  if (truth) {
    columns.push_back({Report::tr("Truth"), 22, right});
    columns.push_back({Report::tr("Error/σ"), 15, right});
  }
  return columns;
}

std::vector<TableRow> resultRows(const ReportInput& input) {
  const CalibrationSnapshot& final = input.run.final;
  const QLocale& locale = input.locale;
  const PlanTarget target(input.spec);
  const TermVector degree = resultDegree(final.observability, input.stages.inflation);
  std::vector<TableRow> rows;
  for (int i = 0; i < input.spec.termCount(); ++i) {
    const TermStatus status = resultStatus(final.observability(i), input.stages.inflation, target.degree()(i));
    TableRow row;
    row.cells = {termName(i),
                 termUnitText(i),
                 termValueText(i, final.estimate(i), locale),
                 termValueText(i, final.sigma(i), locale),
                 observabilityText(degree(i), locale),
                 input.planPredicted ? observabilityText(input.plan.finalObservability(i), locale)
                                     : Report::tr("n/a"),
                 termStatusText(status)};
    if (input.truth) {
      row.cells.push_back(termValueText(i, (*input.truth)(i), locale));
      row.cells.push_back(widgets::fixedText((final.estimate(i) - (*input.truth)(i)) / final.sigma(i), 2, locale));
    }
    row.emphasised = status != TermStatus::AtTarget;
    rows.push_back(row);
  }
  return rows;
}

std::vector<double> rotationTimes(const CalibrationRun& run) {
  std::vector<double> times;
  for (const auto& turn : run.turns) times.push_back(turn.first);
  return times;
}

void paintPlot(ReportCanvas& canvas, widgets::ConvergencePlot& plot, double height) {
  canvas.block(height, [&plot](QPainter& painter, const QRectF& rect) { plot.renderTo(&painter, rect); });
}

}  // namespace

void paintResultPage(ReportCanvas& canvas, const ReportInput& input) {
  canvas.newPage();
  canvas.heading(Report::tr("Result"));
  canvas.paragraph(Report::tr("The 21 terms at the end of the run (t = %1), in display units; observability is the "
                              "degree sqrt(P0/P) the run reached, predicted the plan's; rows below target in bold "
                              "on grey.")
                       .arg(secondsText(input.run.final.t, input.locale)),
                   TextStyle::Small);
  canvas.skip(1.0);
  canvas.table(resultColumns(input.truth.has_value()), resultRows(input));

  widgets::SnapshotBuffer buffer;
  buffer.append(input.run.history);
  widgets::ObservabilityPlot plot(buffer);
  plot.setTarget(input.spec.plan.targetObservability);
  plot.setRotationTimes(rotationTimes(input.run));
  paintPlot(canvas, plot, canvas.remaining());
}

void paintEstimatePages(ReportCanvas& canvas, const ReportInput& input) {
  widgets::SnapshotBuffer buffer;
  buffer.append(input.run.history);
  const std::vector<double> rotations = rotationTimes(input.run);
  const std::vector<widgets::TermGroup> groups = widgets::termGroupsOf(input.spec.termCount());
  for (std::size_t k = 0; k < groups.size(); ++k) {
    if (k % 2 == 0) {
      canvas.newPage();
      canvas.heading(Report::tr("Convergence of the estimates"));
      canvas.paragraph(input.truth ? Report::tr("Estimates with their ±1σ band; the truth dashed.")
                                   : Report::tr("Estimates with their ±1σ band."),
                       TextStyle::Small);
    }
    widgets::EstimatePlot plot(buffer, groups[k]);
    if (input.truth) plot.setTruth(*input.truth);
    plot.setRotationTimes(rotations);
    labelCurveEnds(plot, input.run);
    const double height =
        k % 2 == 0 ? (canvas.remaining() - canvas.mm(kPlotGapMm)) / 2.0 : canvas.remaining();
    paintPlot(canvas, plot, height);
    canvas.skip(kPlotGapMm);
  }
}

}  // namespace imucal::report
