#pragma once
// The pieces of a six-position log (six_position.h): the still poses, the motions
// between them that may be gyro turns or rate-table segments, and the integrals over
// a motion that the gyro columns need.

#include <optional>
#include <vector>

#include "imucal/discrete/six_position.h"

namespace imucal {

/// Sums over samples of a motion, trapezoid weights w_k (sum w_k = its duration).
struct MotionIntegral {
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();          ///< sum w_k (w~_k - Bg) (rad)
  /// sum w_k R_k, R_k = C_b(start)^b(k) taking vectors fixed in space from body
  /// coordinates at the start to body coordinates at sample k (s).
  Eigen::Matrix3d attitude = Eigen::Matrix3d::Zero();
  double duration = 0.0;       ///< sum w_k (s)
  double weightSquares = 0.0;  ///< sum w_k^2 (s^2)
  double timeMoment = 0.0;     ///< sum w_k (t_k - t_start) (s^2)
};

/// Integrates the attitude from `whole.first` and sums over `summed` (inside `whole`).
/// The attitude is relative to the Earth as far as its rate is known: `earthRate` (body
/// coordinates at the start) is taken out of the measured rate.
MotionIntegral integrateMotion(const std::vector<ImuSample>& samples, const SampleRange& whole,
                               const SampleRange& summed, const Eigen::Vector3d& gyroBias,
                               const Eigen::Vector3d& earthRate);

/// A motion that may be a gyro turn or a rate-table segment, before it is measured.
struct RotationCandidate {
  SampleRange whole;   ///< from still to still
  SignedAxis downBefore;
  std::optional<int> sectionAxis;  ///< the axis a section list says it turns about
};

/// The six poses (into result.poses) and the candidates, from sections or found by
/// the still detector. Throws SixPositionError naming missing or wrong poses.
std::vector<RotationCandidate> findPosesAndMotions(const std::vector<ImuSample>& samples,
                                                   const SensorSpec& spec, const SixPositionOptions& options,
                                                   const std::optional<SixPositionSections>& sections,
                                                   SixPositionResult& result);

/// Statistics of samples [first, last] as a pose facing `down`.
DiscretePose measurePose(const std::vector<ImuSample>& samples, const SampleRange& range);

/// Variance of a pose's mean from its per-sample noise (white): noise^2 / samples.
Eigen::Vector3d meanVariance(const Eigen::Vector3d& noise, const DiscretePose& pose);

/// The constant-rate part of a rate-table segment: from the first to the last sample
/// whose rate (less the bias) is within the tolerance of `rate`, trimmed by the margin;
/// nullopt when none is left.
std::optional<SampleRange> constantRatePart(const std::vector<ImuSample>& samples, const SampleRange& whole,
                                            const Eigen::Vector3d& gyroBias, double rate,
                                            const SixPositionOptions& options);

}  // namespace imucal
