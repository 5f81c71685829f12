#pragma once
// The coarse stage (DESIGN.md section 12.1, `imucal multipos`): the 21 terms from the
// still poses of a log and the motions between them, needing no heading and no
// turntable, as a linearization point for the filter (calibration_pipeline.h) and as a
// third method beside six-position and the system-level filter.
//
//  1. Poses: held_poses.h (set down or held by hand).
//  2. Accelerometer (accel_pose_fit.h): the gravity-norm fit where the poses spread
//     enough to determine all nine terms, otherwise the face-vector solution where every
//     face has a pose and the poses lie on their faces, otherwise the gravity-norm fit
//     for what it can determine, the rest left at about 0 with its prior sigma and named.
//  3. Gyro (gyro_rotation_fit.h): bias and full matrix from the poses and the motions
//     between consecutive poses, with the accelerometer terms of step 2.

#include <stdexcept>
#include <string>
#include <vector>

#include "imucal/discrete/comparison.h"
#include "imucal/coarse/gyro_rotation_fit.h"
#include "imucal/signal/held_poses.h"
#include "imucal/model/units.h"

namespace imucal {

enum class AccelCoarseMethod { GravityNorm, FaceVectors };

struct MultiPositionOptions {
  double minPoseDuration = 1.0;  ///< still time a pose needs after trimming (s)
  double poseMargin = 0.25;      ///< trimmed from each end of a still period (s)
  int minSpreadPoses = 9;        ///< the gravity-norm fit alone needs at least this many
  /// A pose whose raw specific force is this close to a body axis sits on that face (the
  /// raw errors of a consumer unit tilt it by several degrees).
  double maxFaceTilt = 30.0 * units::kDeg;
  /// The face-vector solution holds where every pose, fitted, lies this close to its
  /// face (a box set down on a table); otherwise the poses are free and the norm fit is
  /// taken.
  double faceAlignment = 2.0 * units::kDeg;
  /// A term counts as determined by the poses when its sigma is below its prior by
  /// this factor.
  double determinedFactor = 3.0;
};

struct MultiPositionResult {
  /// The spec's 21 or 30 terms (SI) with their 1-sigma; a term the log does not
  /// determine keeps about 0 and its prior sigma.
  TermEstimates terms;
  int termCount = kBaseTermCount;
  /// Prior sigma / sigma per term (1 beyond termCount).
  TermVector determination = TermVector::Ones();
  AccelCoarseMethod accelMethod = AccelCoarseMethod::GravityNorm;
  std::vector<HeldPose> poses;
  std::vector<PoseMotion> motions;  ///< the ones the gyro fit used
  std::vector<MotionMisfit> motionMisfits;  ///< of each of those
  double gravityNormRmsRaw = 0.0;   ///< RMS of |f| - g over the poses used, raw (m/s^2)
  double gravityNormRms = 0.0;      ///< the same after the fit
  double directionRms = 0.0;        ///< gyro fit: RMS of the gravity direction misfit (rad)
  double accelVarianceFactor = 1.0, gyroVarianceFactor = 1.0;
  std::vector<std::string> notes;   ///< what the log lacks, what was skipped

  ErrorTerms errorTerms() const { return ErrorTerms::fromVector(terms.value); }
  /// The names of the terms not determined (determination below the options' factor).
  std::vector<std::string> undeterminedTerms(double determinedFactor) const;
};

/// The log has too few still poses for any coarse calibration; the message says what
/// it holds and what the stage needs.
class MultiPositionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

MultiPositionResult multiPositionCalibration(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                             const MultiPositionOptions& options = {});

/// The motions' misfits (gyro_rotation_fit.h) of a log with its accelerometer known as
/// `terms` with `covariance` (a filter pass's, better than the coarse stage knows them),
/// the gyro fitted again on them (from the gyro terms of `terms`): what the turn closure
/// is sized from once the filter has run (model_options.h). Empty where the log has
/// fewer than three poses.
std::vector<MotionMisfit> motionMisfitsAt(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                          const ErrorTerms& terms, const TermMatrix& covariance,
                                          const MultiPositionOptions& options = {});

/// Whether the spec's prior is too wide for the filter's first-order model, so that a
/// calibration needs the coarse stage first: the attitude error that one sigma of any
/// term makes over a planned turn (or the tilt an accelerometer term makes) beyond
/// kLinearRangeAngle.
inline constexpr double kLinearRangeAngle = 0.01;  ///< rad: its square is 1e-4
bool coarseStageNeeded(const SensorSpec& spec);

}  // namespace imucal
