#pragma once
// A time-resolved motion of the unit: still periods and turns about axes fixed in the
// body, with the sensor on a lever arm from the centre of rotation, which a turn may
// also carry to another place (a unit carried between poses). Gives the true
// attitude, body rate and the sensor's position, velocity and acceleration at any time;
// the IMU simulator samples it.

#include <cstdint>
#include <vector>

#include "imucal/model/attitude.h"
#include "imucal/model/earth.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal {

/// The true motion at one instant. Position is the sensor's displacement from where it
/// started (ENU, m): the lever arm turned, plus where the turns carried the centre.
struct MotionState {
  Quaternion q_nb = Quaternion::Identity();
  Eigen::Vector3d omega_nb_b = Eigen::Vector3d::Zero();     ///< body rate w.r.t. n (rad/s)
  Eigen::Vector3d omegaDot_nb_b = Eigen::Vector3d::Zero();  ///< its derivative (rad/s^2)
  Eigen::Vector3d position_n = Eigen::Vector3d::Zero();     ///< m
  Eigen::Vector3d velocity_n = Eigen::Vector3d::Zero();     ///< m/s
  Eigen::Vector3d acceleration_n = Eigen::Vector3d::Zero(); ///< m/s^2
};

/// The rate profile of one turn on normalised time s in [0, 1]: a plateau with raised-
/// cosine ramps (so the rate is continuous and starts and ends at zero), optionally
/// made uneven by a smooth, monotone warp of time (a hand's rate is not constant).
/// The angle it turns is exact whatever the unevenness.
struct TurnProfile {
  double rampFraction = 0.25;  ///< each ramp's share of the turn, in (0, 0.5]
  double unevenness = 0.0;     ///< relative rate modulation amplitude, in [0, 0.9]
  int cycles = 1;              ///< modulation periods over the turn
  double phase = 0.0;          ///< modulation phase (rad)

  /// Fraction of the angle turned at s, and its first and second derivatives in s.
  void evaluate(double s, double& angle, double& rate, double& accel) const;
};

/// The rate profile of a turn of `duration` s as planned (and as a turntable turns):
/// raised-cosine ramps of kTurnRampDuration (a quarter of the turn at most), even rate.
TurnProfile nominalTurnProfile(double duration);

/// One piece of a trajectory: from t0 for `duration`, turning by `angle` about the unit
/// body axis `axis_b` (fixed in the body) from attitude q0. A still period has angle 0.
struct TrajectorySegment {
  double t0 = 0.0;
  double duration = 0.0;
  Quaternion q0 = Quaternion::Identity();
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();
  double angle = 0.0;
  TurnProfile profile;
  int turnIndex = -1;  ///< the turn of the sequence it belongs to; -1 for still periods
  /// A still period in a hand that turns the unit slowly while it holds it (`angle` over
  /// the period): a still for the session, a motion for the sensor.
  bool held = false;
  bool isStill() const { return angle == 0.0 || held; }
  Eigen::Vector3d centre0_n = Eigen::Vector3d::Zero();  ///< rotation centre at t0, from the start (m)
  /// How far the segment carries the centre (ENU, m), along a smooth path that starts and
  /// ends at rest: c(s) = carry (s - sin(2 pi s) / (2 pi)).
  Eigen::Vector3d carry_n = Eigen::Vector3d::Zero();
};

class Trajectory {
 public:
  /// Starts at attitude q_nb at the site, with the sensor `leverArm_b` from the centre.
  Trajectory(const earth::Site& site, const Quaternion& start,
             const Eigen::Vector3d& leverArm_b = Eigen::Vector3d::Zero());

  /// Appends a still period; one that follows a still period extends it.
  void addStill(double duration);
  /// Moves the unit by `shift_n` (ENU, m) in `duration` without turning it, along the
  /// carry's smooth path (a knock, a drop).
  void addShift(const Eigen::Vector3d& shift_n, double duration);
  /// Appends a still period held in a hand that turns the unit by `angle` about body axis
  /// `axis_b` meanwhile, at an even rate with raised-cosine ends.
  void addHold(const Eigen::Vector3d& axis_b, double angle, double duration);
  /// Turns by `angle` about body axis `axis_b` (normalised here) in `duration`.
  /// `carry_n`: the centre moves by that much meanwhile (ENU, m).
  void addTurn(const Eigen::Vector3d& axis_b, double angle, double duration,
               const TurnProfile& profile = {}, int turnIndex = -1,
               const Eigen::Vector3d& carry_n = Eigen::Vector3d::Zero());

  MotionState at(double t) const;
  /// |omega_nb^b| at t, without the rest of the motion state (cheap).
  double rotationRate(double t) const;
  double duration() const;
  const earth::Site& site() const { return site_; }
  const std::vector<TrajectorySegment>& segments() const { return segments_; }
  /// The attitude at the end (of the last segment).
  Quaternion endAttitude() const;
  /// Where the rotation centre is at the end, from where it started (ENU, m).
  Eigen::Vector3d endCentre() const;
  /// The segment that holds time t (the first or last one outside the trajectory).
  const TrajectorySegment& segmentAt(double t) const;

 private:
  earth::Site site_;
  Quaternion start_;
  Eigen::Vector3d leverArm_b_;
  std::vector<TrajectorySegment> segments_;
};

/// A hand's bad moments (SimulationSpec: knock_after_turn ...), made from a random time in
/// the middle fifth of the still after their turn (the still keeps its length; a hold
/// goes on around them):
///  - knock: the unit jolts 2 mm sideways in 10 ms (up to 13 g, beyond a MEMS range; one
///    sample at 100 Hz catches it, or none);
///  - drop: it falls 3 cm and stops, in 0.1 s;
///  - grip: the hand grips it anew during the hold, turning it by 2 deg about a random
///    axis and moving it 5 mm, in 0.3 s;
///  - double turn: two quick motions within a second, 40 deg about a random body axis at
///    150 deg/s and back at 80 deg/s, on the lever arm.
/// Directions are drawn from the seed's RandomStream::BadMoments, so that they change no
/// other draw of the session.
enum class BadMoment { Knock, Drop, Grip, DoubleTurn };
/// The bad moments after turn `turn` (1: the first) of the spec's simulation, in the
/// order above.
std::vector<BadMoment> badMomentsAfterTurn(const SensorSpec& spec, int turn);

/// Builds the trajectory of a rotation sequence from a level, z-up attitude at the
/// spec's site and heading. With the spec's hand motion (DESIGN.md section 5: a hand
/// rotation is not a rigid in-place rotation), each turn's axis is tilted at random by
/// about hand_motion.axis_error, its rate made uneven, and the unit then settles onto
/// the nominal face (a cube lands flat on the table) in the last part of the turn; the
/// sensor sits on the lever arm; with hand_motion.carry_m each turn carries the unit up
/// to that far in a random horizontal direction; with a simulated hold rate
/// (SensorSpec::simulatedHoldRate) each dwell after a turn is held in the hand, which
/// turns the unit at a rate drawn per axis from that RMS; the simulation's bad moments
/// (BadMoment) in their stills. `seed` drives the hand motion only.
Trajectory buildTrajectory(const RotationSequence& sequence, const SensorSpec& spec,
                           std::uint64_t seed);

/// The site of a spec (latitude, height; longitude 0).
earth::Site siteOf(const SensorSpec& spec);

}  // namespace imucal
