#pragma once
// Six-position discrete calibration (DESIGN.md section 8), the classic comparison for
// the system-level filter (paper, Table 5).
//
// Accelerometer: in the pose with body axis k up the true specific force is +g e_k, with
// k down -g e_k, so the still means give f~(k+) + f~(k-) = 2 Ba and
// f~(k+) - f~(k-) = 2 g (I + S) e_k exactly, S the full 3x3 matrix in the frame of the
// unit's faces (the pose frame).
//
// Gyro bias: for axis k, the poses with k vertical. There the Earth rate along k is
// +/-Omega sin(L) (known) and its horizontal part lies across k, so it reaches gyro k
// only through the non-orthogonality: bias_k = mean(w~_k) - (known vertical part), with
// no heading needed; the horizontal part is left as a bound (earthRateBound).
//
// Gyro columns, either
//  * turns (the Ferraris procedure, no turntable): a turn of known angle theta about
//    axis k between two still poses on the same face gives
//        integral(w~ - Bg) dt = (I + dKg) (theta e_k + integral w_ie^b dt);
//    the vertical part of the Earth rate is integrated along the measured attitude, the
//    horizontal part (it needs the heading) is left as a bound; or
//  * rate-table segments at +/-w about axis k: column k = (m+ - m-) / (2 w) over the
//    constant-rate part of each, with the same treatment of the Earth rate.
//
// Frame change: (I + S) = L Q with L lower triangular (positive diagonal) and Q a
// rotation (an LQ decomposition, exact; DESIGN.md section 8 gives its first order).
// L - I is dKa in the system-level convention, Q takes pose-frame vectors into that
// body frame, and the gyro matrix becomes (I + dKg_pose) Q^T.

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "imucal/discrete/comparison.h"
#include "imucal/signal/held_poses.h"
#include "imucal/model/imu_sample.h"
#include "imucal/sim/rotation_sequence.h"
#include "imucal/model/sensor_spec.h"

namespace imucal {

/// The six poses in the order x up, x down, y up, y down, z up, z down (the order of
/// mad-lab-fau/imucal's x_p x_a y_p y_a z_p z_a). Pose i has axis i / 2 up when i is
/// even, down when odd.
inline constexpr int kPoseCount = 6;
int poseIndex(const SignedAxis& down);
SignedAxis poseDownAxis(int pose);
/// "x up", "x down", ...: where the axis points.
std::string poseName(int pose);

/// Where the poses and turns are, when the user knows (a section list) instead of
/// leaving it to the still detector.
struct SixPositionSections {
  std::array<std::optional<SampleRange>, kPoseCount> poses;
  std::array<std::optional<SampleRange>, 3> turns;  ///< about x, y, z
};

struct SixPositionOptions {
  double minPoseDuration = 2.0;  ///< still time a pose needs after trimming (s)
  /// Trimmed from each end of a detected still period and of a rate-table segment's
  /// constant-rate part (s): the still detector's edges hold the last of the motion.
  double margin = 1.0;
  double maxPoseTilt = 10.0 * units::kDeg;  ///< specific force this close to a face axis
  double turnAngle = 2.0 * units::kPi;      ///< the known angle of each gyro turn (rad)
  /// A turn further off than this (rad) is reported, not used. 0: from the spec, 10 deg
  /// for the hand plus what four sigmas of the gyro scale factor make of the angle (an
  /// uncalibrated MEMS gyro may read a 360 deg turn as 370 deg).
  double turnTolerance = 0.0;
  /// > 0: the gyro columns come from rate-table segments at +/- this rate (rad/s)
  /// instead of turns.
  double rateTableRate = 0.0;
  double rateTolerance = 0.05;  ///< a segment's rate this far off (relative) is not used
};

/// One still pose as used.
/// One still pose as used: its means and scatter (held_poses.h), and the face it is on.
struct DiscretePose : HeldPose {
  SignedAxis down;
  double tilt = 0.0;  ///< angle between the mean specific force and the face axis (rad)
};

/// One gyro rotation: a turn, or a rate-table segment, and whether it was used.
struct DiscreteRotation {
  SignedAxis axis;  ///< about which, with the sense it turned
  SignedAxis downBefore;  ///< the face down when it started
  SampleRange motion;     ///< from still to still
  SampleRange samples;    ///< the part used: turns, all of it; rate table, the constant rate
  double startTime = 0.0, endTime = 0.0;
  /// turns: |integral (w~ - Bg) dt| (rad); rate table: the mean rate about the axis (rad/s)
  double measured = 0.0;
  bool used = false;
  std::string reason;  ///< why it was not used
};

struct SixPositionResult {
  TermEstimates terms;  ///< in the system-level frame, sigma from the sample statistics
  /// Per term, the most the horizontal Earth rate (unknown heading) can have moved the
  /// estimate; included in sigma as a uniform error of this half-width.
  TermVector earthRateBound = TermVector::Zero();
  /// How repeatably the unit was put down on a face (rad, 1-sigma tilt per axis),
  /// measured from still periods on the same face, and from how many pairs; in the
  /// accelerometer sigmas. 0 pairs: not measured, the sigmas hold the noise only.
  double placementSigma = 0.0;
  int placementPairs = 0;
  std::string gyroMethod;  ///< "turns" or "rate-table"
  double gravity = 0.0;    ///< the site's normal gravity used (m/s^2)
  Eigen::Matrix3d accelPoseFrame = Eigen::Matrix3d::Identity();  ///< I + S, pose frame
  Eigen::Matrix3d gyroPoseFrame = Eigen::Matrix3d::Identity();   ///< I + dKg, pose frame
  Eigen::Matrix3d frameRotation = Eigen::Matrix3d::Identity();   ///< Q: pose -> body
  std::array<DiscretePose, kPoseCount> poses;
  std::vector<DiscreteRotation> rotations;  ///< every candidate, used or not
  std::vector<std::string> notes;           ///< what was skipped and why
};

/// The log cannot give a six-position calibration (missing poses, no usable turn about
/// an axis, a section on the wrong face); the message says which.
class SixPositionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Calibrates from a log's still poses and turns (or rate-table segments), found by the
/// still detector or given as sections.
SixPositionResult sixPositionCalibration(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                         const SixPositionOptions& options = {},
                                         const std::optional<SixPositionSections>& sections = {});

/// (I + S) = L Q: L lower triangular with a positive diagonal, Q a rotation.
struct LowerTriangularForm {
  Eigen::Matrix3d lower;
  Eigen::Matrix3d rotation;
};
LowerTriangularForm lowerTriangularForm(const Eigen::Matrix3d& full);

}  // namespace imucal
