// imucal apply --cal R.json --in RAW.csv --out CORRECTED.csv [--spec S.json] [--allow-unobservable]
#include <QCommandLineParser>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/calibration_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/sensor_spec_json.h"

namespace imucal::cli {

int runApply(const QStringList& arguments) {
  return runGuarded("apply", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("cal"),
                      QStringLiteral("The calibration: a result of 'imucal calibrate' or 'imucal sixpos', or a "
                                     "terms file."),
                      QStringLiteral("R.json")});
    parser.addOption({QStringLiteral("in"), QStringLiteral("The raw log (CSV)."), QStringLiteral("RAW.csv")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The corrected log to write (CSV)."),
                      QStringLiteral("CORRECTED.csv")});
    parser.addOption({QStringLiteral("spec"),
                      QStringLiteral("Sensor spec, for logs with a sample counter, raw counts or other "
                                     "software's column names; with its gyro.range_deg_s, a clipped gyro reading "
                                     "stays at full scale."),
                      QStringLiteral("S.json")});
    addAllowUnobservableOption(parser);
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal apply"),
                          QStringLiteral("Corrects a raw log with a calibration: w = (I + dKg)^-1 (w~ - Bg), "
                                         "f = (I + dKa)^-1 (f~ - Ba). The corrected log has a t_s column, the "
                                         "units of the raw one (counts become deg/s and g) and a comment line "
                                         "naming the calibration.")))
      return int(kDone);
    const std::string calPath = requiredValue(parser, QStringLiteral("cal"));
    const std::string inPath = requiredValue(parser, QStringLiteral("in"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    SensorSpec spec;
    if (parser.isSet(QStringLiteral("spec")))
      spec = io::readSensorSpec(parser.value(QStringLiteral("spec")).toStdString());
    else
      spec.sampleRate = 0.0;  // a counter log needs the rate from a spec, not a default

    const io::CalibrationFile cal = readCalibrationOption(parser, "apply", calPath);
    io::ImuLog log = io::readImuLog(inPath, spec);
    printLogWarnings("apply", inPath, log.warnings);
    const SampleCompensation compensate(cal.terms, spec.gyro.range);
    for (ImuSample& s : log.samples) s = compensate(s);
    log.comments.push_back("corrected by imucal apply with " + calPath +
                           (cal.generator.empty() ? std::string() : " (written by " + cal.generator + ")") +
                           " from " + inPath);
    io::writeImuLog(outPath, log.samples, log.comments, log.units);
    std::printf("imucal apply: %zu samples of %s corrected with %s -> %s\n", log.samples.size(), inPath.c_str(),
                calPath.c_str(), outPath.c_str());
    return int(kDone);
  });
}

}  // namespace imucal::cli
