#pragma once
// Rotation sequences: what an operator (or a turntable) does to the unit, as still
// periods and turns about body axes (DESIGN.md sections 6, 9). A sequence becomes a
// time-resolved Trajectory in trajectory.h.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "imucal/model/attitude.h"
#include "imucal/model/sensor_spec.h"

namespace imucal {

/// A body axis with a sign: "+x", "-z", ... axis 0, 1, 2 = x, y, z; sign +1 or -1.
struct SignedAxis {
  int axis = 2;
  int sign = 1;
  std::string name() const;
  Eigen::Vector3d vector() const;
  bool operator==(const SignedAxis& o) const { return axis == o.axis && sign == o.sign; }
  bool operator!=(const SignedAxis& o) const { return !(*this == o); }
};

/// Parses "+x", "x", "-Y"; nullopt for anything else.
std::optional<SignedAxis> parseSignedAxis(std::string_view text);

/// The body axis that points down (most nearly along -U) at attitude q_nb.
SignedAxis downAxis(const Quaternion& q_nb);
/// The same from a still specific force f^b (it points up, against gravity).
SignedAxis downAxisFromSpecificForce(const Eigen::Vector3d& f_b);

/// The 24 attitudes with a body axis down and another body axis pointing North; the
/// nodes of the planner's tree (DESIGN.md section 6), starting from a level z-up
/// attitude at heading `heading`.
std::array<Quaternion, 24> faceAttitudes(double heading);

/// A turn starts and ends with a raised-cosine ramp of this length (s), a quarter of the
/// turn at most (trajectory.h, nominalTurnProfile). A longer turn's constant rate is
/// therefore angle / (duration - kTurnRampDuration).
inline constexpr double kTurnRampDuration = 1.0;

/// One turn: `angle` (rad, > 0) about the signed body axis at `rate` (rad/s, mean),
/// then a still dwell (s).
struct Turn {
  SignedAxis axis;
  double angle = 0.0;
  double rate = 0.0;
  double dwell = 0.0;
  double duration() const { return angle / rate; }
};

/// A whole session: still, turns (each with its dwell), still.
struct RotationSequence {
  std::string name;
  double initialStill = 0.0;
  std::vector<Turn> turns;
  double finalStill = 0.0;
  double totalTime() const;
};

/// The attitude before the first turn (level, z up, body x at `heading`) and after each
/// turn, the turns composed in the body frame as the trajectory does:
/// q_nb(after) = q_nb(before) * q(turn). One more than the turns.
std::vector<Quaternion> nominalAttitudes(const RotationSequence& sequence, double heading);

/// The attitude q_nb after turning `angle` (rad) about the signed body axis `axis`.
Quaternion attitudeAfterTurn(const Quaternion& q_nb, const SignedAxis& axis, double angle);

/// Thrown for a path that cannot be built (unknown name, bad rotation list, zero rate).
class PathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Names of the built-in reference paths.
std::vector<std::string> namedPathNames();

/// A built-in path at the spec's rate and still periods.
///  * classic-19-position: 18 turns of 90 deg, +y x3, -y x3, +z, +x x3, -x x3, +z x2,
///    -z x3 (Xie Bo 2011), 40 s still between turns (DESIGN.md section 9).
///  * six-position-hand: the Ferraris procedure, six still poses of 30 s with a 360 deg
///    turn about each axis while it points up (z, then y, then x).
///  * six-position-turntable: the same poses with two revolutions at +w and then at -w
///    about each axis instead (a rate table at the spec's rate).
RotationSequence namedPath(std::string_view name, const SensorSpec& spec);

/// "--rotations +x,+x,-y,+z": turns of the spec's angle at its rate and dwell.
RotationSequence rotationsPath(std::string_view list, const SensorSpec& spec);

}  // namespace imucal
