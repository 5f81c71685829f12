#include "imucal/io/compensation_json.h"

#include <Eigen/LU>

namespace imucal::io {

QJsonArray matrixRowsJson(const Eigen::Matrix3d& m) {
  QJsonArray out;
  for (int r = 0; r < 3; ++r) out.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
  return out;
}

QJsonArray vectorJson(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

QJsonObject compensationJson(const ErrorTerms& terms) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  QJsonObject block{
      {QStringLiteral("form"),
       QStringLiteral("w = gyro_correction (w~ - gyro_bias_rad_s); f = accel_correction (f~ - accel_bias_m_s2)")},
      {QStringLiteral("gyro_bias_rad_s"), vectorJson(terms.gyroBias)},
      {QStringLiteral("gyro_correction"), matrixRowsJson((I + terms.gyroMatrix).inverse())},
      {QStringLiteral("accel_bias_m_s2"), vectorJson(terms.accelBias)},
      {QStringLiteral("accel_correction"), matrixRowsJson((I + terms.accelMatrix).inverse())}};
  if (!terms.gSensitivity.isZero(0.0)) {  // the rate error per compensated specific force
    block.insert(QStringLiteral("form"), QStringLiteral("f = accel_correction (f~ - accel_bias_m_s2); w = gyro_correction "
                                                        "(w~ - gyro_bias_rad_s - g_sensitivity_rad_s_per_m_s2 f)"));
    block.insert(QStringLiteral("g_sensitivity_rad_s_per_m_s2"), matrixRowsJson(terms.gSensitivity));
  }
  return block;
}

}  // namespace imucal::io
