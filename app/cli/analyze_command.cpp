// imucal analyze --spec S.json PATH --out A.json
#include <QCommandLineParser>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/term_table.h"
#include "imucal/plan/coarse_coverage.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/sensor_spec_json.h"

namespace imucal::cli {

int runAnalyze(const QStringList& arguments) {
  return runGuarded("analyze", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    addPathOptions(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The analysis to write (JSON)."), QStringLiteral("A.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal analyze"),
                          QStringLiteral("Predicts the observability degree and sigma of the 21 terms (30 with "
                                         "gyro.g_sensitivity_deg_s_g) along a path, from the filter's covariance alone.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    const SensorSpec spec = io::readSensorSpec(specPath);
    const RotationSequence path = pathFromOptions(parser, spec);
    const PathAnalysis analysis = analyzePath(path, spec);
    io::writeAnalysisFile(outPath, analysis, path.name);

    std::printf("imucal analyze: %s along %s: %zu turns, %.1f s -> %s\n\n", spec.name.c_str(), path.name.c_str(),
                path.turns.size(), analysis.totalTime, outPath.c_str());
    printTermTable(spec, analysis.observability, analysis.sigma);
    // What the prediction assumes: a filter in its linear range, which a wide prior
    // reaches only through the coarse stage.
    const std::vector<std::string> coarse = coarseCoverageProblems(path, spec);
    for (const std::string& problem : coarse)
      std::fprintf(stderr, "imucal analyze: warning: the coarse stage cannot run on this path: %s; the prediction "
                           "holds only for a filter in its linear range\n", problem.c_str());
    if (coarseStageNeeded(spec) && coarse.empty())
      std::printf("  the coarse stage the spec's prior needs can run: a still pose on every face\n");
    return int(kDone);
  });
}

}  // namespace imucal::cli
