// imucal plan --spec S.json [--method greedy|beam] [--beam-width K] [--lookahead D] --out P.json
#include <QCommandLineParser>
#include <chrono>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/input_error.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/plan/path_planner.h"
#include "imucal/model/units.h"

namespace imucal::cli {

namespace {

std::string weakestTerm(const TermVector& observability, int termCount) {
  int i = 0;
  const double o = observability.head(termCount).minCoeff(&i);
  char text[64];
  std::snprintf(text, sizeof text, "%7.2f  %s", o, std::string(kTermNames[i]).c_str());
  return text;
}

}  // namespace

int runPlan(const QStringList& arguments) {
  return runGuarded("plan", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("method"), QStringLiteral("greedy (the paper's) or beam."),
                      QStringLiteral("greedy|beam"), QStringLiteral("greedy")});
    parser.addOption({QStringLiteral("beam-width"), QStringLiteral("Partial plans kept by beam search (k)."),
                      QStringLiteral("K"), QStringLiteral("6")});
    parser.addOption({QStringLiteral("lookahead"), QStringLiteral("Turns beam search looks ahead (d)."),
                      QStringLiteral("D"), QStringLiteral("2")});
    parser.addOption({QStringLiteral("per-second"),
                      QStringLiteral("Weigh turns by observability gained per second of calibration time.")});
    parser.addOption({QStringLiteral("half-turns"), QStringLiteral("Also consider +/-180 deg turns.")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The plan to write (JSON)."), QStringLiteral("P.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal plan"),
                          QStringLiteral("Plans the hand-rotation sequence that makes the 21 error terms "
                                         "observable fastest (DESIGN.md section 6).")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    PlanOptions options;
    const QString method = parser.value(QStringLiteral("method"));
    if (method == QLatin1String("beam")) {
      options.method = PlanOptions::Method::Beam;
      options.beamWidth = positiveValue(parser, QStringLiteral("beam-width"));
      options.lookahead = positiveValue(parser, QStringLiteral("lookahead"));
    } else if (method != QLatin1String("greedy")) {
      throw UsageError("--method must be greedy or beam, not '" + method.toStdString() + "'");
    }
    options.perSecond = parser.isSet(QStringLiteral("per-second"));
    options.halfTurns = parser.isSet(QStringLiteral("half-turns"));

    const SensorSpec spec = io::readSensorSpec(specPath);
    Plan plan;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      plan = planPath(spec, options);
    } catch (const PlanError& e) {
      throw io::InputError(specPath, 0, "", e.what());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string methodName = options.method == PlanOptions::Method::Greedy
                                       ? std::string("greedy")
                                       : "beam k=" + std::to_string(options.beamWidth) + " d=" + std::to_string(options.lookahead);
    io::writePlanFile(outPath, plan, methodName);

    std::printf("imucal plan: %s, %s -> %s\n\n", spec.name.c_str(), methodName.c_str(), outPath.c_str());
    std::printf("  step  rotation             start (s)  duration (s)  down after  smallest observability\n");
    std::printf("     0  still                      0.0  %12.1f  %10s  %s\n", spec.plan.initialStill,
                downAxis(levelAttitude(spec.site.heading)).name().c_str(), "");
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      const PlannedStep& s = plan.steps[i];
      std::printf("  %4zu  %+4.0f deg about %s  %9.1f  %12.1f  %10s  %s\n", i + 1, s.turn.angle / units::kDeg,
                  s.turn.axis.name().c_str(), s.start, s.turn.duration() + s.turn.dwell, s.downAfter.name().c_str(),
                  weakestTerm(s.observability, plan.termCount).c_str());
    }
    std::printf("        final still         %9.1f  %12.1f              %s\n", plan.totalTime - spec.plan.finalStill,
                spec.plan.finalStill, weakestTerm(plan.finalObservability, plan.termCount).c_str());
    std::printf("\n  %zu turns, %.1f s in all; ended on %s (target %.1f); planned in %.3f s\n", plan.steps.size(),
                plan.totalTime, plan.termination.c_str(), spec.plan.targetObservability, seconds);
    return int(kDone);
  });
}

}  // namespace imucal::cli
