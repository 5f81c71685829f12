#pragma once
// Whether the model fits the data (DESIGN.md section 12.4): three checks after a
// calibration, and the sigma inflation they call for. A sigma is only honest where the
// model holds; where it does not, the result says "model mismatch", by how much, and
// its sigmas are multiplied by the factor (labelled as inflated).
//
//  1. Noise: the Allan deviation at 1 s of the first still period against the spec's ARW
//     and VRW (for white noise it is the density over sqrt(1 s)); a warning beyond
//     kNoiseRatioLimit either way, with the measured values. Measured noise above the
//     spec's inflates by the ratio: the estimates' errors grow with the noise through the
//     same gains.
//  2. Still residuals: over the still poses, the compensated gravity norm less g and the
//     compensated rate less the vertical Earth rate, each over its sigma from the pose's
//     own scatter (and the horizontal Earth rate, which needs the heading); the sum of
//     squares against the 99 % quantile of its chi-square; the factor is the RMS.
//  3. Innovations: the mean NIS of the still updates against the 99 % quantile of the
//     mean of that many chi-square(6); the factor is sqrt(mean / 6).
//
// The inflation is the largest factor of the checks that fail (1 when none does).

#include <string>
#include <vector>

#include "imucal/filter/calibration_filter.h"
#include "imucal/model/error_model.h"
#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal {

inline constexpr double kNoiseRatioLimit = 1.5;
/// Poses whose gravity directions are this close face the same way.
inline constexpr double kSameFace = 5.0 * units::kDeg;

struct NoiseCheck {
  bool measured = false;         ///< false: the first still was too short for an Allan point at 1 s
  double gyroDensity = 0.0;      ///< measured ARW (rad/sqrt(s)), RMS over the axes
  double accelDensity = 0.0;     ///< measured VRW (m/s^2/sqrt(Hz))
  double gyroRatio = 1.0;        ///< measured over the spec's
  double accelRatio = 1.0;
  bool apart() const;            ///< either ratio beyond kNoiseRatioLimit, either way
  double factor() const;         ///< the larger ratio where it is above the limit, else 1
};

/// A sum of squared normalized residuals against its chi-square distribution.
struct ChiSquareCheck {
  double chiSquare = 0.0;
  double degreesOfFreedom = 0.0;
  double bound = 0.0;  ///< the 99 % quantile
  bool exceeded() const { return degreesOfFreedom > 0.0 && chiSquare > bound; }
  double factor() const;  ///< sqrt(chi^2 / dof) when exceeded, else 1
};

struct StillResidualCheck {
  int poses = 0;
  double normRms = 0.0;  ///< RMS of |f| - g over the poses (m/s^2)
  double rateRms = 0.0;  ///< RMS of the rate less the vertical Earth rate (rad/s, per axis)
  ChiSquareCheck test;   ///< both parts
  ChiSquareCheck norm, rate;  ///< each part on its own, to say which does not fit
  /// Of the poses that face the same way (within kSameFace), the pair whose |f| differ
  /// most against their noise: how far the accelerometers failed to repeat, which no
  /// calibration changes (both poses see it the same). 0 sigmas where no two face alike.
  struct Repeat {
    double difference = 0.0;  ///< m/s^2
    double sigmas = 0.0;
    double firstTime = 0.0, secondTime = 0.0;  ///< the poses' start (s)
  } repeat;
};

struct NisCheck {
  NisStatistics nis;
  ChiSquareCheck test;  ///< chi^2 = the NIS sum, 6 degrees of freedom per update
};

struct ModelCheck {
  NoiseCheck noise;
  StillResidualCheck stills;
  NisCheck innovations;
  double inflation = 1.0;
  bool mismatch() const { return inflation > 1.0; }
  /// What each check found that the user must hear, with its numbers, in sentences.
  std::vector<std::string> findings;
};

/// Checks a calibration `terms` (with `covariance`) of the raw `samples`; the filter
/// started at `first`. The still poses' rate residuals are weighed with what the noise,
/// the unknown horizontal Earth rate and the terms' own covariance allow.
ModelCheck checkModel(const std::vector<ImuSample>& samples, std::size_t first, const ErrorTerms& terms,
                      const TermMatrix& covariance, const NisStatistics& nis, const SensorSpec& spec);

}  // namespace imucal
