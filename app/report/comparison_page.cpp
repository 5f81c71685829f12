// The system-level result beside the discrete ones, in the layout of the paper's
// Table 5: the six-position and (as a third column) the multi-position calibration,
// each value with its 1-sigma, the difference from the system-level one with its sigma
// where there is one discrete method, and the truth of a simulation.
#include <QStringList>

#include "imucal/discrete/comparison.h"
#include "report/report_sections.h"
#include "report/report_text.h"

namespace imucal::report {

namespace {

/// One discrete method against the system-level result.
struct Method {
  QString name;
  QString shortName;  ///< in the "> 3 sigma" column when there are two
  std::vector<ComparisonRow> rows;
};

std::vector<TableColumn> comparisonColumns(const std::vector<Method>& methods, bool truth) {
  const Qt::Alignment right = Qt::AlignRight, left = Qt::AlignLeft;
  std::vector<TableColumn> columns = {{Report::tr("Term"), 13, left}, {Report::tr("Unit"), 13, left}};
  const double width = methods.size() == 1 ? 20 : 18, sigmaWidth = methods.size() == 1 ? 16 : 14;
  for (const Method& m : methods) {
    columns.push_back({m.name, width, right});
    columns.push_back({Report::tr("1σ"), sigmaWidth, right});
  }
  columns.push_back({Report::tr("System"), width, right});
  columns.push_back({Report::tr("1σ"), sigmaWidth, right});
  if (methods.size() == 1) {
    columns.push_back({Report::tr("Difference"), 22, right});
    columns.push_back({Report::tr("1σ"), 16, right});
  }
  if (truth) columns.push_back({Report::tr("Truth"), width, right});
  columns.push_back({Report::tr("> 3σ"), methods.size() == 1 ? 10.0 : 14.0, Qt::AlignHCenter});
  return columns;
}

std::vector<TableRow> comparisonRows(const std::vector<Method>& methods, const QLocale& locale) {
  std::vector<TableRow> rows;
  for (std::size_t r = 0; r < methods.front().rows.size(); ++r) {
    const ComparisonRow& first = methods.front().rows[r];
    const auto value = [&](double si) { return termValueText(first.term, si, locale); };
    TableRow row;
    row.cells = {termName(first.term), termUnitText(first.term)};
    QStringList beyond;
    for (const Method& m : methods) {
      const ComparisonRow& c = m.rows[r];
      row.cells.push_back(value(c.discrete));
      row.cells.push_back(value(c.discreteSigma));
      if (c.beyondThreeSigma()) beyond << (methods.size() == 1 ? Report::tr("yes") : m.shortName);
    }
    row.cells.push_back(value(first.system));
    row.cells.push_back(value(first.systemSigma));
    if (methods.size() == 1) {
      row.cells.push_back(value(first.difference));
      row.cells.push_back(value(first.differenceSigma));
    }
    if (first.truth) row.cells.push_back(value(*first.truth));
    row.emphasised = !beyond.isEmpty();
    row.cells.push_back(beyond.join(QStringLiteral(", ")));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

void paintComparisonPage(ReportCanvas& canvas, const ReportInput& input) {
  const TermEstimates system{input.run.final.estimate, input.run.final.sigma};
  std::vector<Method> methods;
  if (input.discrete)
    methods.push_back({Report::tr("Six-pos."), Report::tr("6p"),
                       compareCalibrations(system, input.discrete->terms, input.truth)});
  if (input.multiPosition)
    methods.push_back({Report::tr("Multi-pos."), Report::tr("mp"),
                       compareCalibrations(system, input.multiPosition->terms, input.truth)});
  if (methods.empty()) return;
  canvas.newPage();
  canvas.heading(methods.size() == 1 && input.discrete ? Report::tr("Comparison with the six-position calibration")
                 : methods.size() == 1 ? Report::tr("Comparison with the multi-position calibration")
                                       : Report::tr("Comparison with the six-position and multi-position calibrations"));
  canvas.paragraph(methods.size() == 1
                       ? Report::tr("As in the paper's Table 5: the discrete and the system-level estimate with their "
                                    "1σ, and the difference system minus discrete; its sigma treats the two as "
                                    "independent. Rows whose difference exceeds 3σ are bold on grey and marked.")
                       : Report::tr("As in the paper's Table 5, with the multi-position calibration as a third "
                                    "column: each estimate with its 1σ. A row is bold on grey where the system-level "
                                    "estimate differs from one of the others by more than 3σ of the difference "
                                    "(the two taken as independent); the last column names which."),
                   TextStyle::Small);
  canvas.skip(1.0);
  canvas.table(comparisonColumns(methods, input.truth.has_value()), comparisonRows(methods, input.locale));
}

}  // namespace imucal::report
