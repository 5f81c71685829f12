// imucal analyze --spec S.json (PATH | --log LOG.csv) --out A.json
#include <QCommandLineParser>
#include <cmath>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/term_table.h"
#include "imucal/plan/coarse_coverage.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/coarse/multi_position.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/plan/log_path.h"

namespace imucal::cli {

namespace {

/// The path a log took, a line per motion: when, how far about what, and the pose after.
void printLogPath(const LogPath& path) {
  std::printf("  the filter starts at t = %.2f s; still %.1f s\n", path.startTime, path.initialStill);
  for (std::size_t i = 0; i < path.motions.size(); ++i) {
    const LogMotion& m = path.motions[i];
    const std::string axis = m.aboutBodyAxis() ? "about " + m.nearestAxis.name()
                                               : "about an oblique axis (" + std::to_string(std::lround(
                                                     m.axisTilt / units::kDeg)) + " deg from " + m.nearestAxis.name() + ")";
    std::printf("  %4zu  at %7.2f s  %4.0f deg %s in %.1f s, then %s down%s for %.1f s\n", i + 1, m.start,
                m.angle / units::kDeg, axis.c_str(), m.end - m.start, m.downAfter.name().c_str(),
                m.onFace ? "" : " (a free pose)", m.rest);
  }
  std::printf("\n");
}

}  // namespace

int runAnalyze(const QStringList& arguments) {
  return runGuarded("analyze", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    addPathOptions(parser);
    parser.addOption({QStringLiteral("log"),
                      QStringLiteral("A recorded log: the path its unit took, from the filter's start (the first "
                                     "still period of filter.start_still_s); CSV, or a ROS 2 bag (.db3)."),
                      QStringLiteral("LOG")});
    addTopicOption(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The analysis to write (JSON)."), QStringLiteral("A.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal analyze"),
                          QStringLiteral("Predicts the observability degree and sigma of the 21 terms (30 with "
                                         "gyro.g_sensitivity_deg_s_g) along a path, or along the path a recorded log's unit "
                                         "took (--log), from the filter's covariance alone.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    const SensorSpec spec = io::readSensorSpec(specPath);
    if (parser.isSet(QStringLiteral("log"))) {
      if (parser.isSet(QStringLiteral("plan")) || parser.isSet(QStringLiteral("path")) ||
          parser.isSet(QStringLiteral("rotations")))
        throw UsageError("give exactly one of --plan, --path, --rotations and --log");
      const std::string logPath = parser.value(QStringLiteral("log")).toStdString();
      const io::ImuLog log = readLogOption(parser, logPath, spec);
      printLogWarnings("analyze", logPath, log.warnings);
      LogPath path;
      try {
        path = imucal::logPath(log.samples, spec);
      } catch (const CalibrationInputError& e) {
        throw io::InputError(logPath, 0, "", e.what());
      }
      const LogPathAnalysis analysis = analyzeLogPath(path, spec);
      io::writeAnalysisFile(outPath, analysis.end, "log " + logPath);
      std::printf("imucal analyze: %s along the path of %s: %zu motions, %.1f s -> %s\n\n", spec.name.c_str(),
                  logPath.c_str(), path.motions.size(), path.duration(), outPath.c_str());
      printLogPath(path);
      printTermTable(spec, analysis.end.observability, analysis.end.sigma);
      return int(kDone);
    }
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
