// imucal plan --spec S.json [--method greedy|beam|shortest] [--beam-width K] [--lookahead D]
//             [--time-limit S] --out P.json
#include <QCommandLineParser>
#include <chrono>
#include <cstdio>
#include <limits>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "cli/term_table.h"
#include "imucal/io/input_error.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/plan/path_planner.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"

namespace imucal::cli {

namespace {

/// The term farthest from its target: its degree, the degree it needs, its name.
std::string weakestTerm(const PlanTarget& target, const TermVector& observability) {
  int weakest = 0;
  double share = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kTermCount; ++i)
    if (target.degree()(i) > 0.0 && observability(i) / target.degree()(i) < share) {
      share = observability(i) / target.degree()(i);
      weakest = i;
    }
  char text[64];
  std::snprintf(text, sizeof text, "%7.2f / %-6.1f %s", observability(weakest), target.degree()(weakest),
                std::string(kTermNames[weakest]).c_str());
  return text;
}

/// "greedy", "beam k=6 d=2", "shortest (from beam k=6 d=2, 60 s)".
std::string methodName(const PlanOptions& options) {
  const std::string beam = "beam k=" + std::to_string(options.beamWidth) + " d=" + std::to_string(options.lookahead);
  switch (options.method) {
    case PlanOptions::Method::Greedy: return "greedy";
    case PlanOptions::Method::Beam: return beam;
    case PlanOptions::Method::Shortest: break;
  }
  return "shortest (from " + beam + ", limit " + numberText(options.timeLimit, "%g") + " s)";
}

/// What the shortest search proved.
std::string proofText(const Plan& plan, std::size_t turns) {
  if (plan.fewestTurnsProved == int(turns)) return "proved the fewest turns";
  return "the time limit ran out: no plan of fewer than " + std::to_string(plan.fewestTurnsProved) +
         " turns reaches the target, " + std::to_string(turns) + " is the best found";
}

}  // namespace

int runPlan(const QStringList& arguments) {
  return runGuarded("plan", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("method"),
                      QStringLiteral("beam (the default: the best plan in about a second), greedy (the paper's), or "
                                     "shortest (the fewest turns, searched from the beam plan)."),
                      QStringLiteral("greedy|beam|shortest"), QStringLiteral("beam")});
    parser.addOption({QStringLiteral("beam-width"), QStringLiteral("Partial plans kept by beam search (k)."),
                      QStringLiteral("K"), QStringLiteral("6")});
    parser.addOption({QStringLiteral("lookahead"), QStringLiteral("Turns beam search looks ahead (d)."),
                      QStringLiteral("D"), QStringLiteral("2")});
    parser.addOption({QStringLiteral("time-limit"),
                      QStringLiteral("Seconds the search may take; greedy then gives its plan so far, beam search its best "
                                     "plan so far, the shortest search what it proved."),
                      QStringLiteral("S"), QStringLiteral("60")});
    parser.addOption({QStringLiteral("per-second"),
                      QStringLiteral("Weigh turns by observability gained per second of calibration time.")});
    parser.addOption({QStringLiteral("half-turns"), QStringLiteral("Also consider +/-180 deg turns.")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The plan to write (JSON)."), QStringLiteral("P.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal plan"),
                          QStringLiteral("Plans the hand-rotation sequence that makes the 21 error terms (30 with "
                                         "gyro.g_sensitivity_deg_s_g) observable fastest (DESIGN.md section 6).")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    PlanOptions options = defaultPlanOptions();
    const QString method = parser.value(QStringLiteral("method"));
    if (method == QLatin1String("greedy")) {
      options = PlanOptions{};
    } else if (method == QLatin1String("beam") || method == QLatin1String("shortest")) {
      options.method = method == QLatin1String("beam") ? PlanOptions::Method::Beam : PlanOptions::Method::Shortest;
      options.beamWidth = positiveValue(parser, QStringLiteral("beam-width"));
      options.lookahead = positiveValue(parser, QStringLiteral("lookahead"));
    } else {
      throw UsageError("--method must be greedy, beam or shortest, not '" + method.toStdString() + "'");
    }
    options.timeLimit = numberValue(parser, QStringLiteral("time-limit"), true);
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
    io::writePlanFile(outPath, plan, methodName(options));

    const PlanTarget target(spec);
    std::printf("imucal plan: %s, %s -> %s\n\n", spec.name.c_str(), methodName(options).c_str(), outPath.c_str());
    std::printf("  step  rotation             start (s)  duration (s)  down after  weakest term: degree / target\n");
    std::printf("     0  still                      0.0  %12.1f  %10s  %s\n", spec.plan.initialStill,
                downAxis(levelAttitude(spec.site.heading)).name().c_str(), "");
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      const PlannedStep& s = plan.steps[i];
      std::printf("  %4zu  %+4.0f deg about %s  %9.1f  %12.1f  %10s  %s\n", i + 1, s.turn.angle / units::kDeg,
                  s.turn.axis.name().c_str(), s.start, s.turn.duration() + s.turn.dwell, s.downAfter.name().c_str(),
                  weakestTerm(target, s.observability).c_str());
    }
    std::printf("        final still         %9.1f  %12.1f              %s\n", plan.totalTime - spec.plan.finalStill,
                spec.plan.finalStill, weakestTerm(target, plan.finalObservability).c_str());
    std::printf("\n  %zu turns, %.1f s in all; ended on %s; planned in %.3f s\n", plan.steps.size(), plan.totalTime,
                plan.termination.c_str(), seconds);
    if (options.method == PlanOptions::Method::Shortest) std::printf("  %s\n", proofText(plan, plan.steps.size()).c_str());
    const std::string shortfall = planShortfall(plan, spec);
    if (!shortfall.empty()) std::fprintf(stderr, "imucal plan: %s\n", shortfall.c_str());
    std::printf("\n");
    printTermTable(spec, plan.finalObservability, plan.finalSigma);
    return int(kDone);
  });
}

}  // namespace imucal::cli
