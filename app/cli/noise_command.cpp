// imucal noise --spec S.json --log STILL --out N.json [--first-still] [--kalibr K.yaml] [--topic T]
// The noise figures of a still recording (signal/noise_figures.h): per axis the white
// density, the bias instability and the rate random walk, each with its interval, the
// spec's noise fields ready to merge, and Kalibr's four numbers (io/noise_json.h).
#include <QCommandLineParser>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/calibration/first_still_noise.h"
#include "imucal/io/atomic_file.h"
#include "imucal/io/calibration_export.h"
#include "imucal/io/imu_log_file.h"
#include "imucal/io/noise_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/signal/still_noise.h"

namespace imucal::cli {

namespace {

/// "12.3 [11.1, 13.6]", "< 4.5" for a bound, "-" where the curve does not reach.
std::string figureText(const NoiseFigure& f, double unit) {
  char text[96];
  switch (f.status) {
    case NoiseFigure::Status::Measured:
      std::snprintf(text, sizeof text, "%.4g [%.4g, %.4g]", f.value / unit, f.lower / unit, f.upper / unit);
      break;
    case NoiseFigure::Status::UpperBound: std::snprintf(text, sizeof text, "< %.4g", f.value / unit); break;
    case NoiseFigure::Status::NotAvailable: std::snprintf(text, sizeof text, "-"); break;
  }
  return text;
}

void printReport(const NoiseReport& report) {
  for (int sensor = 0; sensor < 2; ++sensor) {
    const io::NoiseDisplayUnits& u = io::noiseDisplayUnits(sensor);
    std::printf("\n  %-5s  %-30s  %-30s  %-30s\n", u.name, u.whiteKey, u.instabilityKey, u.walkKey);
    for (int axis = 0; axis < 3; ++axis) {
      const ChannelNoise& c = report.channels[std::size_t(3 * sensor + axis)];
      std::printf("  %-5c  %-30s  %-30s  %-30s\n", "xyz"[axis], figureText(c.white, u.white).c_str(),
                  figureText(c.instability, u.instability).c_str(), figureText(c.randomWalk, u.walk).c_str());
    }
  }
}

}  // namespace

int runNoise(const QStringList& arguments) {
  return runGuarded("noise", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON): the log's columns and units."),
                      QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("log"), QStringLiteral("A still recording, minutes to hours: a CSV log (read a sample at a time) or a bag."),
                      QStringLiteral("STILL")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The noise figures to write (JSON)."),
                      QStringLiteral("N.json")});
    parser.addOption({QStringLiteral("first-still"),
                      QStringLiteral("Only the log's first still period, where a calibration log's filter starts "
                                     "(filter.start_still_s): the one the model check reads its noise from.")});
    parser.addOption({QStringLiteral("kalibr"), QStringLiteral("Also write Kalibr's imu.yaml of the noise."),
                      QStringLiteral("K.yaml")});
    addTopicOption(parser);  // a bag's; also the rostopic of the Kalibr yaml (/imu0 where not given)
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal noise"),
                          QStringLiteral("The overlapping Allan deviation of each axis of a still recording and the "
                                         "noise figures read off it (IEEE 952): white noise at 1 s, bias "
                                         "instability at the floor, rate random walk at 3 s, each with its 95 % "
                                         "interval.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string logPath = requiredValue(parser, QStringLiteral("log"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    const bool kalibr = parser.isSet(QStringLiteral("kalibr"));
    const std::string kalibrPath = kalibr ? outputPath(parser, QStringLiteral("kalibr")) : std::string();
    const SensorSpec spec = io::readSensorSpec(specPath);
    io::NoiseSource source{logPath, spec.name, std::nullopt};
    const std::string topic = parser.value(QStringLiteral("topic")).toStdString();
    NoiseReport report;
    std::optional<StillNoise> check;  // the model check's own reading (still_noise.h), at 1 s
    if (parser.isSet(QStringLiteral("first-still"))) {
      // A calibration log, read whole: its first still period is found in its samples.
      const io::ImuLog log = readLogOption(parser, logPath, spec);
      printLogWarnings("noise", logPath, log.warnings);
      StillPeriodNoise still = firstStillNoise(log.samples, spec);
      source.stillPeriod = std::make_pair(still.still.startTime, still.still.endTime);
      report = std::move(still.report);
      check = measureStillNoise(log.samples, still.still.first, still.still.last + 1);
    } else {
      // A still recording of any length, a sample at a time.
      NoiseAnalyzer analyzer;
      const io::ImuLog log =
          io::streamImuLogFile(logPath, spec, topic, [&analyzer](const ImuSample& s) { analyzer.push(s); });
      printLogWarnings("noise", logPath, log.warnings);
      report = analyzer.finish();
    }

    std::printf("imucal noise: %s\n  %zu samples, %.1f s at %.6g Hz", logPath.c_str(), report.samples,
                report.duration, report.sampleRate);
    if (source.stillPeriod)
      std::printf(", the first still period, %.2f-%.2f s", source.stillPeriod->first, source.stillPeriod->second);
    std::printf("\n");
    printReport(report);
    if (check && check->measured)
      std::printf("\n  the model check's reading at 1 s (RMS over the axes): ARW %.4g deg/sqrt(h), VRW %.4g ug/sqrt(Hz); "
                  "here %.4g and %.4g\n",
                  check->gyroDensity / units::kDegPerSqrtHour, check->accelDensity / units::kMicroGPerSqrtHz,
                  report.whiteRms(0) / units::kDegPerSqrtHour, report.whiteRms(1) / units::kMicroGPerSqrtHz);

    io::writeFileAtomically(outPath, io::noiseReportJson(report, source).toStdString());
    std::printf("  noise -> %s\n", outPath.c_str());
    if (kalibr) {
      io::writeFileAtomically(kalibrPath, io::kalibrNoiseYaml(io::kalibrNoiseOf(report), topic.empty() ? "/imu0" : topic,
                                                              "imucal noise of " + logPath));
      std::printf("  Kalibr imu.yaml -> %s\n", kalibrPath.c_str());
    }
    return int(kDone);
  });
}

}  // namespace imucal::cli
