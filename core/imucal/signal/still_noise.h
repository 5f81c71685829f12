#pragma once
// The white noise of a still period, as the model check and the noise option
// (calibration/model_options.h) read it: the overlapping Allan deviation at tau = 1 s
// of each axis, which for white noise of density N is N itself (sigma(tau) =
// N / sqrt(tau)), combined over the three axes of each sensor, with its equivalent
// degrees of freedom (allanDegreesOfFreedom of allan_curve.h for white noise, per axis),
// so that a measured density can be set against a spec's by a chi-square test. The
// whole Allan curve and every noise figure of a still recording: noise_figures.h.

#include <vector>

#include "imucal/model/imu_sample.h"

namespace imucal {

struct StillNoise {
  bool measured = false;      ///< false: the still period was too short for an Allan point at 1 s
  double gyroDensity = 0.0;   ///< ARW (rad/sqrt(s)), RMS over the axes
  double accelDensity = 0.0;  ///< VRW (m/s^2/sqrt(Hz))
  double degreesOfFreedom = 0.0;  ///< of each density's square (three axes)

  /// Whether `density` squared over `spec` squared lies outside the two-sided 99 %
  /// interval of its chi-square over degrees of freedom: the spec's figure is not the
  /// unit's.
  bool differs(double density, double spec) const;
};

/// The noise of samples [first, end), a still period.
StillNoise measureStillNoise(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end);

}  // namespace imucal
