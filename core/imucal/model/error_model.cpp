#include "imucal/model/error_model.h"

#include <cmath>

#include <Eigen/LU>

namespace imucal {

std::optional<int> termIndex(std::string_view name) {
  for (int i = 0; i < kTermCount; ++i)
    if (kTermNames[i] == name) return i;
  return std::nullopt;
}

int termCountOf(const TermVector& values) {
  return termCount(!values.tail<kGSensitivityTermCount>().isZero(0.0));
}

TermVector inSigmas(const TermVector& error, const TermVector& sigma) {
  return (sigma.array() > 0.0).select(error.cwiseQuotient(sigma), 0.0);
}

TermKind termKind(int index) {
  if (index >= kGSensitivityOffset) return TermKind::GSensitivity;
  if (index < 3) return TermKind::GyroBias;
  if (index < 6) return TermKind::AccelBias;
  const bool diagonal = index == 6 || index == 10 || index == 14 || index == 15 ||
                        index == 18 || index == 20;
  return diagonal ? TermKind::ScaleFactor : TermKind::NonOrthogonality;
}

const units::Unit& termDisplayUnit(int index) {
  static const units::Unit degPerHour = *units::unitByKey("deg_h");
  static const units::Unit microG = *units::unitByKey("ug");
  static const units::Unit ppm = *units::unitByKey("ppm");
  static const units::Unit arcsec = *units::unitByKey("arcsec");
  static const units::Unit degPerHourPerG = *units::unitByKey("deg_h_g");
  switch (termKind(index)) {
    case TermKind::GyroBias: return degPerHour;
    case TermKind::AccelBias: return microG;
    case TermKind::ScaleFactor: return ppm;
    case TermKind::GSensitivity: return degPerHourPerG;
    case TermKind::NonOrthogonality: break;
  }
  return arcsec;
}

TermVector ErrorTerms::toVector() const {
  TermVector v;
  v.segment<3>(0) = gyroBias;
  v.segment<3>(3) = accelBias;
  for (int col = 0; col < 3; ++col) v.segment<3>(6 + 3 * col) = gyroMatrix.col(col);
  for (int k = 0; k < 6; ++k)
    v(15 + k) = accelMatrix(kAccelLowerEntries[k][0], kAccelLowerEntries[k][1]);
  for (int col = 0; col < 3; ++col) v.segment<3>(kGSensitivityOffset + 3 * col) = gSensitivity.col(col);
  return v;
}

ErrorTerms ErrorTerms::fromVector(const TermVector& v) {
  ErrorTerms e;
  e.gyroBias = v.segment<3>(0);
  e.accelBias = v.segment<3>(3);
  for (int col = 0; col < 3; ++col) e.gyroMatrix.col(col) = v.segment<3>(6 + 3 * col);
  for (int k = 0; k < 6; ++k)
    e.accelMatrix(kAccelLowerEntries[k][0], kAccelLowerEntries[k][1]) = v(15 + k);
  for (int col = 0; col < 3; ++col) e.gSensitivity.col(col) = v.segment<3>(kGSensitivityOffset + 3 * col);
  return e;
}

Eigen::Vector3d ErrorTerms::applyGyro(const Eigen::Vector3d& omega, const Eigen::Vector3d& f) const {
  return omega + gyroMatrix * omega + gyroBias + gSensitivity * f;
}

Eigen::Vector3d ErrorTerms::applyAccel(const Eigen::Vector3d& f) const {
  return f + accelMatrix * f + accelBias;
}

Eigen::Vector3d ErrorTerms::compensateGyro(const Eigen::Vector3d& measured, const Eigen::Vector3d& f) const {
  return (Eigen::Matrix3d::Identity() + gyroMatrix).partialPivLu().solve(measured - gyroBias - gSensitivity * f);
}

Eigen::Vector3d ErrorTerms::compensateAccel(const Eigen::Vector3d& measured) const {
  return (Eigen::Matrix3d::Identity() + accelMatrix).partialPivLu().solve(measured - accelBias);
}

SampleCompensation::SampleCompensation(const ErrorTerms& terms, double gyroRange)
    : terms_(terms),
      gyroRange_(gyroRange),
      gyroInverse_((Eigen::Matrix3d::Identity() + terms.gyroMatrix).inverse()),
      accelInverse_((Eigen::Matrix3d::Identity() + terms.accelMatrix).inverse()) {}

ImuSample SampleCompensation::operator()(ImuSample sample) const {
  const Eigen::Vector3d raw = sample.gyro;
  sample.accel = force(sample.accel);
  sample.gyro = rate(sample.gyro, sample.accel);
  if (gyroClipped(raw, gyroRange_))
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(raw(axis)) >= kClippedFraction * gyroRange_) sample.gyro(axis) = std::copysign(gyroRange_, raw(axis));
  return sample;
}

ErrorTerms compose(const ErrorTerms& first, const ErrorTerms& second) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  ErrorTerms total;
  total.gyroBias = first.gyroBias + (I + first.gyroMatrix) * second.gyroBias + first.gSensitivity * second.accelBias;
  total.accelBias = first.accelBias + (I + first.accelMatrix) * second.accelBias;
  total.gyroMatrix = first.gyroMatrix + (I + first.gyroMatrix) * second.gyroMatrix;
  total.accelMatrix = first.accelMatrix + (I + first.accelMatrix) * second.accelMatrix;
  total.gSensitivity = (I + first.gyroMatrix) * second.gSensitivity + first.gSensitivity * (I + second.accelMatrix);
  return total;
}

TermMatrix composeJacobian(const ErrorTerms& first) {
  // Affine in `second`: once the constant part is taken out, column i is
  // what unit term i of `second` adds.
  const TermVector offset = compose(first, ErrorTerms{}).toVector();
  TermMatrix J;
  for (int i = 0; i < kTermCount; ++i)
    J.col(i) = compose(first, ErrorTerms::fromVector(TermVector::Unit(i))).toVector() - offset;
  return J;
}

}  // namespace imucal
