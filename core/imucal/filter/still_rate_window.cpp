#include "imucal/filter/still_rate_window.h"

namespace imucal {

void StillRateWindow::add(const Transition& Phi, const LinearizationPoint& point, const Eigen::Vector3d& angle,
                          double arw, double T) {
  if (!open()) {
    sum_ = point;  // latitude and height as they are
    sum_.C_nb.setZero();
    sum_.omega_b.setZero();
    sum_.f_b.setZero();
  }
  // C <- Phi C: the navigation rows from themselves and the sensor rows, which stay.
  const Eigen::Matrix<double, kNavStateCount, 3> nav =
      Phi.A * cross_.topRows<kNavStateCount>() + Phi.B * cross_.bottomRows<kSensorStateCount>();
  cross_.topRows<kNavStateCount>() = nav;
  // This interval's noise: M T of error_state_model.h (M is the covariance with the mean).
  cross_.topRows<kNavStateCount>() += T * stillRateCrossCovariance(Phi, point.C_nb, arw);
  time_ += T;
  angle_ += angle;
  sum_.C_nb += T * point.C_nb;
  sum_.omega_b += T * point.omega_b;
  sum_.f_b += T * point.f_b;
}

void StillRateWindow::afterZeroMotionUpdate(const Eigen::Matrix<double, kStateCount, 6>& K) {
  if (open()) cross_ -= K * cross_.middleRows<6>(states::kVelocity);
}

StillRateObservation StillRateWindow::observation(double arw, double holdRate) const {
  LinearizationPoint mean = sum_;
  mean.C_nb /= time_;
  mean.omega_b /= time_;
  mean.f_b /= time_;
  StillRateObservation o = stillRateObservation(mean, Transition{}, arw, time_, holdRate);
  o.M = cross_ / time_;
  return o;
}

}  // namespace imucal
