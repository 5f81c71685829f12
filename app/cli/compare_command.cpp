// imucal compare --system R.json [--discrete D.json] [--multipos M.json] [--truth T.json]
#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/discrete/comparison.h"
#include "imucal/io/terms_json.h"

namespace imucal::cli {

namespace {

TermEstimates estimatesOf(const io::TermsFile& file) { return {file.value, file.sigma}; }

/// One discrete method against the system-level result.
struct Method {
  const char* name;   ///< column heading
  const char* error;  ///< heading of its error against the truth
  std::vector<ComparisonRow> rows;
};

/// The comparison in the layout of the paper's Table 5 (term, each discrete method,
/// system-level, difference), each with its 1-sigma; with the truth, each method's error
/// in sigmas. With two discrete methods, both differences.
void printComparison(const std::vector<Method>& methods) {
  const bool truth = methods.front().rows.front().truth.has_value();
  std::printf("\n  term   unit  ");
  for (const Method& m : methods) std::printf(" %11s %9s", m.name, "1-sigma");
  std::printf(" %11s %9s", "system", "1-sigma");
  for (const Method& m : methods) std::printf(" %11s %9s", methods.size() == 1 ? "difference" : m.name, "1-sigma");
  if (truth) {
    std::printf(" %11s", "truth");
    for (const Method& m : methods) std::printf(" %9s", m.error);
    std::printf(" %9s", "sys. err");
  }
  std::printf("\n");
  int flagged = 0;
  const std::vector<ComparisonRow>& first = methods.front().rows;
  for (std::size_t r = 0; r < first.size(); ++r) {
    const units::Unit& unit = termDisplayUnit(first[r].term);
    const auto show = [&unit](double si) { return units::fromSi(si, unit); };
    std::printf("  %-5s  %-6s", std::string(kTermNames[first[r].term]).c_str(), std::string(unit.symbol).c_str());
    for (const Method& m : methods) std::printf(" %11.3f %9.3f", show(m.rows[r].discrete), show(m.rows[r].discreteSigma));
    std::printf(" %11.3f %9.3f", show(first[r].system), show(first[r].systemSigma));
    bool beyond = false;
    for (const Method& m : methods) {
      std::printf(" %11.3f %9.3f", show(m.rows[r].difference), show(m.rows[r].differenceSigma));
      beyond = beyond || m.rows[r].beyondThreeSigma();
    }
    if (truth) {
      std::printf(" %11.3f", show(*first[r].truth));
      for (const Method& m : methods)
        std::printf(" %+8.2fs", (m.rows[r].discrete - *m.rows[r].truth) / m.rows[r].discreteSigma);
      std::printf(" %+8.2fs", (first[r].system - *first[r].truth) / first[r].systemSigma);
    }
    if (beyond) ++flagged;
    std::printf("%s\n", beyond ? "  *" : "");
  }
  std::printf(methods.size() == 1 ? "\n  difference = system - discrete; its sigma treats the two as independent.\n"
                                  : "\n  the second group of columns: system minus each method; their sigmas treat "
                                    "the two as independent.\n");
  if (truth) std::printf("  the errors: each method's error against the truth, in its own sigmas.\n");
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
    parser.addOption({QStringLiteral("multipos"),
                      QStringLiteral("Multi-position result ('imucal multipos'): a third column."),
                      QStringLiteral("M.json")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': also each method's error."),
                      QStringLiteral("T.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal compare"),
                          QStringLiteral("Compares a system-level calibration with a six-position and/or a "
                                         "multi-position one term by term, as in the paper's Table 5.")))
      return int(kDone);
    const io::TermsFile system = io::readTermsFile(requiredValue(parser, QStringLiteral("system")));
    if (!parser.isSet(QStringLiteral("discrete")) && !parser.isSet(QStringLiteral("multipos")))
      throw UsageError("give --discrete, --multipos or both");
    const std::optional<TermVector> truth = truthOption(parser);
    std::vector<Method> methods;
    std::string compared;
    if (parser.isSet(QStringLiteral("discrete"))) {
      const std::string path = parser.value(QStringLiteral("discrete")).toStdString();
      methods.push_back({"discrete", "disc. err",
                         compareCalibrations(estimatesOf(system), estimatesOf(io::readTermsFile(path)), truth)});
      compared += ", discrete " + path;
    }
    if (parser.isSet(QStringLiteral("multipos"))) {
      const std::string path = parser.value(QStringLiteral("multipos")).toStdString();
      methods.push_back({"multipos", "mp. err",
                         compareCalibrations(estimatesOf(system), estimatesOf(io::readTermsFile(path)), truth)});
      compared += ", multi-position " + path;
    }
    std::printf("imucal compare: system %s%s\n", parser.value(QStringLiteral("system")).toLocal8Bit().constData(),
                compared.c_str());
    printComparison(methods);
    return int(kDone);
  });
}

}  // namespace imucal::cli
