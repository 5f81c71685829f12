// imucal sixpos --spec S.json --log LOG.csv --out D.json [--sections LIST.json]
//               [--rate-table DEG_S] [--turn-angle DEG] [--truth T.json]
#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/discrete_result_json.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/section_list_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/discrete/six_position.h"

namespace imucal::cli {

namespace {

void printPoses(const SixPositionResult& r) {
  std::printf("\n  pose     face down     from       to  samples   |f| (m/s2)  tilt (deg)\n");
  for (int i = 0; i < kPoseCount; ++i) {
    const DiscretePose& p = r.poses[static_cast<std::size_t>(i)];
    std::printf("  %-8s %-9s  %7.1f  %7.1f  %7zu   %10.4f  %10.2f\n", poseName(i).c_str(), p.down.name().c_str(),
                p.startTime, p.endTime,
                p.samples.size(), p.meanAccel.norm(), p.tilt / units::kDeg);
  }
  const bool rateTable = r.gyroMethod == "rate-table";
  std::printf("\n  %-9s face down     from       to  %s\n", rateTable ? "segment" : "turn",
              rateTable ? "rate (deg/s)" : "angle (deg)");
  for (const DiscreteRotation& t : r.rotations)
    std::printf("  about %-3s %-9s  %7.1f  %7.1f  %10.3f  %s\n", t.axis.name().c_str(), t.downBefore.name().c_str(),
                t.startTime, t.endTime, t.measured / units::kDeg, t.used ? "used" : ("NOT USED: " + t.reason).c_str());
}

/// The terms in display units with the Earth-rate bound; with a truth file, the error
/// in sigmas.
void printTerms(const SixPositionResult& r, const std::optional<TermVector>& truth, double turnAngle) {
  std::printf("\n  term   %12s %10s  %-7s %11s", "estimate", "1-sigma", "unit", "Earth bound");
  if (truth) std::printf(" %12s %8s", "truth", "err/sig");
  std::printf("\n");
  for (int i = 0; i < kBaseTermCount; ++i) {  // the six-position method has no G
    const units::Unit& unit = termDisplayUnit(i);
    const double sigma = (*r.terms.sigma)(i);
    std::printf("  %-5s  %12.3f %10.3f  %-7s %11.3f", std::string(kTermNames[i]).c_str(),
                units::fromSi(r.terms.value(i), unit), units::fromSi(sigma, unit), std::string(unit.symbol).c_str(),
                units::fromSi(r.earthRateBound(i), unit));
    if (truth)
      std::printf(" %12.3f %+8.2f", units::fromSi((*truth)(i), unit), (r.terms.value(i) - (*truth)(i)) / sigma);
    std::printf("\n");
  }
  std::printf("\n  Earth bound: what the horizontal Earth rate can leave without the heading; it is in sigma.\n");
  if (r.placementPairs > 0)
    std::printf("  Placement: the unit sat on a face repeatably to %.3f deg (1-sigma, from %d pairs of still\n"
                "  periods on the same face); that is in the accelerometer sigmas.\n",
                r.placementSigma / units::kDeg, r.placementPairs);
  else
    std::printf("  Placement: each face was held once, so how repeatably the unit sits on a face is not\n"
                "  known; the accelerometer sigmas hold the sensor noise only.\n");
  if (r.gyroMethod == "turns")
    std::printf("  Gyro scale sigmas hold the sensor noise only: a turn 1 deg off its %.0f deg moves a\n"
                "  scale factor by %.0f ppm.\n",
                turnAngle / units::kDeg, units::kDeg / turnAngle / units::kPpm);
}

}  // namespace

int runSixPosition(const QStringList& arguments) {
  return runGuarded("sixpos", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("log"), QStringLiteral("IMU log: CSV, or a ROS 2 bag (.db3)."), QStringLiteral("LOG")});
    addTopicOption(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The discrete result to write (JSON)."),
                      QStringLiteral("D.json")});
    parser.addOption({QStringLiteral("sections"),
                      QStringLiteral("Where the poses and turns are (JSON: x_p, x_a, ..., x_rot, ... with "
                                     "start and end samples); without it the still detector finds them."),
                      QStringLiteral("LIST.json")});
    parser.addOption({QStringLiteral("rate-table"),
                      QStringLiteral("Gyro columns from rate-table segments at +/- this rate instead of "
                                     "turns of known angle."),
                      QStringLiteral("DEG_S")});
    parser.addOption({QStringLiteral("turn-angle"), QStringLiteral("The angle of each gyro turn (deg)."),
                      QStringLiteral("DEG"), QStringLiteral("360")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("A truth file from 'imucal simulate': also print the errors."),
                      QStringLiteral("T.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal sixpos"),
                          QStringLiteral("Six-position discrete calibration: accelerometer terms from six "
                                         "still poses, gyro bias from their means less the Earth rate, gyro "
                                         "columns from a known turn about each axis (the Ferraris procedure) "
                                         "or from rate-table segments. The terms are written in the "
                                         "system-level frame (lower-triangular accelerometer matrix).")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string logPath = requiredValue(parser, QStringLiteral("log"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    SixPositionOptions options;
    options.turnAngle = numberValue(parser, QStringLiteral("turn-angle"), true) * units::kDeg;
    if (parser.isSet(QStringLiteral("rate-table")))
      options.rateTableRate = numberValue(parser, QStringLiteral("rate-table"), true) * units::kDeg;

    const SensorSpec spec = io::readSensorSpec(specPath);
    std::optional<SixPositionSections> sections;
    if (parser.isSet(QStringLiteral("sections")))
      sections = io::readSectionList(parser.value(QStringLiteral("sections")).toStdString());
    const std::optional<TermVector> truth = truthOption(parser);
    const io::ImuLog log = readLogOption(parser, logPath, spec);
    printLogWarnings("sixpos", logPath, log.warnings);

    SixPositionResult result;
    try {
      result = sixPositionCalibration(log.samples, spec, options, sections);
    } catch (const SixPositionError& e) {
      throw io::InputError(logPath, 0, "", e.what());
    }
    std::printf("imucal sixpos: %s\n  %zu samples, %.1f s; gyro columns from %s\n", logPath.c_str(),
                log.samples.size(), log.samples.back().t - log.samples.front().t,
                options.rateTableRate > 0.0 ? "rate-table segments" : "turns of known angle");
    printPoses(result);
    for (const std::string& note : result.notes) std::fprintf(stderr, "imucal sixpos: note: %s\n", note.c_str());
    io::writeDiscreteResult(outPath, result, spec, logPath);
    std::printf("\n  result -> %s\n", outPath.c_str());
    printTerms(result, truth, options.turnAngle);
    return int(kDone);
  });
}

}  // namespace imucal::cli
