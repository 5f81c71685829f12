// imucal multipos --spec S.json --log LOG.csv --out M.json [--truth T.json]
#include <QCommandLineParser>
#include <cstdio>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/multi_position_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/coarse/multi_position.h"

namespace imucal::cli {

namespace {

void printPoses(const MultiPositionResult& r) {
  std::printf("\n  pose     from       to  samples   |f| raw (m/s2)   rate scatter (deg/s)\n");
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const HeldPose& p = r.poses[i];
    std::printf("  %4zu  %7.2f  %7.2f  %7zu   %14.4f   %20.3f\n", i + 1, p.startTime, p.endTime, p.samples.size(),
                p.meanAccel.norm(), p.gyroNoise.maxCoeff() / units::kDeg);
  }
}

void printTerms(const MultiPositionResult& r, const std::optional<TermVector>& truth) {
  std::printf("\n  term   %12s %10s  %-7s %8s", "estimate", "1-sigma", "unit", "prior/s");
  if (truth) std::printf(" %12s %8s", "truth", "err/sig");
  std::printf("\n");
  for (int i = 0; i < termCountOf(*r.terms.sigma); ++i) {
    const units::Unit& unit = termDisplayUnit(i);
    const double sigma = (*r.terms.sigma)(i);
    std::printf("  %-5s  %12.3f %10.3f  %-7s %8.1f", std::string(kTermNames[i]).c_str(),
                units::fromSi(r.terms.value(i), unit), units::fromSi(sigma, unit), std::string(unit.symbol).c_str(),
                r.determination(i));
    if (truth)
      std::printf(" %12.3f %+8.2f", units::fromSi((*truth)(i), unit), (r.terms.value(i) - (*truth)(i)) / sigma);
    std::printf("\n");
  }
  if (truth) {
    const int n = termCountOf(*r.terms.sigma);
    const double sum = inSigmas(r.terms.value - *truth, *r.terms.sigma).squaredNorm();
    std::printf("\n  sum of squared errors in sigmas: %.1f (%d expected for honest sigmas)\n", sum, n);
  }
}

}  // namespace

int runMultiPosition(const QStringList& arguments) {
  return runGuarded("multipos", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("log"), QStringLiteral("IMU log: CSV, or a ROS 2 bag (.db3)."), QStringLiteral("LOG")});
    addTopicOption(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The result to write (JSON)."), QStringLiteral("M.json")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': also print the errors."),
                      QStringLiteral("T.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal multipos"),
                          QStringLiteral("Multi-position calibration (the coarse stage of 'calibrate'): "
                                         "accelerometer terms from the still poses (gravity norm over spread "
                                         "poses, or the face vectors where every face has a pose), gyro bias "
                                         "from the poses and the gyro matrix from the rotation between "
                                         "consecutive poses. Needs no heading and no turntable.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string logPath = requiredValue(parser, QStringLiteral("log"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));  // checked before the work
    const SensorSpec spec = io::readSensorSpec(specPath);
    const std::optional<TermVector> truth = truthOption(parser);
    const io::ImuLog log = readLogOption(parser, logPath, spec);
    printLogWarnings("multipos", logPath, log.warnings);

    MultiPositionResult result;
    try {
      result = multiPositionCalibration(log.samples, spec);
    } catch (const MultiPositionError& e) {
      throw io::InputError(logPath, 0, "", e.what());
    }
    const bool norm = result.accelMethod == AccelCoarseMethod::GravityNorm;
    std::printf("imucal multipos: %s\n  %zu samples, %.1f s; %zu still poses, %zu motions between them\n",
                logPath.c_str(), log.samples.size(), log.samples.back().t - log.samples.front().t,
                result.poses.size(), result.motions.size());
    printPoses(result);
    for (const std::string& note : result.notes) std::fprintf(stderr, "imucal multipos: note: %s\n", note.c_str());
    std::printf("\n  accelerometer: %s; |f| - g RMS over the poses %.4f m/s^2 raw, %.5f m/s^2 fitted "
                "(variance factor %.2f)\n",
                norm ? "gravity norm" : "face vectors", result.gravityNormRmsRaw, result.gravityNormRms,
                result.accelVarianceFactor);
    std::printf("  gyro: gravity direction misfit %.4f deg RMS over %zu motions (variance factor %.2f)\n",
                result.directionRms / units::kDeg, result.motions.size(), result.gyroVarianceFactor);
    io::writeMultiPositionResult(outPath, result, spec, logPath);
    std::printf("\n  result -> %s\n", outPath.c_str());
    printTerms(result, truth);
    return int(kDone);
  });
}

}  // namespace imucal::cli
