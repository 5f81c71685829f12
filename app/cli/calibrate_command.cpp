// imucal calibrate --spec S.json --log LOG.csv --out R.json [--start S]
#include <QCommandLineParser>
#include <cstdio>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"
#include "imucal/signal/log_checks.h"

namespace imucal::cli {

namespace {

/// The result table in display units, each term with what the log says about it, judged
/// at its inflated sigma as the result file's status (io::resultStatus); with a truth
/// file (a simulated log), the truth, the relative error and the error in sigmas as in
/// the paper's Table 2.
void printResult(const CalibrationRun& run, double inflation, const SensorSpec& spec,
                 const std::optional<TermVector>& truth) {
  std::printf("\n  term   %12s %10s  %-7s %6s", "estimate", "1-sigma", "unit", "obs");
  if (truth) std::printf(" %12s %9s %8s", "truth", "rel. err", "err/sig");
  std::printf("\n");
  const PlanTarget target(spec);
  const TermVector degree = io::resultDegree(run.final.observability, inflation);
  for (int i = 0; i < spec.termCount(); ++i) {
    const units::Unit& unit = termDisplayUnit(i);
    const double o = degree(i);
    const io::TermStatus status = io::resultStatus(run.final.observability(i), inflation, target.degree()(i));
    const char* verdict = status == io::TermStatus::AtTarget      ? ""
                          : status == io::TermStatus::BelowTarget ? "  below target"
                                                                  : "  NOT OBSERVABLE in this log: sigma stays near the prior";
    std::printf("  %-5s  %12.3f %10.3f  %-7s %6.1f", std::string(kTermNames[i]).c_str(),
                units::fromSi(run.final.estimate(i), unit), units::fromSi(run.final.sigma(i), unit),
                std::string(unit.symbol).c_str(), o);
    if (truth) {
      const double error = run.final.estimate(i) - (*truth)(i);
      std::printf(" %12.3f %8.2f%% %+8.2f", units::fromSi((*truth)(i), unit), 100.0 * error / std::abs((*truth)(i)),
                  error / run.final.sigma(i));
    }
    std::printf("%s\n", verdict);
  }
  if (inflation > 1.0)
    std::printf("\n  the model does not fit: each 1-sigma is the filter's times %.2f, and obs is the filter's "
                "degree over that\n",
                inflation);
  if (truth) {
    const int n = spec.termCount();
    const double nees = inSigmas(run.final.estimate - *truth, run.final.sigma).squaredNorm();
    std::printf("\n  sum of squared errors in sigmas: %.1f (%d expected for honest sigmas)\n", nees, n);
  }
}

}  // namespace

int runCalibrate(const QStringList& arguments) {
  return runGuarded("calibrate", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("log"), QStringLiteral("IMU log: CSV, or a ROS 2 bag (.db3)."), QStringLiteral("LOG")});
    addTopicOption(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The result to write (JSON)."), QStringLiteral("R.json")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': also print the errors."),
                      QStringLiteral("T.json")});
    parser.addOption({QStringLiteral("start"),
                      QStringLiteral("Skip the log before this time (s from its first sample), e.g. to "
                                     "start at a still period."),
                      QStringLiteral("S"), QStringLiteral("0")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal calibrate"),
                          QStringLiteral("Estimates the 21 error terms (30 with gyro.g_sensitivity_deg_s_g) with "
                                         "their 1-sigma from a hand calibration log (30-state system-level filter, "
                                         "39 with G).")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string logPath = requiredValue(parser, QStringLiteral("log"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    const double start = numberValue(parser, QStringLiteral("start"), false);

    const SensorSpec spec = io::readSensorSpec(specPath);
    const std::optional<TermVector> truth = truthOption(parser);
    io::ImuLog log = readLogOption(parser, logPath, spec);
    printLogWarnings("calibrate", logPath, log.warnings);
    printLogWarnings("calibrate", logPath, logWarnings(log.samples, spec, log.sampleRate));
    const double t0 = log.samples.front().t + start;
    std::vector<ImuSample> samples;
    for (const ImuSample& s : log.samples)
      if (s.t >= t0) samples.push_back(s);

    UnitCalibration calibration;
    try {
      calibration = calibrateUnit(samples, spec);
    } catch (const CalibrationInputError& e) {
      throw io::InputError(logPath, 0, "", e.what());
    }
    const CalibrationRun& run = calibration.run;
    std::printf("imucal calibrate: %s\n  %zu samples, %.1f s, %zu turns seen\n", logPath.c_str(), samples.size(),
                samples.back().t - samples.front().t, run.turns.size());
    for (const FilterEvent& e : run.events)
      std::fprintf(e.severity == FilterEvent::Severity::Info ? stdout : stderr, "%s%s\n",
                   e.severity == FilterEvent::Severity::Info ? "  " : "imucal calibrate: ", e.message.c_str());
    if (run.failed) {
      std::fprintf(stderr, "imucal calibrate: no result: the estimates are not trustworthy\n");
      return int(kJobFailed);
    }
    // The spec in force: with the model options the log decided (a G decided on adds nine terms).
    io::writeCalibrationResult(outPath, calibration, calibration.spec, logPath);
    std::printf("  result -> %s\n", outPath.c_str());
    const SensorSpec& inForce = calibration.spec;
    printResult(run, calibration.check.inflation, inForce, truth);
    const std::vector<int> unobservable = io::notObservableTerms(run.final.observability, inForce.termCount());
    if (!unobservable.empty())
      std::fprintf(stderr,
                   "imucal calibrate: warning: %zu of %d terms are not observable in this log (marked so in %s): "
                   "their estimates are the prior's guess, and 'imucal apply' refuses them without "
                   "--allow-unobservable\n",
                   unobservable.size(), inForce.termCount(), outPath.c_str());
    if (!calibration.converged) {
      std::fprintf(stderr, "imucal calibrate: not converged: %s holds the last pass's result, marked so\n",
                   outPath.c_str());
      return int(kNotConverged);
    }
    return int(kDone);
  });
}

}  // namespace imucal::cli
