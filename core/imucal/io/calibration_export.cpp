#include "imucal/io/calibration_export.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <Eigen/LU>
#include <Eigen/QR>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "imucal/io/atomic_file.h"
#include "imucal/io/input_error.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

/// The shortest text that reads back as the same double, written as a float every YAML
/// reader takes as one (PyYAML, which Kalibr uses, wants a point: "1.0e-05", not "1e-05").
std::string number(double value) {
  value += 0.0;  // -0.0 becomes 0.0
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  std::string text(buffer.data(), end);
  if (text.find_first_of(".n") != std::string::npos) return text;  // has a point (or is nan/inf)
  const std::size_t e = text.find('e');
  return e == std::string::npos ? text + ".0" : text.insert(e, ".0");
}

std::string yamlRow(const Eigen::RowVector3d& row) {
  return "[" + number(row(0)) + ", " + number(row(1)) + ", " + number(row(2)) + "]";
}

std::string yamlMatrix(const std::string& key, const Eigen::Matrix3d& m) {
  std::string out = "  " + key + ":\n";
  for (int r = 0; r < 3; ++r) out += "    - " + yamlRow(m.row(r)) + "\n";
  return out;
}

QJsonArray rowsJson(const Eigen::Matrix3d& m) {
  QJsonArray rows;
  for (int r = 0; r < 3; ++r) rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

/// M = T K with T of unit diagonal and K diagonal: imu_tk's split of a correction.
void unitDiagonalTimesScale(const Eigen::Matrix3d& m, Eigen::Matrix3d& misalignment, Eigen::Matrix3d& scale) {
  scale = m.diagonal().asDiagonal();
  misalignment = m * scale.inverse();
  misalignment.diagonal().setOnes();  // exactly 1, as imu_tk's constructor makes it
}

/// 9 numbers of T by rows, 9 of K by rows, 3 of B: what CalibratedTriad::load reads.
std::string imuTkFile(const Eigen::Matrix3d& correction, const Eigen::Vector3d& bias) {
  Eigen::Matrix3d t, k;
  unitDiagonalTimesScale(correction, t, k);
  std::string out;
  for (const Eigen::Matrix3d* m : {&t, &k}) {
    for (int r = 0; r < 3; ++r) out += number((*m)(r, 0)) + " " + number((*m)(r, 1)) + " " + number((*m)(r, 2)) + "\n";
    out += "\n";
  }
  for (int i = 0; i < 3; ++i) out += number(bias(i)) + "\n";
  return out;
}

/// K R = M with K the norms of M's rows: the Ferraris split into gains and axis directions.
void gainsTimesAxes(const Eigen::Matrix3d& m, Eigen::Matrix3d& gains, Eigen::Matrix3d& axes) {
  gains = m.rowwise().norm().asDiagonal();
  axes = gains.inverse() * m;
}

std::string imucalJson(const ErrorTerms& terms, const ExportContext& context) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d ka, ra, kg, rg;
  gainsTimesAxes(I + terms.accelMatrix, ka, ra);
  gainsTimesAxes(I + terms.gyroMatrix, kg, rg);
  const Eigen::Vector3d bg = terms.gyroBias / units::kDegPerSecond;
  const Eigen::Matrix3d kga = terms.gSensitivity / units::kDegPerSecond;
  const QJsonObject info{
      {QStringLiteral("acc_unit"), QStringLiteral("m/s^2")},
      {QStringLiteral("gyr_unit"), QStringLiteral("deg/s")},
      {QStringLiteral("from_acc_unit"), QStringLiteral("m/s^2")},
      {QStringLiteral("from_gyr_unit"), QStringLiteral("deg/s")},
      {QStringLiteral("comment"), QString::fromStdString("imucal export of " + context.source)},
      {QStringLiteral("K_a"), rowsJson(ka)},
      {QStringLiteral("R_a"), rowsJson(ra)},
      {QStringLiteral("b_a"), QJsonArray{terms.accelBias.x(), terms.accelBias.y(), terms.accelBias.z()}},
      {QStringLiteral("K_g"), rowsJson(kg)},
      {QStringLiteral("R_g"), rowsJson(rg)},
      {QStringLiteral("K_ga"), rowsJson(kga)},
      {QStringLiteral("b_g"), QJsonArray{bg.x(), bg.y(), bg.z()}},
      {QStringLiteral("cal_type"), QStringLiteral("Ferraris")},
      {QStringLiteral("_format_version"), QStringLiteral("2.0.0")}};
  return QJsonDocument(info).toJson(QJsonDocument::Indented).toStdString();
}

std::string cArray(const Eigen::Vector3d& v) {
  return "{" + number(v(0)) + ", " + number(v(1)) + ", " + number(v(2)) + "}";
}

std::string cMatrix(const Eigen::Matrix3d& m) {
  std::string out = "{";
  for (int r = 0; r < 3; ++r) out += std::string(r ? ",\n    " : "\n    ") + cArray(m.row(r).transpose());
  return out + "}";
}

std::string cHeader(const ErrorTerms& terms, const ExportContext& context) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  std::string out =
      "/* The calibration " + context.source + ", written by imucal export.\n"
      " * Raw samples in SI (accelerometer m/s^2, gyro rad/s; a log of counts scaled to SI first, as its spec says):\n"
      " *   f = IMUCAL_ACCEL_CORRECTION (f~ - IMUCAL_ACCEL_BIAS)\n"
      " *   w = IMUCAL_GYRO_CORRECTION (w~ - IMUCAL_GYRO_BIAS - IMUCAL_G_SENSITIVITY f)\n"
      " * each matrix by rows. imucal_compensate() applies them. For float, change IMUCAL_REAL: its rounding\n"
      " * is about 1e-7 of each value. */\n"
      "#ifndef IMUCAL_CALIBRATION_H\n#define IMUCAL_CALIBRATION_H\n\n"
      "#ifndef IMUCAL_REAL\n#define IMUCAL_REAL double\n#endif\n"
      "/* static inline where the compiler knows C99; C89's static otherwise. */\n"
      "#if defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L\n#define IMUCAL_FUNCTION static inline\n"
      "#else\n#define IMUCAL_FUNCTION static\n#endif\n\n";
  out += "static const IMUCAL_REAL IMUCAL_ACCEL_BIAS[3] = " + cArray(terms.accelBias) + ";\n";
  out += "static const IMUCAL_REAL IMUCAL_ACCEL_CORRECTION[3][3] = " + cMatrix((I + terms.accelMatrix).inverse()) + ";\n";
  out += "static const IMUCAL_REAL IMUCAL_GYRO_BIAS[3] = " + cArray(terms.gyroBias) + ";\n";
  out += "static const IMUCAL_REAL IMUCAL_GYRO_CORRECTION[3][3] = " + cMatrix((I + terms.gyroMatrix).inverse()) + ";\n";
  out += "static const IMUCAL_REAL IMUCAL_G_SENSITIVITY[3][3] = " + cMatrix(terms.gSensitivity) + ";\n\n";
  out +=
      "/* accel_raw, gyro_raw in; accel (m/s^2), gyro (rad/s) out. */\n"
      "IMUCAL_FUNCTION void imucal_compensate(const IMUCAL_REAL accel_raw[3], const IMUCAL_REAL gyro_raw[3],\n"
      "                                       IMUCAL_REAL accel[3], IMUCAL_REAL gyro[3]) {\n"
      "  IMUCAL_REAL a[3], w[3];\n"
      "  int i, j;\n"
      "  for (i = 0; i < 3; ++i) a[i] = accel_raw[i] - IMUCAL_ACCEL_BIAS[i];\n"
      "  for (i = 0; i < 3; ++i) {\n"
      "    accel[i] = 0;\n"
      "    for (j = 0; j < 3; ++j) accel[i] += IMUCAL_ACCEL_CORRECTION[i][j] * a[j];\n"
      "  }\n"
      "  for (i = 0; i < 3; ++i) {\n"
      "    w[i] = gyro_raw[i] - IMUCAL_GYRO_BIAS[i];\n"
      "    for (j = 0; j < 3; ++j) w[i] -= IMUCAL_G_SENSITIVITY[i][j] * accel[j];\n"
      "  }\n"
      "  for (i = 0; i < 3; ++i) {\n"
      "    gyro[i] = 0;\n"
      "    for (j = 0; j < 3; ++j) gyro[i] += IMUCAL_GYRO_CORRECTION[i][j] * w[j];\n"
      "  }\n"
      "}\n\n#endif /* IMUCAL_CALIBRATION_H */\n";
  return out;
}

/// (I + dKg)^-1 = Q L: Q a rotation, L lower triangular with a positive diagonal (the
/// kalibr export's R_GYROtoIMU and Tw^-1).
void rotationTimesLower(const Eigen::Matrix3d& m, Eigen::Matrix3d& rotation, Eigen::Matrix3d& lower) {
  // With J the exchange matrix, M J = Q' R' (QR) gives M = (Q' J)(J R' J), J R' J lower.
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 2) = J(1, 1) = J(2, 0) = 1.0;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr(m * J);
  Eigen::Matrix3d q = qr.householderQ();
  Eigen::Matrix3d r = qr.matrixQR().triangularView<Eigen::Upper>();
  for (int i = 0; i < 3; ++i)
    if (r(i, i) < 0.0) {  // Q S S R with S = diag(+-1): R's diagonal positive
      r.row(i) *= -1.0;
      q.col(i) *= -1.0;
    }
  rotation = q * J;
  lower = J * r * J;
}

/// imu.calib -> imu_acc.calib, imu_gyro.calib (the extension kept, or .calib).
std::string imuTkPath(const std::string& outPath, const std::string& sensor) {
  const std::size_t slash = outPath.find_last_of('/');
  const std::size_t dot = outPath.find_last_of('.');
  const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  const std::string stem = hasExtension ? outPath.substr(0, dot) : outPath;
  return stem + "_" + sensor + (hasExtension ? outPath.substr(dot) : std::string(".calib"));
}

}  // namespace

const std::vector<ExportFormatName>& exportFormats() {
  static const std::vector<ExportFormatName> formats = {{ExportFormat::Kalibr, "kalibr"},
                                                        {ExportFormat::ImuTk, "imutk"},
                                                        {ExportFormat::ImucalJson, "imucal-json"},
                                                        {ExportFormat::CHeader, "c-header"}};
  return formats;
}

std::optional<ExportFormat> exportFormatByName(std::string_view name) {
  for (const ExportFormatName& f : exportFormats())
    if (f.name == name) return f.format;
  return std::nullopt;
}

KalibrNoise kalibrNoiseOf(const SensorSpec& spec) {
  KalibrNoise noise;
  noise.gyroNoiseDensity = spec.gyro.arw;  // rad/sqrt(s) is rad/s/sqrt(Hz)
  noise.accelNoiseDensity = spec.accel.vrw;
  noise.updateRate = spec.sampleRate;
  const auto walk = [&](const auto& sensor, const char* name, double& value) {
    if (sensor.biasInstability > 0.0 && sensor.biasCorrelationTime > 0.0) {
      value = sensor.biasInstability * std::sqrt(2.0 / sensor.biasCorrelationTime);
      noise.notes.push_back(std::string(name) + " random walk: the spec's Gauss-Markov bias, instability s and " +
                            "correlation time T, driven by s sqrt(2 / T)");
    } else {
      noise.notes.push_back(std::string(name) + " random walk 0: the spec gives no bias instability with a " +
                            "correlation time; measure it from a long still log");
    }
  };
  walk(spec.gyro, "gyroscope", noise.gyroRandomWalk);
  walk(spec.accel, "accelerometer", noise.accelRandomWalk);
  return noise;
}

namespace {

/// Kalibr's six keys of the noise and the topic, each line after `indent`.
std::string kalibrNoiseLines(const KalibrNoise& noise, const std::string& topic, const std::string& indent) {
  std::string out;
  out += indent + "accelerometer_noise_density: " + number(noise.accelNoiseDensity) + "  # m/s^2/sqrt(Hz)\n";
  out += indent + "accelerometer_random_walk: " + number(noise.accelRandomWalk) + "  # m/s^3/sqrt(Hz)\n";
  out += indent + "gyroscope_noise_density: " + number(noise.gyroNoiseDensity) + "  # rad/s/sqrt(Hz)\n";
  out += indent + "gyroscope_random_walk: " + number(noise.gyroRandomWalk) + "  # rad/s^2/sqrt(Hz)\n";
  out += indent + "rostopic: " + topic + "\n";
  out += indent + "update_rate: " + number(noise.updateRate) + "  # Hz\n";
  return out;
}

}  // namespace

std::string kalibrNoiseYaml(const KalibrNoise& noise, const std::string& topic, const std::string& source) {
  std::string out = "# " + source + "\n";
  for (const std::string& note : noise.notes) out += "# " + note + "\n";
  return out + kalibrNoiseLines(noise, topic, "");
}

namespace {

std::string kalibrImuYaml(const KalibrNoise& noise, const std::string& topic, const ErrorTerms& terms,
                          const std::string& source) {
  std::string out = "%YAML:1.0\n";  // OpenVINS reads it with OpenCV's FileStorage, which needs this line
  out += "# imucal export of " + source + "\n";
  for (const std::string& note : noise.notes) out += "# " + note + "\n";
  out += "imu0:\n";
  out += "  T_i_b:\n";
  for (int r = 0; r < 4; ++r) {
    Eigen::RowVector4d row = Eigen::RowVector4d::Zero();
    row(r) = 1.0;
    out += "    - [" + number(row(0)) + ", " + number(row(1)) + ", " + number(row(2)) + ", " + number(row(3)) + "]\n";
  }
  out += kalibrNoiseLines(noise, topic, "  ");
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rotation, lower;
  rotationTimesLower((I + terms.gyroMatrix).inverse(), rotation, lower);
  out += "  time_offset: 0.0\n";
  out += "  model: \"kalibr\"\n";
  out += yamlMatrix("Tw", lower.inverse());
  out += yamlMatrix("R_IMUtoGYRO", rotation.transpose());
  out += yamlMatrix("Ta", I + terms.accelMatrix);
  out += yamlMatrix("R_IMUtoACC", I);
  out += yamlMatrix("Tg", terms.gSensitivity);
  out += "  # The biases, which OpenVINS estimates online and does not read: w_m - b_g, a_m - b_a.\n";
  out += "  imucal_gyroscope_bias: " + yamlRow(terms.gyroBias.transpose()) + "  # rad/s\n";
  out += "  imucal_accelerometer_bias: " + yamlRow(terms.accelBias.transpose()) + "  # m/s^2\n";
  return out;
}

}  // namespace

std::vector<ExportedFile> exportCalibration(ExportFormat format, const ErrorTerms& terms, const ExportContext& context,
                                            const std::string& outPath) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  switch (format) {
    case ExportFormat::Kalibr:
      return {{outPath, kalibrImuYaml(context.noise, context.topic, terms, context.source)}};
    case ExportFormat::ImuTk:
      if (!terms.gSensitivity.isZero(0.0))
        throw std::invalid_argument(
            "imu_tk's model has no gyro g-sensitivity, and this calibration has G: export it as kalibr, imucal-json or "
            "c-header, which apply G");
      return {{imuTkPath(outPath, "acc"), imuTkFile((I + terms.accelMatrix).inverse(), terms.accelBias)},
              {imuTkPath(outPath, "gyro"), imuTkFile((I + terms.gyroMatrix).inverse(), terms.gyroBias)}};
    case ExportFormat::ImucalJson: return {{outPath, imucalJson(terms, context)}};
    case ExportFormat::CHeader: return {{outPath, cHeader(terms, context)}};
  }
  return {};
}

std::vector<std::string> writeExportedCalibration(ExportFormat format, const ErrorTerms& terms,
                                                  const ExportContext& context, const std::string& outPath) {
  std::vector<ExportedFile> files;
  try {
    files = exportCalibration(format, terms, context, outPath);
  } catch (const std::invalid_argument& e) {
    throw InputError(context.source, 0, "terms", e.what());
  }
  std::vector<std::string> written;
  for (const ExportedFile& f : files) {
    writeFileAtomically(f.path, f.bytes);
    written.push_back(f.path);
  }
  return written;
}

}  // namespace imucal::io
