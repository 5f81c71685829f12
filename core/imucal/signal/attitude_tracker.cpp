#include "imucal/signal/attitude_tracker.h"

#include <algorithm>
#include <cmath>

namespace imucal {

namespace {

NavState atRest(const earth::Site& site, const Quaternion& q_nb) {
  NavState state;
  state.q_nb = q_nb.normalized();
  state.position = site;
  return state;
}

}  // namespace

AttitudeTracker::AttitudeTracker(const earth::Site& site, const Quaternion& q_nb, Options options)
    : site_(site), options_(options), nav_(atRest(site, q_nb)) {}


void AttitudeTracker::setCompensation(const ErrorTerms& terms) { compensation_ = SampleCompensation(terms); }

void AttitudeTracker::beginTurn(const Turn& turn) {
  turn_ = turn;
  turned_ = 0.0;
  rate_ = 0.0;
}

void AttitudeTracker::endTurn() {
  turn_.reset();
  turned_ = 0.0;
  rate_ = 0.0;
}

double AttitudeTracker::axisRate(const Eigen::Vector3d& gyro_b) const {
  // w_nb^b = w_ib^b - C_n^b w_ie^n (the transport rate of a unit at rest is 0).
  const Eigen::Vector3d earth_b = attitude().conjugate() * earth::earthRateNav(site_.latitude);
  return turn_->axis.vector().dot(gyro_b - earth_b);
}

Eigen::Vector3d AttitudeTracker::levelling(const Eigen::Vector3d& f_b, double dt) const {
  // A still unit's specific force points up: the rotation that takes the measured "up"
  // u = C_nb f / |f| onto U is the tilt error. Its axis u x U is horizontal, so the
  // correction turns nothing about the vertical and the heading stays.
  if (f_b.norm() < 1e-9) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = attitude() * f_b.normalized();
  const Eigen::Vector3d axis = u.cross(Eigen::Vector3d::UnitZ());
  const double s = axis.norm();
  if (s < 1e-12) return Eigen::Vector3d::Zero();
  const double tilt = std::atan2(s, u.z());
  const double share = std::min(1.0, dt / options_.levelTimeConstant);
  return (share * tilt / s) * axis;
}

void AttitudeTracker::push(const ImuSample& raw, bool still) {
  if (previous_ && raw.t > previous_->t) {
    // Both ends with the terms of now, so a new estimate never splits an interval.
    const ImuSample from = compensation_(*previous_);
    const ImuSample to = compensation_(raw);
    const double dt = to.t - from.t;
    if (turn_) {
      const double r0 = axisRate(from.gyro), r1 = axisRate(to.gyro);
      turned_ += 0.5 * (r0 + r1) * dt;  // trapezoid, as the strapdown increment
      rate_ += std::min(1.0, dt / options_.rateTimeConstant) * (r1 - rate_);
    }
    nav_.update(from, to);
    // Back to rest at the site (the tracker measures attitude only), levelled if still.
    const Eigen::Vector3d velocity = nav_.state().velocity_n, displacement = nav_.state().displacement_n;
    const Eigen::Vector3d phi = still ? levelling(to.accel, dt) : Eigen::Vector3d::Zero();
    nav_.correct(phi, velocity, displacement);
  }
  previous_ = raw;
}

}  // namespace imucal
