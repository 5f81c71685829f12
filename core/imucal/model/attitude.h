#pragma once
// Attitude conventions, written once for the whole program (DESIGN.md section 3).
//
//  * Frames: n = local East-North-Up; b = the IMU's printed x, y, z axes.
//  * q_nb (Eigen::Quaterniond) and C_nb = C_b^n rotate body coordinates into n:
//        v_n = C_nb * v_b = q_nb * v_b.
//  * Rotation vectors are active: rotationVectorToQuaternion(theta) rotates by |theta|
//    about theta/|theta|. Composition: q_nb(t2) = q_nb(t1) * q_b1b2, where q_b1b2 is the
//    body's rotation from t1 to t2 expressed in the body frame at t1.
//  * Euler angles (roll, pitch, yaw): C_nb = Rz(yaw) * Ry(pitch) * Rx(roll), rotations
//    about the n axes E, N, U. yaw = 0 puts body x East; yaw is counter-clockwise seen
//    from above.
//  * Heading (spec `site.heading_deg`) is the azimuth of body x, from North towards East:
//    for a level unit, heading = 90 deg - yaw.
//  * Attitude error phi (the "phi-angle" model): C_nb_computed = (I - [phi x]) C_nb.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace imucal {

using Quaternion = Eigen::Quaterniond;

/// [v x]: the matrix with skew(v) * w = v.cross(w).
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// exp map: the quaternion of an active rotation by |theta| about theta/|theta|.
Quaternion rotationVectorToQuaternion(const Eigen::Vector3d& theta);
/// log map, the inverse of rotationVectorToQuaternion; the angle is in [0, pi].
Eigen::Vector3d quaternionToRotationVector(const Quaternion& q);

/// Euler angles (roll, pitch, yaw) in rad, convention above.
struct Euler {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};
Eigen::Matrix3d eulerToDcm(const Euler& e);
/// Inverse of eulerToDcm; pitch in [-pi/2, pi/2].
Euler dcmToEuler(const Eigen::Matrix3d& C_nb);

/// A level attitude, body z up, with body x at azimuth `heading` (rad from North to East).
Quaternion levelAttitude(double heading);

/// The angle (rad) of the rotation from a to b: |log(a^-1 b)|.
double angleBetween(const Quaternion& a, const Quaternion& b);

}  // namespace imucal
