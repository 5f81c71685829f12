#include "imucal/model/attitude.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/units.h"

namespace imucal {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Quaternion rotationVectorToQuaternion(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  // sin(angle/2)/angle, by its series where the division loses precision.
  const double k = angle < 1e-5 ? 0.5 - angle * angle / 48.0 : std::sin(0.5 * angle) / angle;
  return Quaternion(std::cos(0.5 * angle), k * theta.x(), k * theta.y(), k * theta.z());
}

Eigen::Vector3d quaternionToRotationVector(const Quaternion& qIn) {
  Quaternion q = qIn.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // same rotation, angle <= pi
  const double s = q.vec().norm();
  const double angle = 2.0 * std::atan2(s, q.w());
  // angle/sin(angle/2) -> 2 as the angle goes to zero.
  const double k = s < 1e-8 ? 2.0 / q.w() : angle / s;
  return k * q.vec();
}

Eigen::Matrix3d eulerToDcm(const Euler& e) {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(e.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry =
      Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Rz * Ry * Rx;
}

Euler dcmToEuler(const Eigen::Matrix3d& C) {
  Euler e;
  e.pitch = std::asin(std::clamp(-C(2, 0), -1.0, 1.0));
  e.roll = std::atan2(C(2, 1), C(2, 2));
  e.yaw = std::atan2(C(1, 0), C(0, 0));
  return e;
}

Quaternion levelAttitude(double heading) {
  return Quaternion(Eigen::AngleAxisd(0.5 * units::kPi - heading, Eigen::Vector3d::UnitZ()));
}

double angleBetween(const Quaternion& a, const Quaternion& b) {
  return quaternionToRotationVector(a.conjugate() * b).norm();
}

}  // namespace imucal
