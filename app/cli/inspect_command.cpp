// imucal inspect --spec S.json --log LOG.csv [--out SUMMARY.json]
// What a log holds before anyone calibrates with it: rate, duration, warnings, and the
// still periods with the face down and the gravity the accelerometers see.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/model/earth.h"
#include "imucal/io/atomic_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/sim/rotation_sequence.h"
#include "imucal/signal/log_checks.h"
#include "imucal/signal/still_detector.h"
#include "imucal/model/units.h"

namespace imucal::cli {

int runInspect(const QStringList& arguments) {
  return runGuarded("inspect", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."), QStringLiteral("S.json")});
    parser.addOption({QStringLiteral("log"), QStringLiteral("IMU log: CSV, or a ROS 2 bag (.db3)."), QStringLiteral("LOG")});
    addTopicOption(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("Also write the summary as JSON."),
                      QStringLiteral("SUMMARY.json")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal inspect"),
                          QStringLiteral("Reads and checks an IMU log and lists its still periods.")))
      return int(kDone);
    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const std::string logPath = requiredValue(parser, QStringLiteral("log"));
    const bool summarize = parser.isSet(QStringLiteral("out"));
    const std::string outPath = summarize ? outputPath(parser, QStringLiteral("out")) : std::string();
    const SensorSpec spec = io::readSensorSpec(specPath);
    io::ImuLog log = readLogOption(parser, logPath, spec);
    for (std::string& w : logWarnings(log.samples, spec, log.sampleRate)) log.warnings.push_back(std::move(w));
    const double duration = log.samples.back().t - log.samples.front().t;
    const double g = spec.gravity();

    std::printf("imucal inspect: %s\n  %zu samples at %.6g Hz, %.2f s\n", logPath.c_str(),
                log.samples.size(), log.sampleRate, duration);
    for (const std::string& w : log.warnings) std::printf("  warning: %s\n", w.c_str());

    const auto periods = findStillPeriods(log.samples, StillDetectorConfig::forSpec(spec), log.sampleRate, 2.0);
    std::printf("\n  still  from (s)  to (s)  down  |f| (m/s^2)  |f| - g (m/s^2)  |mean rate| (deg/s)\n");
    QJsonArray stills;
    for (std::size_t i = 0; i < periods.size(); ++i) {
      const StillPeriod& p = periods[i];
      const std::string down = downAxisFromSpecificForce(p.meanAccel).name();
      std::printf("  %5zu  %8.2f  %6.2f  %4s  %11.5f  %+15.5f  %19.4f\n", i + 1, p.startTime, p.endTime,
                  down.c_str(), p.meanAccel.norm(), p.meanAccel.norm() - g, p.meanGyro.norm() / units::kDeg);
      stills.append(QJsonObject{{QStringLiteral("start_s"), p.startTime},
                                {QStringLiteral("end_s"), p.endTime},
                                {QStringLiteral("first_sample"), double(p.first)},
                                {QStringLiteral("last_sample"), double(p.last)},
                                {QStringLiteral("down"), QString::fromStdString(down)},
                                {QStringLiteral("specific_force_norm_m_s2"), p.meanAccel.norm()},
                                {QStringLiteral("mean_rate_norm_rad_s"), p.meanGyro.norm()}});
    }
    if (summarize) {
      QJsonArray warnings;
      for (const std::string& w : log.warnings) warnings.append(QString::fromStdString(w));
      const QJsonObject summary{{QStringLiteral("log"), QString::fromStdString(logPath)},
                                {QStringLiteral("samples"), double(log.samples.size())},
                                {QStringLiteral("sample_rate_hz"), log.sampleRate},
                                {QStringLiteral("duration_s"), duration},
                                {QStringLiteral("local_gravity_m_s2"), g},
                                {QStringLiteral("warnings"), warnings},
                                {QStringLiteral("still_periods"), stills}};
      io::writeFileAtomically(outPath, QJsonDocument(summary).toJson().toStdString());
    }
    return int(kDone);
  });
}

}  // namespace imucal::cli
