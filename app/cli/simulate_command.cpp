// imucal simulate --spec S.json PATH --seed N --out LOG.csv --truth T.json
#include <QCommandLineParser>
#include <QFile>
#include <cmath>
#include <cstdio>

#include "cli/cli_support.h"
#include "cli/commands.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/units.h"

namespace imucal::cli {

namespace {

struct Outputs {
  std::string logPath;
  std::string truthPath;
};

/// The table of turns: when each starts and ends and which face is down afterwards.
void printTurns(const Trajectory& trajectory, const RotationSequence& sequence) {
  std::printf("\n  step  rotation               start (s)  duration (s)  down after\n");
  int shown = -1;
  for (const TrajectorySegment& seg : trajectory.segments()) {
    if (seg.turnIndex < 0 || seg.turnIndex == shown) continue;
    shown = seg.turnIndex;
    const Turn& turn = sequence.turns[static_cast<std::size_t>(seg.turnIndex)];
    const Quaternion after = trajectory.at(seg.t0 + turn.duration()).q_nb;
    std::printf("  %4d  %+5.0f deg about %s  %9.1f  %12.1f  %s\n", seg.turnIndex + 1,
                turn.angle / units::kDeg, turn.axis.name().c_str(), seg.t0, turn.duration(),
                downAxis(after).name().c_str());
  }
}

/// Gravity as the simulated accelerometers see it in each still period.
void printStillPeriods(const Trajectory& trajectory, const std::vector<ImuSample>& samples) {
  std::printf("\n  still period  from (s)  to (s)  down  mean |f| (m/s^2)\n");
  int n = 0;
  for (const TrajectorySegment& seg : trajectory.segments()) {
    if (!seg.isStill()) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (const ImuSample& s : samples)
      if (s.t >= seg.t0 && s.t <= seg.t0 + seg.duration) {
        sum += s.accel;
        ++count;
      }
    if (count == 0) continue;
    std::printf("  %12d  %8.1f  %6.1f  %4s  %.6f\n", ++n, seg.t0, seg.t0 + seg.duration,
                downAxis(seg.q0).name().c_str(), (sum / count).norm());
  }
}

void printTerms(const ErrorTerms& truth) {
  std::printf("\n  true error terms\n");
  const TermVector v = truth.toVector();
  for (int i = 0; i < termCountOf(v); ++i) {
    const units::Unit& unit = termDisplayUnit(i);
    std::printf("  %-5s %12.3f %s\n", std::string(kTermNames[i]).c_str(), units::fromSi(v(i), unit),
                std::string(unit.symbol).c_str());
  }
}

}  // namespace

int runSimulate(const QStringList& arguments) {
  return runGuarded("simulate", [&]() {
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("spec"), QStringLiteral("Sensor spec (JSON)."),
                      QStringLiteral("S.json")});
    addPathOptions(parser);
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of every random stream (noise, true errors, hand "
                                     "motion)."),
                      QStringLiteral("N"), QStringLiteral("1")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("The IMU log to write (CSV)."),
                      QStringLiteral("LOG.csv")});
    parser.addOption({QStringLiteral("truth"),
                      QStringLiteral("The true error terms to write (JSON)."),
                      QStringLiteral("T.json")});
    parser.addOption({QStringLiteral("true-errors"),
                      QStringLiteral("prior: drawn from the spec's 1-sigma with random signs "
                                     "(default); spec: every term at its spec value, positive "
                                     "(the paper's Table 2)."),
                      QStringLiteral("prior|spec"), QStringLiteral("prior")});
    parser.addOption({QStringLiteral("no-noise"),
                      QStringLiteral("Leave out white noise, bias drift and quantization.")});
    if (!parseCommandLine(parser, arguments, QStringLiteral("imucal simulate"),
                          QStringLiteral("Simulates an IMU along a path and writes the log and "
                                         "the true error terms.")))
      return int(kDone);

    const std::string specPath = requiredValue(parser, QStringLiteral("spec"));
    const Outputs out{outputPath(parser, QStringLiteral("out")), outputPath(parser, QStringLiteral("truth"))};
    const std::uint64_t seed = unsignedValue(parser, QStringLiteral("seed"));
    const QString trueErrors = parser.value(QStringLiteral("true-errors"));
    if (trueErrors != QLatin1String("prior") && trueErrors != QLatin1String("spec"))
      throw UsageError("--true-errors must be prior or spec, not '" + trueErrors.toStdString() + "'");

    const SensorSpec spec = io::readSensorSpec(specPath);
    const RotationSequence sequence = pathFromOptions(parser, spec);
    const Trajectory trajectory = buildTrajectory(sequence, spec, seed);
    const ErrorTerms truth = trueErrors == QLatin1String("spec") ? spec.termsAtSpecMagnitude()
                                                                 : drawTrueErrors(spec, seed);
    SimulationOptions options;
    options.seed = seed;
    options.whiteNoise = options.biasDrift = options.quantization = !parser.isSet(QStringLiteral("no-noise"));
    ImuSimulator simulator(trajectory, spec, truth, options);
    const std::vector<ImuSample> samples = simulator.remaining();

    const std::string noise = options.whiteNoise ? "with noise" : "noise-free";
    io::writeImuLog(out.logPath, samples,
                    {"imucal simulate: " + spec.name, "path: " + sequence.name,
                     "seed: " + std::to_string(seed) + ", " + noise,
                     "true error terms: " + out.truthPath});
    io::TermsFile truthFile;
    truthFile.value = truth.toVector();
    truthFile.extra.insert(QStringLiteral("generator"), QStringLiteral("imucal simulate"));
    truthFile.extra.insert(QStringLiteral("spec"), QString::fromStdString(spec.name));
    truthFile.extra.insert(QStringLiteral("path"), QString::fromStdString(sequence.name));
    truthFile.extra.insert(QStringLiteral("seed"), QString::number(seed));
    truthFile.extra.insert(QStringLiteral("noise"), options.whiteNoise);
    truthFile.extra.insert(QStringLiteral("true_errors"), trueErrors);
    try {
      io::writeTermsFile(out.truthPath, truthFile);
    } catch (...) {
      QFile::remove(QString::fromStdString(out.logPath));  // a log without its truth is lost work
      throw;
    }

    std::printf("imucal simulate: %s\n  path %s, %zu turns, %.1f s; seed %llu, %s\n",
                spec.name.c_str(), sequence.name.c_str(), sequence.turns.size(),
                trajectory.duration(), static_cast<unsigned long long>(seed), noise.c_str());
    std::printf("  %zu samples at %g Hz -> %s\n  true error terms -> %s\n", samples.size(),
                spec.sampleRate, out.logPath.c_str(), out.truthPath.c_str());
    printTurns(trajectory, sequence);
    printStillPeriods(trajectory, samples);
    printTerms(truth);
    return int(kDone);
  });
}

}  // namespace imucal::cli
