#pragma once
// Strapdown navigation in the local ENU frame (DESIGN.md section 3): quaternion attitude
// update with coning correction, velocity with rotation and sculling correction,
// position as geodetic coordinates and as ENU displacement, Earth rate, transport rate
// and normal gravity with height.
//
// The samples are instantaneous rates and specific forces; between two samples both
// are taken as linear in time, and the corrections are the exact integrals of that
// model to second order:
//   rotation vector   phi   = dtheta + (1/12) w0 x w1 T^2               (coning)
//   velocity in b(k-1) dv_b = dv + int theta(t) x f(t) dt + (1/6) dtheta x (dtheta x dv)
//   with int theta x f dt = (w0 x f0) T^2/2 + (w0 x df) T^2/3 + (dw x f0) T^2/6
//                          + (dw x df) T^2/8,   dw = w1 - w0, df = f1 - f0
// (the first and last terms of the integral are the rotation correction 1/2 dtheta x dv
// and sculling, written for linear rates; the triple product is the second-order
// rotation term).

#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/model/imu_sample.h"

namespace imucal {

struct NavState {
  double t = 0.0;
  Quaternion q_nb = Quaternion::Identity();
  Eigen::Vector3d velocity_n = Eigen::Vector3d::Zero();      ///< ENU (m/s)
  earth::Site position;                                      ///< geodetic
  Eigen::Vector3d displacement_n = Eigen::Vector3d::Zero();  ///< ENU from the start (m)
};

class Strapdown {
 public:
  struct Options {
    bool coning = true;    ///< false: the rotation vector is the trapezoid increment alone
    bool sculling = true;  ///< false: only the first-order rotation correction 1/2 dtheta x dv
  };

  explicit Strapdown(const NavState& initial) : Strapdown(initial, Options{}) {}
  Strapdown(const NavState& initial, Options options);

  /// Integrates from `previous` to `current` (current.t > previous.t, both in SI).
  void update(const ImuSample& previous, const ImuSample& current);

  const NavState& state() const { return state_; }
  /// Closed-loop correction by the filter (phi model of DESIGN.md section 3): attitude
  /// error phi, velocity error dv, position error dp (ENU m) are removed.
  void correct(const Eigen::Vector3d& phi, const Eigen::Vector3d& dv, const Eigen::Vector3d& dp);

 private:
  NavState state_;
  Options options_;
};

}  // namespace imucal
