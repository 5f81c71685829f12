#include "imucal/signal/strapdown.h"

#include <cmath>

namespace imucal {

Strapdown::Strapdown(const NavState& initial, Options options)
    : state_(initial), options_(options) {
  state_.q_nb.normalize();
}

void Strapdown::update(const ImuSample& previous, const ImuSample& current) {
  const double T = current.t - previous.t;
  const Eigen::Vector3d& w0 = previous.gyro;
  const Eigen::Vector3d& w1 = current.gyro;
  const Eigen::Vector3d& f0 = previous.accel;
  const Eigen::Vector3d& f1 = current.accel;
  const Eigen::Vector3d dTheta = 0.5 * (w0 + w1) * T;
  const Eigen::Vector3d dV = 0.5 * (f0 + f1) * T;

  Eigen::Vector3d phi = dTheta;
  if (options_.coning) phi += w0.cross(w1) * (T * T / 12.0);

  Eigen::Vector3d dV_b;
  if (options_.sculling) {
    const Eigen::Vector3d dw = w1 - w0;
    const Eigen::Vector3d df = f1 - f0;
    dV_b = dV + T * T * (w0.cross(f0) / 2.0 + w0.cross(df) / 3.0 + dw.cross(f0) / 6.0 + dw.cross(df) / 8.0) +
           dTheta.cross(dTheta.cross(dV)) / 6.0;
  } else {
    dV_b = dV + 0.5 * dTheta.cross(dV);
  }

  // Gravity at the mid-interval height; the velocity-dependent rates (transport rate,
  // Coriolis) at the velocity extrapolated to mid-interval; the latitude's sine once for
  // the radii, gravity and the Earth rate (earth.h's functions of the latitude take it each).
  earth::Site& pos = state_.position;
  Eigen::Vector3d& v = state_.velocity_n;
  const double sinL = std::sin(pos.latitude);
  const double rm = earth::meridianRadiusOfSine(sinL) + pos.height;
  const double rn = earth::primeVerticalRadiusOfSine(sinL) + pos.height;
  earth::Site mid = pos;
  mid.height += 0.5 * v.z() * T;
  const Eigen::Vector3d g = earth::gravityNavOfSine(mid, sinL);
  const Eigen::Vector3d dV_n = state_.q_nb * dV_b;
  const Eigen::Vector3d vMid = v + 0.5 * (dV_n + g * T);
  const Eigen::Vector3d omega_ie = earth::earthRateNavOf(sinL, std::cos(pos.latitude));
  const Eigen::Vector3d omega_en = earth::transportRateNavOf(rm, rn, std::tan(pos.latitude), vMid);
  const Eigen::Vector3d zeta = (omega_ie + omega_en) * T;  // n-frame rotation over T

  // Velocity: the body increment rotated into n with the half-interval n-frame rotation.
  const Eigen::Vector3d vNew =
      v + dV_n - 0.5 * zeta.cross(dV_n) + (g - (2.0 * omega_ie + omega_en).cross(vMid)) * T;

  // Attitude: q_nb(k) = q_n(k)n(k-1) q_nb(k-1) q_b(k-1)b(k).
  state_.q_nb = (rotationVectorToQuaternion(-zeta) * state_.q_nb * rotationVectorToQuaternion(phi))
                    .normalized();

  // Position: trapezoidal in ENU metres, then geodetic.
  const Eigen::Vector3d dp = 0.5 * (v + vNew) * T;
  pos.latitude += dp.y() / rm;
  pos.longitude += dp.x() / (rn * std::cos(pos.latitude));
  pos.height += dp.z();
  state_.displacement_n += dp;
  v = vNew;
  state_.t = current.t;
}

void Strapdown::correct(const Eigen::Vector3d& phi, const Eigen::Vector3d& dv,
                        const Eigen::Vector3d& dp) {
  // C_computed = (I - [phi x]) C_true  =>  C_true = (I + [phi x]) C_computed.
  state_.q_nb = (rotationVectorToQuaternion(phi) * state_.q_nb).normalized();
  state_.velocity_n -= dv;
  earth::Site& pos = state_.position;
  const double rm = earth::meridianRadius(pos.latitude) + pos.height;
  const double rn = earth::primeVerticalRadius(pos.latitude) + pos.height;
  pos.latitude -= dp.y() / rm;
  pos.longitude -= dp.x() / (rn * std::cos(pos.latitude));
  pos.height -= dp.z();
  state_.displacement_n -= dp;
}

}  // namespace imucal
