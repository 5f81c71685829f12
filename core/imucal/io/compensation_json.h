#pragma once
// The compensation form of a calibration (DESIGN.md section 5), as written into result
// and discrete files for other software to apply:
//   w = gyro_correction (w~ - gyro_bias_rad_s),  f = accel_correction (f~ - accel_bias_m_s2)
// with gyro_correction = (I + dKg)^-1 and accel_correction = (I + dKa)^-1, as rows.

#include <QJsonArray>
#include <QJsonObject>

#include "imucal/model/error_model.h"

namespace imucal::io {

QJsonObject compensationJson(const ErrorTerms& terms);

/// A 3x3 matrix as [[row 0], [row 1], [row 2]].
QJsonArray matrixRowsJson(const Eigen::Matrix3d& m);
QJsonArray vectorJson(const Eigen::Vector3d& v);

}  // namespace imucal::io
