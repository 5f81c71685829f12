#pragma once
// Logs for the tests of the import (test_log_import, test_log_import_dialog): a hand turn
// of a unit in SI, written as other software writes it (rows of numbers joined by a
// separator, MotionCal's "Raw:" records), and the same samples read back from the CSV
// with a header that io::writeImuLog writes, to compare an import's reading with.
#include <Eigen/Geometry>
#include <QFile>
#include <QStringList>
#include <QTest>
#include <cmath>
#include <random>
#include <vector>

#include "imucal/io/imu_log_csv.h"
#include "imucal/model/units.h"

namespace imucal::log_import_support {

/// Still, a turn of 1 rad/s about (1, 1, 0) / sqrt(2) for the middle third, still again;
/// with a gyro bias and white noise on both sensors (seed fixed).
inline std::vector<ImuSample> handTurn(int count, double rate) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Vector3d bias(0.003, -0.002, 0.001);
  std::vector<ImuSample> samples;
  double angle = 0.0;
  for (int k = 0; k < count; ++k) {
    const bool turning = k >= count / 3 && k < 2 * count / 3;
    ImuSample s;
    s.t = k / rate;
    const Eigen::Vector3d omega = turning ? axis : Eigen::Vector3d::Zero();
    angle += omega.norm() / rate;
    const Eigen::Vector3d up = Eigen::AngleAxisd(angle, axis).inverse() * Eigen::Vector3d::UnitZ();
    for (int i = 0; i < 3; ++i) {
      s.gyro(i) = omega(i) + bias(i) + 0.002 * noise(random);
      s.accel(i) = units::kG * up(i) + 0.01 * noise(random);
    }
    samples.push_back(s);
  }
  return samples;
}

inline QString number(double value) { return QString::number(value, 'g', 17); }

/// Rows of numbers joined by `separator`, one a line.
inline QString rowsText(const std::vector<std::vector<double>>& rows, const QString& separator) {
  QString text;
  for (const auto& row : rows) {
    QStringList fields;
    for (const double v : row) fields << number(v);
    text += fields.join(separator) + QLatin1Char('\n');
  }
  return text;
}

inline bool writeText(const QString& path, const QString& text) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly | QIODevice::Text) && file.write(text.toUtf8()) == text.toUtf8().size();
}

/// Counts of a sketch written for MotionCal: 8192 per g, 16 per deg/s (imu_log_csv.h).
constexpr double kMotionCalAccelScale = units::kG / 8192.0;
constexpr double kMotionCalGyroScale = units::kDegPerSecond / 16.0;

/// The samples as whole counts of `gyroScale` and `accelScale` (SI per count), and the
/// samples those counts stand for.
struct Counts {
  std::vector<Eigen::Vector3d> gyro, accel;
  std::vector<ImuSample> samples;
};

inline Counts countsOf(const std::vector<ImuSample>& samples, double gyroScale, double accelScale) {
  Counts counts;
  for (const ImuSample& s : samples) {
    counts.gyro.push_back((s.gyro / gyroScale).array().round().matrix());
    counts.accel.push_back((s.accel / accelScale).array().round().matrix());
    counts.samples.push_back({s.t, counts.gyro.back() * gyroScale, counts.accel.back() * accelScale});
  }
  return counts;
}

/// A sketch's output for MotionCal of `samples` at its scales: a first line of its own,
/// "Raw:" records with a magnetometer, and other records between them.
inline QString rawRecordsText(const Counts& counts) {
  QString text = QStringLiteral("MPU6050 ready\n");
  for (std::size_t k = 0; k < counts.gyro.size(); ++k) {
    const Eigen::Vector3d& a = counts.accel[k];
    const Eigen::Vector3d& g = counts.gyro[k];
    text += QStringLiteral("Raw:%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
                .arg(a.x())
                .arg(a.y())
                .arg(a.z())
                .arg(g.x())
                .arg(g.y())
                .arg(g.z())
                .arg(310 + int(k % 7))
                .arg(-120)
                .arg(455);
    if (k % 50 == 0) text += QStringLiteral("Uni:0.01,-0.02,9.79,0.00,0.01,0.00,31.0,-12.0,45.5\n");
    if (k % 120 == 0) text += QStringLiteral("Cal1:0,0,0,0,0,0,0,0,0,0\n");
  }
  return text;
}

/// `samples` read back from the CSV with a header that io::writeImuLog writes of them.
inline io::ImuLog readAsCsv(const QString& path, const std::vector<ImuSample>& samples) {
  io::writeImuLog(path.toStdString(), samples, {}, io::LogUnits{true, true});
  return io::readImuLog(path.toStdString(), SensorSpec::defaults());
}

/// The same samples, to 1e-12 in SI.
inline void compareLogs(const io::ImuLog& imported, const io::ImuLog& expected) {
  QCOMPARE(imported.samples.size(), expected.samples.size());
  constexpr double kTolerance = 1e-12;
  for (std::size_t k = 0; k < imported.samples.size(); ++k) {
    const ImuSample& a = imported.samples[k];
    const ImuSample& b = expected.samples[k];
    QVERIFY2(std::abs(a.t - b.t) <= kTolerance, qPrintable(QStringLiteral("t of sample %1").arg(k)));
    QVERIFY2((a.gyro - b.gyro).cwiseAbs().maxCoeff() <= kTolerance,
             qPrintable(QStringLiteral("gyro of sample %1").arg(k)));
    QVERIFY2((a.accel - b.accel).cwiseAbs().maxCoeff() <= kTolerance,
             qPrintable(QStringLiteral("accel of sample %1").arg(k)));
  }
}

}  // namespace imucal::log_import_support
