#include "imucal/sim/trajectory.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/random_streams.h"
#include "imucal/model/units.h"

namespace imucal {

namespace {

constexpr double kTwoPi = 2.0 * units::kPi;

/// Raised-cosine ramp of the base profile on [0, rho] with plateau height c: turned
/// fraction, rate and acceleration in normalised time.
void ramp(double w, double rho, double c, double& angle, double& rate, double& accel) {
  const double x = units::kPi * w / rho;
  angle = c * (0.5 * w - rho / kTwoPi * std::sin(x));
  rate = c * 0.5 * (1.0 - std::cos(x));
  accel = c * units::kPi / (2.0 * rho) * std::sin(x);
}

}  // namespace

void TurnProfile::evaluate(double s, double& angle, double& rate, double& accel) const {
  // Monotone time warp w(s) = s + u/(2 pi k) (sin(2 pi k s + phi) - sin phi):
  // w(0) = 0, w(1) = 1, w' = 1 + u cos(.) > 0 for u < 1.
  const double omega = kTwoPi * cycles;
  const double w = s + unevenness / omega * (std::sin(omega * s + phase) - std::sin(phase));
  const double dw = 1.0 + unevenness * std::cos(omega * s + phase);
  const double ddw = -omega * unevenness * std::sin(omega * s + phase);

  // Base profile R(w): ramps of width rho, plateau c = 1/(1 - rho) so that R(1) = 1.
  const double rho = rampFraction;
  const double c = 1.0 / (1.0 - rho);
  double R = 0.0, dR = 0.0, ddR = 0.0;
  if (w < rho) {
    ramp(w, rho, c, R, dR, ddR);
  } else if (w <= 1.0 - rho) {
    R = c * (0.5 * rho + (w - rho));
    dR = c;
  } else {
    ramp(1.0 - w, rho, c, R, dR, ddR);
    R = 1.0 - R;
    ddR = -ddR;
  }
  angle = R;
  rate = dR * dw;
  accel = ddR * dw * dw + dR * ddw;
}

TurnProfile nominalTurnProfile(double duration) {
  TurnProfile profile;
  profile.rampFraction = std::min(kTurnRampDuration / duration, 0.25);
  return profile;
}

Trajectory::Trajectory(const earth::Site& site, const Quaternion& start,
                       const Eigen::Vector3d& leverArm_b)
    : site_(site), start_(start.normalized()), leverArm_b_(leverArm_b) {}

void Trajectory::addStill(double duration) {
  if (duration <= 0.0) return;
  if (!segments_.empty() && segments_.back().angle == 0.0 && !segments_.back().held &&
      segments_.back().carry_n.isZero(0.0)) {
    segments_.back().duration += duration;  // one still period, however it was composed
    return;
  }
  TrajectorySegment seg;
  seg.t0 = this->duration();
  seg.duration = duration;
  seg.q0 = endAttitude();
  seg.centre0_n = endCentre();
  segments_.push_back(seg);
}

void Trajectory::addShift(const Eigen::Vector3d& shift_n, double duration) {
  addTurn(Eigen::Vector3d::UnitZ(), 0.0, duration, {}, -1, shift_n);  // a turn by nothing, carried
}

void Trajectory::addHold(const Eigen::Vector3d& axis_b, double angle, double duration) {
  if (angle == 0.0) {
    addStill(duration);
    return;
  }
  addTurn(axis_b, angle, duration, nominalTurnProfile(duration));
  segments_.back().held = true;
}

void Trajectory::addTurn(const Eigen::Vector3d& axis_b, double angle, double duration,
                         const TurnProfile& profile, int turnIndex, const Eigen::Vector3d& carry_n) {
  if (duration <= 0.0) return;
  TrajectorySegment seg;
  seg.t0 = this->duration();
  seg.duration = duration;
  seg.q0 = endAttitude();
  seg.centre0_n = endCentre();
  seg.carry_n = carry_n;
  seg.axis_b = axis_b.normalized();
  seg.angle = angle;
  seg.profile = profile;
  seg.turnIndex = turnIndex;
  segments_.push_back(seg);
}

double Trajectory::duration() const {
  return segments_.empty() ? 0.0 : segments_.back().t0 + segments_.back().duration;
}

Quaternion Trajectory::endAttitude() const {
  if (segments_.empty()) return start_;
  const TrajectorySegment& last = segments_.back();
  return (last.q0 * rotationVectorToQuaternion(last.axis_b * last.angle)).normalized();
}

Eigen::Vector3d Trajectory::endCentre() const {
  if (segments_.empty()) return Eigen::Vector3d::Zero();
  return segments_.back().centre0_n + segments_.back().carry_n;
}

const TrajectorySegment& Trajectory::segmentAt(double t) const {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double time, const TrajectorySegment& s) { return time < s.t0; });
  return it == segments_.begin() ? *it : *std::prev(it);
}

MotionState Trajectory::at(double t) const {
  MotionState m;
  m.q_nb = start_;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), centreVelocity = centre, centreAcceleration = centre;
  if (!segments_.empty()) {
    const TrajectorySegment& seg = segmentAt(t);
    const double s = std::clamp((t - seg.t0) / seg.duration, 0.0, 1.0);
    double fraction = 0.0, rate = 0.0, accel = 0.0;
    if (seg.angle != 0.0) seg.profile.evaluate(s, fraction, rate, accel);
    m.q_nb = (seg.q0 * rotationVectorToQuaternion(seg.axis_b * (seg.angle * fraction))).normalized();
    const bool inside = t >= seg.t0 && t <= seg.t0 + seg.duration;
    if (inside) {
      m.omega_nb_b = seg.axis_b * (seg.angle * rate / seg.duration);
      m.omegaDot_nb_b = seg.axis_b * (seg.angle * accel / (seg.duration * seg.duration));
    }
    const double x = kTwoPi * s;
    centre = seg.centre0_n + seg.carry_n * (s - std::sin(x) / kTwoPi);
    if (inside) {
      centreVelocity = seg.carry_n * ((1.0 - std::cos(x)) / seg.duration);
      centreAcceleration = seg.carry_n * (kTwoPi * std::sin(x) / (seg.duration * seg.duration));
    }
  }
  // The sensor on the lever arm r: p = C r - C0 r, v = C (w x r), a = C (w' x r + w x (w x r)),
  // plus the centre's own motion.
  const Eigen::Vector3d& r = leverArm_b_;
  const Eigen::Vector3d& w = m.omega_nb_b;
  m.position_n = centre + m.q_nb * r - start_ * r;
  m.velocity_n = centreVelocity + m.q_nb * w.cross(r);
  m.acceleration_n = centreAcceleration + m.q_nb * (m.omegaDot_nb_b.cross(r) + w.cross(w.cross(r)));
  return m;
}

double Trajectory::rotationRate(double t) const {
  if (segments_.empty()) return 0.0;
  const TrajectorySegment& seg = segmentAt(t);
  if (seg.angle == 0.0 || t < seg.t0 || t > seg.t0 + seg.duration) return 0.0;
  double fraction = 0.0, rate = 0.0, accel = 0.0;
  seg.profile.evaluate((t - seg.t0) / seg.duration, fraction, rate, accel);
  return std::abs(seg.angle * rate / seg.duration);
}

earth::Site siteOf(const SensorSpec& spec) {
  return {spec.site.latitude, 0.0, spec.site.height,
          spec.gravity() - earth::normalGravity(spec.site.latitude, spec.site.height)};
}

std::vector<BadMoment> badMomentsAfterTurn(const SensorSpec& spec, int turn) {
  const SimulationSpec::BadMomentTurns& after = spec.simulation.badMoments;
  std::vector<BadMoment> moments;
  if (after.knock == turn) moments.push_back(BadMoment::Knock);
  if (after.drop == turn) moments.push_back(BadMoment::Drop);
  if (after.grip == turn) moments.push_back(BadMoment::Grip);
  if (after.doubleTurn == turn) moments.push_back(BadMoment::DoubleTurn);
  return moments;
}

namespace {

/// A unit vector drawn evenly over the sphere.
Eigen::Vector3d randomDirection(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d v;
  do v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  while (v.norm() < 1e-6);
  return v.normalized();
}

/// A horizontal unit vector at a random azimuth.
Eigen::Vector3d randomHorizontal(std::mt19937_64& rng) {
  const double azimuth = 2.0 * units::kPi * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  return {std::sin(azimuth), std::cos(azimuth), 0.0};
}

/// Appends `moment` (BadMoment); returns how long it took (s).
double addBadMoment(Trajectory& trajectory, BadMoment moment, std::mt19937_64& rng) {
  switch (moment) {
    case BadMoment::Knock:
      trajectory.addShift(0.002 * randomHorizontal(rng), 0.01);
      return 0.01;
    case BadMoment::Drop:
      trajectory.addShift(Eigen::Vector3d(0.0, 0.0, -0.03), 0.1);
      return 0.1;
    case BadMoment::Grip: {
      const double duration = 0.3;
      trajectory.addTurn(randomDirection(rng), 2.0 * units::kDeg, duration, nominalTurnProfile(duration), -1,
                         0.005 * randomHorizontal(rng));
      return duration;
    }
    case BadMoment::DoubleTurn: {
      const Eigen::Vector3d axis = randomDirection(rng);
      const double angle = 40.0 * units::kDeg, out = angle / (150.0 * units::kDeg), back = angle / (80.0 * units::kDeg);
      trajectory.addTurn(axis, angle, out, nominalTurnProfile(out));
      trajectory.addTurn(-axis, angle, back, nominalTurnProfile(back));
      return out + back;
    }
  }
  return 0.0;
}

}  // namespace

Trajectory buildTrajectory(const RotationSequence& sequence, const SensorSpec& spec,
                           std::uint64_t seed) {
  const HandMotionSpec& hand = spec.handMotion;
  Trajectory trajectory(siteOf(spec), levelAttitude(spec.site.heading), hand.leverArm);
  std::mt19937_64 rng = randomStream(seed, RandomStream::HandMotion);
  std::normal_distribution<double> normal(0.0, 1.0);  // this stream's own distributions
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  NormalStream holdRates(seed, RandomStream::HoldMotion);
  std::mt19937_64 badMoments = randomStream(seed, RandomStream::BadMoments);
  const double holdRate = spec.simulatedHoldRate();

  trajectory.addStill(sequence.initialStill);
  Quaternion nominal = trajectory.endAttitude();
  for (std::size_t i = 0; i < sequence.turns.size(); ++i) {
    const Turn& turn = sequence.turns[i];
    if (!(turn.rate > 0.0) || !(turn.angle > 0.0))
      throw PathError("turn " + std::to_string(i + 1) + " needs a positive angle and rate");
    const Eigen::Vector3d axis = turn.axis.vector();
    const Quaternion nominalEnd = (nominal * rotationVectorToQuaternion(axis * turn.angle)).normalized();
    const double duration = turn.duration();
    const int index = static_cast<int>(i);

    TurnProfile profile = nominalTurnProfile(duration);
    profile.unevenness = hand.rateUnevenness;
    profile.cycles = 1 + static_cast<int>(uniform(rng) * 3.0);
    profile.phase = 2.0 * units::kPi * uniform(rng);

    Eigen::Vector3d carry = Eigen::Vector3d::Zero();
    if (hand.carry > 0.0) {  // up to hand.carry, horizontal, any direction
      const double azimuth = 2.0 * units::kPi * uniform(rng), distance = hand.carry * uniform(rng);
      carry = distance * Eigen::Vector3d(std::sin(azimuth), std::cos(azimuth), 0.0);
    }

    if (hand.axisError > 0.0) {
      // Tilt the axis by ~N(0, axisError) towards a random perpendicular direction,
      // then settle onto the nominal face in the last fifth of the turn (at most 0.5 s).
      const double direction = 2.0 * units::kPi * uniform(rng);
      const Eigen::Vector3d u1 = axis.unitOrthogonal();
      const Eigen::Vector3d perpendicular =
          u1 * std::cos(direction) + axis.cross(u1) * std::sin(direction);
      const Eigen::Vector3d tilted =
          rotationVectorToQuaternion(perpendicular * (hand.axisError * normal(rng))) * axis;
      const double settle = std::min(0.5, 0.2 * duration);
      trajectory.addTurn(tilted, turn.angle, duration - settle, profile, index, carry);
      const Eigen::Vector3d residual =
          quaternionToRotationVector(trajectory.endAttitude().conjugate() * nominalEnd);
      TurnProfile settleProfile;
      settleProfile.rampFraction = 0.5;
      if (residual.norm() > 0.0)
        trajectory.addTurn(residual, residual.norm(), settle, settleProfile, index);
      else
        trajectory.addStill(settle);
    } else {
      trajectory.addTurn(axis, turn.angle, duration, profile, index, carry);
    }
    // The dwell, still or held, with the bad moments of the simulation in its middle.
    const Eigen::Vector3d holdRateNow = holdRate > 0.0 && turn.dwell > 0.0 ? holdRates.draw3(holdRate)
                                                                           : Eigen::Vector3d::Zero();
    const auto dwell = [&](double length) {
      if (holdRateNow.isZero(0.0)) trajectory.addStill(length);
      else trajectory.addHold(holdRateNow.normalized(), holdRateNow.norm() * length, length);
    };
    const std::vector<BadMoment> moments = badMomentsAfterTurn(spec, index + 1);
    if (moments.empty()) {
      dwell(turn.dwell);
    } else {
      // From a random time in the middle fifth of the dwell: a moment as short as a
      // knock falls anywhere between two samples.
      const double before = turn.dwell * std::uniform_real_distribution<double>(0.4, 0.6)(badMoments);
      double used = 0.0;
      dwell(before);
      for (const BadMoment moment : moments) used += addBadMoment(trajectory, moment, badMoments);
      dwell(std::max(turn.dwell - before - used, 0.0));
    }
    nominal = nominalEnd;
  }
  trajectory.addStill(sequence.finalStill);
  return trajectory;
}

}  // namespace imucal
