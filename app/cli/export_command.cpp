// imucal export --format F --cal R.json --out FILE [--spec S.json | --noise N.json] [--topic T]
//               [--allow-unobservable]
#include <QCommandLineParser>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/io/calibration_export.h"
#include "imucal/io/input_error.h"
#include "imucal/io/noise_json.h"
#include "imucal/io/sensor_spec_json.h"

namespace imucal::cli {

namespace {

std::string formatNames() {
  std::string names;
  for (const io::ExportFormatName& f : io::exportFormats()) names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

}  // namespace

int runExport(const QStringList& arguments) {
  return runGuarded("export", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("format"),
                      QString::fromStdString("The file to write: " + formatNames() +
                                             " (README, \"Inputs and outputs\")."),
                      QStringLiteral("F")});
    parser.addOption({QStringLiteral("cal"),
                      QStringLiteral("The calibration: a result of 'imucal calibrate' or 'imucal sixpos', or a "
                                     "terms file."),
                      QStringLiteral("R.json")});
    parser.addOption({QStringLiteral("out"),
                      QStringLiteral("The file to write; imutk writes two, its name with _acc and _gyro."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("spec"),
                      QStringLiteral("Sensor spec, for kalibr: its ARW, VRW and bias instability are the noise "
                                     "densities and random walks, its sample rate the update rate."),
                      QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("noise"),
                      QStringLiteral("kalibr: the noise and rate measured by 'imucal noise' instead of the spec's."),
                      QStringLiteral("N.json")});
    parser.addOption({QStringLiteral("topic"), QStringLiteral("kalibr: the IMU's rostopic (default /imu0)."),
                      QStringLiteral("T")});
    addAllowUnobservableOption(parser);
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal export"),
                          QStringLiteral("Writes a calibration in the files other software loads: the Kalibr / "
                                         "OpenVINS imu yaml, imu_tk's calibration files, mad-lab-fau/imucal's "
                                         "Ferraris JSON, or a C header for firmware.")))
      return int(kDone);
    const std::string name = requiredValue(parser, QStringLiteral("format"));
    const std::optional<io::ExportFormat> format = io::exportFormatByName(name);
    if (!format) throw UsageError("--format " + name + " is not one of " + formatNames());
    const std::string calPath = requiredValue(parser, QStringLiteral("cal"));
    const std::string outPath = outputPath(parser, QStringLiteral("out"));
    io::ExportContext context;
    context.source = calPath;
    if (parser.isSet(QStringLiteral("topic"))) context.topic = parser.value(QStringLiteral("topic")).toStdString();
    if (parser.isSet(QStringLiteral("noise")))
      context.noise = io::readKalibrNoise(parser.value(QStringLiteral("noise")).toStdString());
    else if (parser.isSet(QStringLiteral("spec")))
      context.noise = io::kalibrNoiseOf(io::readSensorSpec(parser.value(QStringLiteral("spec")).toStdString()));
    else if (*format == io::ExportFormat::Kalibr)
      throw UsageError("--format kalibr needs --noise or --spec: the imu yaml holds the noise densities, random "
                       "walks and update rate, which the calibration file does not");
    const io::CalibrationFile cal = readCalibrationOption(parser, "export", calPath);
    for (const std::string& written : io::writeExportedCalibration(*format, cal.terms, context, outPath))
      std::printf("imucal export: %s of %s -> %s\n", name.c_str(), calPath.c_str(), written.c_str());
    return int(kDone);
  });
}

}  // namespace imucal::cli
