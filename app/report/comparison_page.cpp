// The system-level result beside the discrete (six-position) one, in the layout of the
// paper's Table 5: each value with its 1-sigma, their difference with its sigma, and
// the truth of a simulation.
#include "imucal/comparison.h"
#include "report/report_sections.h"
#include "report/report_text.h"

namespace imucal::report {

namespace {

std::vector<TableColumn> comparisonColumns(bool truth) {
  const Qt::Alignment right = Qt::AlignRight, left = Qt::AlignLeft;
  std::vector<TableColumn> columns = {
      {Report::tr("Term"), 13, left},      {Report::tr("Unit"), 13, left},
      {Report::tr("Discrete"), 20, right}, {Report::tr("1σ"), 16, right},
      {Report::tr("System"), 20, right},   {Report::tr("1σ"), 16, right},
      {Report::tr("Difference"), 22, right}, {Report::tr("1σ"), 16, right}};
  if (truth) columns.push_back({Report::tr("Truth"), 20, right});
  columns.push_back({Report::tr("> 3σ"), 10, Qt::AlignHCenter});
  return columns;
}

std::vector<TableRow> comparisonRows(const std::vector<ComparisonRow>& comparison, const QLocale& locale) {
  std::vector<TableRow> rows;
  for (const ComparisonRow& c : comparison) {
    const auto value = [&](double si) { return termValueText(c.term, si, locale); };
    TableRow row;
    row.cells = {termName(c.term),      termUnitText(c.term),     value(c.discrete),   value(c.discreteSigma),
                 value(c.system),       value(c.systemSigma),     value(c.difference), value(c.differenceSigma)};
    if (c.truth) row.cells.push_back(value(*c.truth));
    row.emphasised = c.beyondThreeSigma();
    row.cells.push_back(row.emphasised ? Report::tr("yes") : QString());
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

void paintComparisonPage(ReportCanvas& canvas, const ReportInput& input) {
  if (!input.discrete) return;
  canvas.newPage();
  canvas.heading(Report::tr("Comparison with the six-position calibration"));
  const std::vector<ComparisonRow> comparison =
      compareCalibrations({input.run.final.estimate, input.run.final.sigma}, input.discrete->terms, input.truth);
  canvas.paragraph(Report::tr("As in the paper's Table 5: the discrete and the system-level estimate with their 1σ, "
                              "and the difference system minus discrete; its sigma treats the two as independent. "
                              "Rows whose difference exceeds 3σ are bold on grey and marked."),
                   TextStyle::Small);
  canvas.skip(1.0);
  canvas.table(comparisonColumns(input.truth.has_value()), comparisonRows(comparison, input.locale));
}

}  // namespace imucal::report
