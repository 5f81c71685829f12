// imucal compare --system R.json --discrete D.json [--truth T.json]
#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/comparison.h"
#include "imucal/io/terms_json.h"

namespace imucal::cli {

namespace {

TermEstimates estimatesOf(const io::TermsFile& file) { return {file.value, file.sigma}; }

/// The comparison in the layout of the paper's Table 5 (term, discrete, system-level,
/// difference), each with its 1-sigma; with the truth, each method's error in sigmas.
void printComparison(const std::vector<ComparisonRow>& rows) {
  const bool truth = rows.front().truth.has_value();
  std::printf("\n  term   unit    %11s %9s %11s %9s %11s %9s", "discrete", "1-sigma", "system", "1-sigma",
              "difference", "1-sigma");
  if (truth) std::printf(" %11s %9s %9s", "truth", "disc. err", "sys. err");
  std::printf("\n");
  int flagged = 0;
  for (const ComparisonRow& row : rows) {
    const units::Unit& unit = termDisplayUnit(row.term);
    const auto show = [&unit](double si) { return units::fromSi(si, unit); };
    std::printf("  %-5s  %-6s  %11.3f %9.3f %11.3f %9.3f %11.3f %9.3f", std::string(kTermNames[row.term]).c_str(),
                std::string(unit.symbol).c_str(), show(row.discrete), show(row.discreteSigma), show(row.system),
                show(row.systemSigma), show(row.difference), show(row.differenceSigma));
    if (truth)
      std::printf(" %11.3f %+8.2fs %+8.2fs", show(*row.truth), (row.discrete - *row.truth) / row.discreteSigma,
                  (row.system - *row.truth) / row.systemSigma);
    if (row.beyondThreeSigma()) ++flagged;
    std::printf("%s\n", row.beyondThreeSigma() ? "  *" : "");
  }
  std::printf("\n  difference = system - discrete; its sigma treats the two as independent.\n");
  if (truth) std::printf("  disc. err, sys. err: each method's error against the truth, in its own sigmas.\n");
  std::printf("  %d term%s differ%s by more than 3 sigma%s\n", flagged, flagged == 1 ? "" : "s",
              flagged == 1 ? "s" : "", flagged ? " (marked *)" : "");
}

}  // namespace

int runCompare(const QStringList& arguments) {
  return runGuarded("compare", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("system"), QStringLiteral("System-level result ('imucal calibrate')."),
                      QStringLiteral("R.json")});
    parser.addOption({QStringLiteral("discrete"), QStringLiteral("Discrete result ('imucal sixpos')."),
                      QStringLiteral("D.json")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': also each method's error."),
                      QStringLiteral("T.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal compare"),
                          QStringLiteral("Compares a system-level and a six-position calibration term by "
                                         "term, as in the paper's Table 5.")))
      return int(kDone);
    const io::TermsFile system = io::readTermsFile(requiredValue(parser, QStringLiteral("system")));
    const io::TermsFile discrete = io::readTermsFile(requiredValue(parser, QStringLiteral("discrete")));
    const std::optional<TermVector> truth = truthOption(parser);
    std::printf("imucal compare: system %s, discrete %s\n", parser.value(QStringLiteral("system")).toLocal8Bit().constData(),
                parser.value(QStringLiteral("discrete")).toLocal8Bit().constData());
    printComparison(compareCalibrations(estimatesOf(system), estimatesOf(discrete), truth));
    return int(kDone);
  });
}

}  // namespace imucal::cli
