#pragma once
// The path a recorded log's unit took (DESIGN.md section 13, rule 3: a replay is
// analysis, not guidance): where the filter starts (filterStartIndex, the same code as
// `imucal calibrate`), the still poses after it (held_poses.h, set down or held by
// hand), and each motion between two poses as the rotation the gyro measured. The
// window's step list, cube and predicted curve, `imucal analyze --log` and the report's
// plan page all read the log through this one path.
//
// A motion is integrated from the raw gyro less the mean rate of the pose before it
// (the bias, and the Earth rate, which a motion of seconds does not need), and kept as
// pieces of at most kPieceAngle about the axis of each piece: a hand's motion is not a
// turn about one fixed axis, and a full turn (Ferraris' 360 degrees) has no net
// rotation to take an axis from. The last piece is corrected so that the pose after
// the motion has the tilt its mean specific force says (a gyro at its full scale, or
// its bias, loses some of the motion). The heading is the spec's at the start and
// follows the gyro from there.
//
// The analysis (covariance_analysis.h) runs along the trajectory of these pieces, each
// piece a turn about its own body axis at its mean rate, so that the prediction follows
// the log's own path: its times, its poses, its turns at the rate the hand made them.

#include <optional>
#include <vector>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/model/imu_sample.h"
#include "imucal/plan/path_planner.h"
#include "imucal/sim/trajectory.h"

namespace imucal {

/// A motion is cut into pieces that turn at most this much (rad).
inline constexpr double kPieceAngle = 30.0 * units::kDeg;
/// A motion is a turn about a body axis when its axis is this close to one (rad).
inline constexpr double kBodyAxisTolerance = 25.0 * units::kDeg;
/// A pose lies on a face when its specific force is this close to a body axis (rad).
inline constexpr double kOnFaceTolerance = 20.0 * units::kDeg;
/// A motion that turns less than this (rad) leaves the unit in the pose it was in: the
/// still before it goes on (a hand setting the unit straight).
inline constexpr double kSmallestMotion = 10.0 * units::kDeg;
/// Still poses shorter than this (s) are part of the motion around them.
inline constexpr double kLogPoseMinimum = 1.0;

/// One piece of a motion: a turn by `angle` about the body axis `axis_b` (unit vector in
/// the body frame), from `start` to `end` (s, the log's time).
struct MotionPiece {
  double start = 0.0, end = 0.0;
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();
  double angle = 0.0;
};

/// A motion between two still poses (or after the last one).
struct LogMotion {
  double start = 0.0, end = 0.0;  ///< s, the log's time
  std::vector<MotionPiece> pieces;
  /// The angle turned (rad, the pieces' sum) and the axis of the whole motion (unit, the
  /// body frame: the pieces' rotation vectors summed), for the step's text.
  double angle = 0.0;
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();
  /// The signed body axis nearest to axis_b, and how far it is from it (rad).
  SignedAxis nearestAxis;
  double axisTilt = 0.0;
  bool aboutBodyAxis() const { return axisTilt <= kBodyAxisTolerance; }
  /// The still after the motion until the next one (s); 0 after the last.
  double rest = 0.0;
  /// The face down in that still (from its mean specific force), and whether the unit
  /// lies on it within kOnFaceTolerance (free poses do not).
  SignedAxis downAfter;
  bool onFace = false;
  /// The motion as a turn about its nearest body axis at its mean rate, with its rest.
  Turn turn() const;
};

struct LogPath {
  double startTime = 0.0;  ///< the first sample the filter uses (s, the log's time)
  double endTime = 0.0;    ///< the log's last sample
  double initialStill = 0.0;  ///< s from startTime to the first motion
  std::vector<LogMotion> motions;
  /// The attitude at startTime: level from the first still's specific force, body x
  /// (or y) at the spec's heading.
  Quaternion start_nb = Quaternion::Identity();
  SignedAxis downAtStart;

  double duration() const { return endTime - startTime; }
  /// The still after the last motion (s), 0 when the log ends moving.
  double finalStill() const;
  /// The attitude before each motion and after the last one, as the pieces take it.
  std::vector<Quaternion> attitudes() const;
};

/// The path of `samples` (time order, SI). Throws CalibrationInputError (as
/// filterStartIndex) when the log has no still period of filter.start_still_s.
LogPath logPath(const std::vector<ImuSample>& samples, const SensorSpec& spec);

/// The trajectory of the path from its startTime (its time 0), as the analysis sees it:
/// the stills and the pieces, no hand motion beyond that.
Trajectory logTrajectory(const LogPath& path, const SensorSpec& spec);

/// The prediction of the path: the analysis at its end, and the observability every
/// `interval` s (times in the log's time) for the live plot.
struct LogPathAnalysis {
  PathAnalysis end;
  ObservabilityCurve curve;
  /// Observability at the end of each motion's rest (before the next motion).
  std::vector<TermVector> afterMotion;
};
LogPathAnalysis analyzeLogPath(const LogPath& path, const SensorSpec& spec, double interval = 5.0);

/// The path as a plan (path_planner.h), for what shows plans: a step per motion with its
/// nearest body-axis turn, its start (s from startTime), the face down after it and the
/// predicted observability; termination "log".
Plan planOfLogPath(const LogPath& path, const LogPathAnalysis& analysis, const SensorSpec& spec);

}  // namespace imucal
