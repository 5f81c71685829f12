#include "imucal/plan/log_path.h"

#include <algorithm>
#include <cmath>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/plan/plan_target.h"
#include "imucal/signal/held_poses.h"

namespace imucal {

Turn LogMotion::turn() const {
  const double duration = std::max(end - start, 1e-3);
  return {nearestAxis, angle, angle / duration, rest};
}

double LogPath::finalStill() const { return motions.empty() ? duration() : motions.back().rest; }

std::vector<Quaternion> LogPath::attitudes() const {
  std::vector<Quaternion> result{start_nb};
  Quaternion q = start_nb;
  for (const LogMotion& motion : motions) {
    for (const MotionPiece& piece : motion.pieces)
      q = (q * rotationVectorToQuaternion(piece.angle * piece.axis_b)).normalized();
    result.push_back(q);
  }
  return result;
}

namespace {

/// The attitude with `f_b` pointing up, the least rotation from `reference`'s tilt.
Quaternion levelledTo(const Quaternion& reference, const Eigen::Vector3d& f_b) {
  // In the body frame at `reference`, up is C_bn * z; turn f_b onto it.
  const Eigen::Vector3d up_b = reference.conjugate() * Eigen::Vector3d::UnitZ();
  return (reference * Quaternion::FromTwoVectors(up_b, f_b.normalized()).conjugate()).normalized();
}

/// The signed body axis nearest to the unit vector `v`, and the angle between them.
std::pair<SignedAxis, double> nearestBodyAxis(const Eigen::Vector3d& v) {
  int axis = 0;
  v.cwiseAbs().maxCoeff(&axis);
  const SignedAxis nearest{axis, v(axis) >= 0.0 ? 1 : -1};
  return {nearest, std::acos(std::clamp(std::abs(v(axis)) / v.norm(), -1.0, 1.0))};
}

/// The motion over samples [first, last] from attitude q (advanced to its end), the gyro
/// less `bias`; the last piece turned so that the attitude after it has the tilt of
/// `restAccel`, the mean specific force of the pose that follows (none: the log ends).
LogMotion integrateMotion(const std::vector<ImuSample>& samples, std::size_t first, std::size_t last,
                          const Eigen::Vector3d& bias, Quaternion& q, const std::optional<Eigen::Vector3d>& restAccel) {
  LogMotion motion;
  motion.start = samples[first].t;
  motion.end = samples[last].t;
  Quaternion piece = Quaternion::Identity();  // the current piece's rotation, body frame at its start
  double pieceStart = motion.start;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const auto closePiece = [&](double t) {
    const Eigen::Vector3d rotation = quaternionToRotationVector(piece);
    if (rotation.norm() > 1e-9 && t > pieceStart) {
      motion.pieces.push_back({pieceStart, t, rotation.normalized(), rotation.norm()});
      sum += rotation;
    } else if (!motion.pieces.empty()) {
      motion.pieces.back().end = t;  // too small to turn about anything: the last piece lasts
    }
    q = (q * piece).normalized();
    piece = Quaternion::Identity();
    pieceStart = t;
  };
  for (std::size_t k = first; k < last; ++k) {
    const double dt = samples[k + 1].t - samples[k].t;
    const Eigen::Vector3d rate = 0.5 * (samples[k].gyro + samples[k + 1].gyro) - bias;
    piece = (piece * rotationVectorToQuaternion(rate * dt)).normalized();
    if (quaternionToRotationVector(piece).norm() >= kPieceAngle) closePiece(samples[k + 1].t);
  }
  closePiece(motion.end);
  if (restAccel && !motion.pieces.empty()) {
    // The tilt the pose after the motion has: the last piece ends there.
    const Quaternion before = (q * rotationVectorToQuaternion(motion.pieces.back().angle * motion.pieces.back().axis_b)
                                       .conjugate())
                                  .normalized();
    const Quaternion corrected = levelledTo(q, *restAccel);
    const Eigen::Vector3d rotation = quaternionToRotationVector(before.conjugate() * corrected);
    sum += rotation - motion.pieces.back().angle * motion.pieces.back().axis_b;
    if (rotation.norm() > 1e-9) {
      motion.pieces.back().axis_b = rotation.normalized();
      motion.pieces.back().angle = rotation.norm();
    }
    q = corrected;
  }
  for (const MotionPiece& p : motion.pieces) motion.angle += p.angle;
  motion.axis_b = sum.norm() > 1e-9 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::UnitZ();
  const auto [axis, tilt] = nearestBodyAxis(motion.axis_b);
  motion.nearestAxis = axis;
  motion.axisTilt = tilt;
  return motion;
}

void describeRest(LogMotion& motion, const HeldPose& pose, double restEnd) {
  motion.rest = restEnd - motion.end;
  motion.downAfter = downAxisFromSpecificForce(pose.meanAccel);
  motion.onFace = nearestBodyAxis(pose.meanAccel).second <= kOnFaceTolerance;
}

}  // namespace

LogPath logPath(const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  LogPath path;
  const std::size_t first = filterStartIndex(samples, spec);
  path.startTime = samples[first].t;
  path.endTime = samples.back().t;
  std::vector<HeldPose> poses;
  for (const HeldPose& pose : findHeldPoses(samples, spec, kLogPoseMinimum, 0.0))
    if (pose.samples.last > first) poses.push_back(pose);
  // The still the filter starts from is the first pose, whatever the looser held-pose
  // detector makes of its start.
  const double rate = static_cast<double>(samples.size() - 1) / (samples.back().t - samples.front().t);
  const std::vector<StillPeriod> stills = findStillPeriods(samples, StillDetectorConfig::forSpec(spec), rate, 0.0);
  const auto start = std::find_if(stills.begin(), stills.end(), [&](const StillPeriod& p) { return p.first == first; });
  const std::size_t startLast = start != stills.end() ? start->last : first;
  if (poses.empty() || poses.front().samples.first > startLast)
    poses.insert(poses.begin(), measureHeldPose(samples, {first, startLast}));
  poses.front().samples.first = first;
  poses.front().startTime = path.startTime;

  path.start_nb = levelledTo(levelAttitude(spec.site.heading), poses.front().meanAccel);
  path.downAtStart = downAxisFromSpecificForce(poses.front().meanAccel);
  path.initialStill = poses.front().endTime - path.startTime;
  Quaternion q = path.start_nb;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::size_t from = poses[i].samples.last;
    const bool last = i + 1 == poses.size();
    const std::size_t to = last ? samples.size() - 1 : poses[i + 1].samples.first;
    const double restEnd = last ? path.endTime : poses[i + 1].endTime;
    Quaternion after = q;
    LogMotion motion = to > from ? integrateMotion(samples, from, to, poses[i].meanGyro, after,
                                                   last ? std::nullopt
                                                        : std::optional<Eigen::Vector3d>(poses[i + 1].meanAccel))
                                 : LogMotion{};
    if (motion.pieces.empty() || motion.angle < kSmallestMotion) {
      // The same pose: the still before goes on to the end of this one.
      if (path.motions.empty()) path.initialStill = restEnd - path.startTime;
      else path.motions.back().rest = restEnd - path.motions.back().end;
      continue;
    }
    q = after;
    if (!last) describeRest(motion, poses[i + 1], restEnd);
    else motion.downAfter = downAxis(q);
    path.motions.push_back(motion);
  }
  return path;
}

Trajectory logTrajectory(const LogPath& path, const SensorSpec& spec) {
  Trajectory trajectory(siteOf(spec), path.start_nb);
  const auto stillUntil = [&](double t) {
    const double now = path.startTime + trajectory.duration();
    if (t > now + 1e-9) trajectory.addStill(t - now);
  };
  for (const LogMotion& motion : path.motions) {
    for (const MotionPiece& piece : motion.pieces) {
      stillUntil(piece.start);
      // Each piece at its mean rate: ramps of a hundredth of it, so that the rate does not
      // drop between the pieces of one motion (TurnProfile, trajectory.h).
      TurnProfile profile;
      profile.rampFraction = 0.01;
      const double begin = path.startTime + trajectory.duration();
      trajectory.addTurn(piece.axis_b, piece.angle, std::max(piece.end - begin, 1e-3), profile);
    }
  }
  stillUntil(path.endTime);
  return trajectory;
}

LogPathAnalysis analyzeLogPath(const LogPath& path, const SensorSpec& spec, double interval) {
  const Trajectory trajectory = logTrajectory(path, spec);
  const CovarianceAnalysis analysis(spec);
  CovarianceState state = analysis.start(trajectory, path.initialStill);
  LogPathAnalysis result;
  // The times to stop at, each a point of the curve: every `interval`, and where each
  // motion's rest ends.
  std::vector<double> stops;
  for (double t = 0.0; t < trajectory.duration(); t += interval) stops.push_back(t);
  std::vector<double> restEnds;
  for (const LogMotion& motion : path.motions) restEnds.push_back(motion.end + motion.rest - path.startTime);
  stops.insert(stops.end(), restEnds.begin(), restEnds.end());
  stops.push_back(trajectory.duration());
  std::sort(stops.begin(), stops.end());
  double t = 0.0;
  std::size_t nextRest = 0;
  for (const double stop : stops) {
    const double to = std::min(stop, trajectory.duration());
    if (to > t + 1e-9) analysis.propagate(state, trajectory, t, to);
    t = std::max(t, to);
    const TermVector degree = analysis.observability(state);
    while (nextRest < restEnds.size() && restEnds[nextRest] <= t + 1e-9) {
      result.afterMotion.push_back(degree);
      ++nextRest;
    }
    if (result.curve.times.empty() || result.curve.times.back() < path.startTime + t - 1e-9) {
      result.curve.times.push_back(path.startTime + t);
      result.curve.degrees.push_back(degree);
    }
  }
  result.end = {trajectory.duration(), analysis.observability(state), CovarianceAnalysis::sigma(state),
                spec.termCount()};
  return result;
}

Plan planOfLogPath(const LogPath& path, const LogPathAnalysis& analysis, const SensorSpec& spec) {
  Plan plan;
  plan.sequence.name = "the log's path";
  plan.sequence.initialStill = path.initialStill;
  for (std::size_t i = 0; i < path.motions.size(); ++i) {
    const LogMotion& motion = path.motions[i];
    PlannedStep step;
    step.turn = motion.turn();
    step.start = motion.start - path.startTime;
    step.downAfter = motion.downAfter;
    if (i < analysis.afterMotion.size()) step.observability = analysis.afterMotion[i];
    plan.steps.push_back(step);
    plan.sequence.turns.push_back(step.turn);
  }
  // The last rest is the final still, not a dwell.
  plan.sequence.finalStill = path.finalStill();
  if (!plan.steps.empty()) {
    plan.steps.back().turn.dwell = 0.0;
    plan.sequence.turns.back().dwell = 0.0;
  }
  plan.totalTime = path.duration();
  plan.termination = "log";
  plan.finalObservability = analysis.end.observability;
  plan.finalSigma = analysis.end.sigma;
  plan.targetSigma = PlanTarget(spec).sigma();
  plan.termCount = spec.termCount();
  return plan;
}

}  // namespace imucal
