#include "imucal/sim/rotation_sequence.h"

#include <cctype>
#include <cmath>

#include "imucal/model/units.h"

namespace imucal {

std::string SignedAxis::name() const {
  std::string s = sign > 0 ? "+" : "-";
  s += static_cast<char>('x' + axis);
  return s;
}

Eigen::Vector3d SignedAxis::vector() const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v(axis) = sign;
  return v;
}

std::optional<SignedAxis> parseSignedAxis(std::string_view text) {
  int sign = 1;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    sign = text.front() == '-' ? -1 : 1;
    text.remove_prefix(1);
  }
  if (text.size() != 1) return std::nullopt;
  const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text.front())));
  if (c < 'x' || c > 'z') return std::nullopt;
  return SignedAxis{c - 'x', sign};
}

SignedAxis downAxis(const Quaternion& q_nb) {
  return downAxisFromSpecificForce(q_nb.conjugate() * Eigen::Vector3d(0.0, 0.0, 1.0));
}

SignedAxis downAxisFromSpecificForce(const Eigen::Vector3d& f_b) {
  const Eigen::Vector3d down_b = -f_b;
  int axis = 0;
  down_b.cwiseAbs().maxCoeff(&axis);
  return {axis, down_b(axis) > 0.0 ? 1 : -1};
}

std::array<Quaternion, 24> faceAttitudes(double heading) {
  // Every rotation of the cube group applied to the start attitude, in body axes.
  std::array<Quaternion, 24> result;
  const Quaternion start = levelAttitude(heading);
  int n = 0;
  for (int down = 0; down < 6; ++down) {
    // Bring body axis `down` (x, y, z, then negatives) to point down...
    const SignedAxis d{down % 3, down < 3 ? 1 : -1};
    const Eigen::Vector3d target = d.vector();
    const Quaternion tilt = Quaternion::FromTwoVectors(target, Eigen::Vector3d(0, 0, -1));
    for (int k = 0; k < 4; ++k) {
      // ...then turn about the vertical in steps of 90 deg.
      const Quaternion yaw(Eigen::AngleAxisd(0.5 * units::kPi * k, Eigen::Vector3d::UnitZ()));
      result[n++] = (start * yaw * tilt).normalized();
    }
  }
  return result;
}

std::vector<Quaternion> nominalAttitudes(const RotationSequence& sequence, double heading) {
  std::vector<Quaternion> attitudes{levelAttitude(heading)};
  for (const Turn& turn : sequence.turns) attitudes.push_back(attitudeAfterTurn(attitudes.back(), turn.axis, turn.angle));
  return attitudes;
}

Quaternion attitudeAfterTurn(const Quaternion& q_nb, const SignedAxis& axis, double angle) {
  return (q_nb * rotationVectorToQuaternion(axis.vector() * angle)).normalized();
}

double RotationSequence::totalTime() const {
  double t = initialStill + finalStill;
  for (const Turn& turn : turns) t += turn.duration() + turn.dwell;
  return t;
}

namespace {

void requireTurnable(const SensorSpec& spec) {
  if (!(spec.plan.rotationRate > 0.0))
    throw PathError("plan.rotation_rate_deg_s must be greater than 0 to turn the unit");
  if (!(spec.plan.rotationAngle > 0.0))
    throw PathError("plan.rotation_angle_deg must be greater than 0 to turn the unit");
}

RotationSequence fromAxes(std::string name, const std::vector<SignedAxis>& axes,
                          double angle, double dwellBetween, const SensorSpec& spec) {
  requireTurnable(spec);
  RotationSequence seq;
  seq.name = std::move(name);
  seq.initialStill = spec.plan.initialStill;
  seq.finalStill = spec.plan.finalStill;
  for (const SignedAxis& axis : axes)
    seq.turns.push_back({axis, angle, spec.plan.rotationRate, dwellBetween});
  return seq;
}

/// The six poses with a gyro spin about each axis while it points up (six_position.h):
/// z up, spin; y up, spin; z down; y down; x up, spin; x down. `bothSenses`: each spin
/// is followed by the same spin the other way (a rate table at +/-w). Every still
/// period is `kPoseStill` s long except the spec's first and last.
RotationSequence sixPositionPath(std::string name, double spinAngle, bool bothSenses, const SensorSpec& spec) {
  requireTurnable(spec);
  constexpr double kPoseStill = 30.0;
  RotationSequence seq;
  seq.name = std::move(name);
  seq.initialStill = spec.plan.initialStill;
  seq.finalStill = spec.plan.finalStill;
  const auto turn = [&](const SignedAxis& axis, double angle) {
    seq.turns.push_back({axis, angle, spec.plan.rotationRate, kPoseStill});
  };
  // A table spins at the spec's rate once it has run up: the mean rate is lower.
  const double spinRate = spinAngle / (spinAngle / spec.plan.rotationRate + kTurnRampDuration);
  const auto spin = [&](const char* axisName) {
    const SignedAxis axis = *parseSignedAxis(axisName);
    seq.turns.push_back({axis, spinAngle, bothSenses ? spinRate : spec.plan.rotationRate, kPoseStill});
    if (bothSenses) seq.turns.push_back({{axis.axis, -axis.sign}, spinAngle, spinRate, kPoseStill});
  };
  const double quarter = 90.0 * units::kDeg;
  spin("+z");
  turn(*parseSignedAxis("+x"), quarter);  // y up
  spin("+y");
  turn(*parseSignedAxis("+x"), quarter);  // z down
  turn(*parseSignedAxis("+x"), quarter);  // y down
  turn(*parseSignedAxis("-z"), quarter);  // x up
  spin("+x");
  turn(*parseSignedAxis("+z"), 2.0 * quarter);  // x down
  seq.turns.back().dwell = 0.0;  // the final still follows
  return seq;
}

}  // namespace

std::vector<std::string> namedPathNames() {
  return {"classic-19-position", "six-position-turntable", "six-position-hand"};
}

RotationSequence namedPath(std::string_view name, const SensorSpec& spec) {
  if (name == "classic-19-position") {
    std::vector<SignedAxis> axes;
    const auto repeat = [&axes](const char* axis, int count) {
      for (int i = 0; i < count; ++i) axes.push_back(*parseSignedAxis(axis));
    };
    repeat("+y", 3);
    repeat("-y", 3);
    repeat("+z", 1);
    repeat("+x", 3);
    repeat("-x", 3);
    repeat("+z", 2);
    repeat("-z", 3);
    RotationSequence seq = fromAxes("classic-19-position", axes, 90.0 * units::kDeg, 40.0, spec);
    seq.turns.back().dwell = 0.0;  // the dwell is between turns; the final still follows
    return seq;
  }
  if (name == "six-position-turntable")
    return sixPositionPath(std::string(name), 720.0 * units::kDeg, true, spec);
  if (name == "six-position-hand") return sixPositionPath(std::string(name), 360.0 * units::kDeg, false, spec);
  std::string known;
  for (const std::string& n : namedPathNames()) known += (known.empty() ? "" : ", ") + n;
  throw PathError("unknown path '" + std::string(name) + "'; known paths: " + known);
}

RotationSequence rotationsPath(std::string_view list, const SensorSpec& spec) {
  std::vector<SignedAxis> axes;
  std::size_t start = 0;
  int index = 1;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string_view item = list.substr(start, comma - start);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front())))
      item.remove_prefix(1);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back())))
      item.remove_suffix(1);
    const auto axis = parseSignedAxis(item);
    if (!axis)
      throw PathError("rotation " + std::to_string(index) + " '" + std::string(item) +
                      "' is not a body axis such as +x, -y or +z");
    axes.push_back(*axis);
    start = comma + 1;
    ++index;
  }
  return fromAxes("rotations " + std::string(list), axes, spec.plan.rotationAngle,
                  spec.plan.dwell, spec);
}

}  // namespace imucal
