#pragma once
// What the tests of the ROS 2 and ROS 1 bag readers share (test_ros2_bag.cpp,
// test_ros1_bag.cpp): samples to write, the bag's samples against the CSV's, and
// `imucal calibrate` on a session's CSV and on its bag.

#include <QProcess>
#include <QString>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::io::testing {

/// Samples at 400 Hz with values of every size and sign.
inline std::vector<ImuSample> randomSamples(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::vector<ImuSample> samples(count);
  for (std::size_t k = 0; k < count; ++k) {
    samples[k].t = static_cast<double>(k) * 0.0025;
    samples[k].gyro = Eigen::Vector3d(normal(random), normal(random), normal(random)) * 0.3;
    samples[k].accel = Eigen::Vector3d(normal(random), normal(random), 9.8 + normal(random));
  }
  return samples;
}

/// The largest difference of time, rate or force between the samples of `a` and `b`
/// (of the same size).
inline double largestDifference(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    worst = std::max({worst, std::abs(a[k].t - b[k].t), (a[k].gyro - b[k].gyro).cwiseAbs().maxCoeff(),
                      (a[k].accel - b[k].accel).cwiseAbs().maxCoeff()});
  return worst;
}

/// Runs the command line; its exit code, its standard error in `err`.
inline int runImucal(const QStringList& arguments, QString* err = nullptr) {
  QProcess p;
  p.start(QStringLiteral(IMUCAL_CLI_PATH), arguments);
  if (!p.waitForFinished(15 * 60 * 1000)) p.kill();
  if (err) *err = QString::fromUtf8(p.readAllStandardError());
  return p.exitCode();
}

/// The spec of the calibration sessions: paper Table 1.
inline QString sessionPreset() { return QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json"); }

/// `imucal simulate` of a short session (3 turns) to `csv`, `truth` beside it: its
/// samples as the CSV reader reads them, none where the command fails.
inline std::vector<ImuSample> simulatedSession(const QString& csv, const QString& truth) {
  if (runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), sessionPreset(), QStringLiteral("--rotations"),
                 QStringLiteral("+x,+y,-z"), QStringLiteral("--out"), csv, QStringLiteral("--truth"), truth}) != 0)
    return {};
  return readImuLog(csv.toStdString(), readSensorSpec(sessionPreset().toStdString())).samples;
}

/// `imucal calibrate` on `csv` and on `bag` (with `--topic topic`): how far the bag's
/// terms are from the CSV's, in the CSV's sigmas, and its sigmas from the CSV's,
/// relative (the largest of each). Throws InputError where a result does not read;
/// `err` holds the standard error of a run that fails, which returns {-1, -1}.
inline std::pair<double, double> calibrationDifference(const QString& csv, const QString& bag, const QString& topic,
                                                       QString& err) {
  for (const QString& log : {csv, bag}) {
    QStringList arguments = {QStringLiteral("calibrate"), QStringLiteral("--spec"), sessionPreset(), QStringLiteral("--log"),
                             log, QStringLiteral("--out"), log + QStringLiteral(".result.json")};
    if (log == bag) arguments << QStringLiteral("--topic") << topic;
    if (runImucal(arguments, &err) != 0) return {-1.0, -1.0};
  }
  const TermsFile fromCsv = readTermsFile(QString(csv + QStringLiteral(".result.json")).toStdString());
  const TermsFile fromBag = readTermsFile(QString(bag + QStringLiteral(".result.json")).toStdString());
  if (!fromCsv.sigma || !fromBag.sigma) return {-1.0, -1.0};
  return {(fromBag.value - fromCsv.value).cwiseQuotient(*fromCsv.sigma).cwiseAbs().maxCoeff(),
          (*fromBag.sigma - *fromCsv.sigma).cwiseQuotient(*fromCsv.sigma).cwiseAbs().maxCoeff()};
}

}  // namespace imucal::io::testing
