#pragma once
// Turn closure (DESIGN.md section 13, docs/real-units.md "Turn closure"): a hand's fast
// motion leaves the gyro-integrated attitude off by more than the gyro's noise. On both
// real sessions in ../shared/data the miss of the gravity direction over a motion grows
// with the specific force beyond gravity that the motion holds, int | |f| - g | dt, and
// that explains the misses better held out than the angle turned, the peak rate or the
// rate's change per sample; a fit of the angle and the force together puts the angle's
// share at 0. The same coefficient came out of both units (0.80 and 0.76 deg per
// sqrt(g s)), where a turntable's or a simulated turn closes within noise.
//
// Model: white attitude noise while the unit turns, of density k^2 e / g per axis
// (rad^2/s), k = filter.turn_closure_deg in rad per sqrt(g s) and e = | |f| - g | the
// specific force beyond gravity; a motion's attitude variance is k^2 int e dt / g per
// axis. The filter and the covariance analysis add it to the attitude's process noise,
// the coarse stage to each motion's residual variance (where it is also sized,
// model_options.h), and the simulator makes it as rate noise of that density.
// Measured forces are noisy, and | |f| - g | of noise is not 0: e is that of the mean force
// over kClosureWindow, less kClosureNoiseMargin sigmas of its noise (with 2 sigmas at one
// sample a window, what cleared the margin doubled e on a consumer unit's log).

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace imucal {

inline constexpr double kClosureNoiseMargin = 4.0;
inline constexpr double kClosureWindow = 0.1;  ///< s

/// e of a mean specific force `f` (m/s^2) at a site of gravity `g`, whose noise is
/// `noiseSigma` per axis (0 for a true force): | |f| - g | less kClosureNoiseMargin
/// sigmas, at least 0.
inline double excessForce(const Eigen::Vector3d& f, double g, double noiseSigma) {
  return std::max(0.0, std::abs(f.norm() - g) - kClosureNoiseMargin * noiseSigma);
}

/// The attitude variance per axis (rad^2) that turn closure `k` (rad per sqrt(g s)) adds
/// over `T` seconds of excess force `excess` (m/s^2) at a site of gravity `g`.
inline double turnClosureVariance(double k, double excess, double g, double T) { return k * k * excess / g * T; }

}  // namespace imucal
