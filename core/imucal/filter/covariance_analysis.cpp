#include "imucal/filter/covariance_analysis.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/turn_closure.h"
#include "imucal/sim/imu_simulator.h"

namespace imucal {

CovarianceAnalysis::CovarianceAnalysis(const SensorSpec& spec, double step, bool dense)
    : spec_(spec),
      dense_(dense),
      updateInterval_(1.0 / std::min(spec.filter.updateRate, spec.sampleRate)),
      turningThreshold_(turningRateThreshold(spec)),
      termCount_(spec.termCount()),
      zeroRotation_(spec.hasGSensitivity()),
      gravity_(spec.gravity()),
      forceNoise_(spec.accel.vrw / std::sqrt(kClosureWindow)),
      priorVariance_(spec.termPriorSigma().cwiseAbs2()) {
  step_ = step > 0.0 ? std::max(step, updateInterval_) : updateInterval_;
  if (spec.carried()) step_ = std::min(step_, std::max(kCarriedStep, updateInterval_));
}

CovarianceState CovarianceAnalysis::start(const Trajectory& trajectory, double initialStill) const {
  const ImuSample s = idealImuSample(trajectory, 0.0);
  CovarianceState state;
  state.P = initialCovariance(spec_, trajectory.at(0.0).q_nb.toRotationMatrix(), s.accel, initialStill,
                              spec_.termPriorSigma());
  return state;
}

namespace {

/// The part of a turn segment where its rate exceeds kStillCoreRate, found at `dt`
/// resolution from each end (the rate rises and falls once); empty (first > last) for a
/// turn that never does.
std::pair<double, double> rotatingPart(const Trajectory& trajectory, const TrajectorySegment& turn, double dt) {
  const double end = turn.t0 + turn.duration;
  double first = turn.t0, last = end;
  while (first < end && trajectory.rotationRate(first) <= kStillCoreRate) first += dt;
  while (last > first && trajectory.rotationRate(last) <= kStillCoreRate) last -= dt;
  return {first, last};
}

}  // namespace

std::pair<double, double> CovarianceAnalysis::stillCore(const Trajectory& trajectory, const TrajectorySegment& still,
                                                        bool turnFollows) const {
  // The filter's rule (calibration_filter.h): no sample within kStillCoreMargin of one
  // that rotates faster than kStillCoreRate. The trajectory's start bounds nothing, nor
  // does its end unless a turn follows.
  const std::vector<TrajectorySegment>& segments = trajectory.segments();
  const auto index = static_cast<std::size_t>(&still - segments.data());
  double start = -1e300, end = turnFollows ? trajectory.duration() : 1e300;
  for (std::size_t i = index; i-- > 0;) {
    if (segments[i].isStill()) continue;
    const auto part = rotatingPart(trajectory, segments[i], updateInterval_);
    if (part.first <= part.second) {
      start = part.second;
      break;
    }
  }
  for (std::size_t i = index + 1; i < segments.size(); ++i) {
    if (segments[i].isStill()) continue;
    const auto part = rotatingPart(trajectory, segments[i], updateInterval_);
    if (part.first <= part.second) {
      end = part.first;
      break;
    }
  }
  return {start + kStillCoreMargin, end - kStillCoreMargin};
}

void CovarianceAnalysis::propagate(CovarianceState& state, const Trajectory& trajectory, double t0, double t1,
                                   bool turnFollows) const {
  const double lat = spec_.site.latitude;
  const double hold = zeroRotation_ ? spec_.handMotion.holdRate : 0.0;
  const TrajectorySegment* coreOf = nullptr;  // the still segment `core` belongs to
  std::pair<double, double> core;
  double t = t0;
  while (t < t1 - 1e-9) {
    // A whole number of filter updates per step, the last step shortened to fit; within
    // a turn at least kStepsPerTurn steps, so that short fast turns keep their shape;
    // within a still at most kStillStepGrowth of the time since it began, where P
    // settles fast. Steps end at segment boundaries, so that a still step never holds
    // part of a turn, and with the zero-rotation update at the ends of each still's
    // core, whose steps are at most kCoreStep.
    const TrajectorySegment& segment = trajectory.segmentAt(t + 0.5 * updateInterval_);
    double step = std::min(step_, !segment.isStill()
                                      ? segment.duration / kStepsPerTurn
                                      : std::max(updateInterval_, kStillStepGrowth * (t - segment.t0)));
    double end = std::min(t1, segment.t0 + segment.duration);
    bool inCore = false;
    if (zeroRotation_ && segment.isStill()) {
      if (coreOf != &segment) {
        core = stillCore(trajectory, segment, turnFollows);
        coreOf = &segment;
      }
      const double mid = t + 0.5 * updateInterval_;
      inCore = mid >= core.first && mid < core.second;
      if (!inCore && state.holdWindow.open()) closeHoldWindow(state);
      if (inCore) {
        end = std::min(end, core.second);
        step = std::min(step, kCoreStep);
      }
      else if (mid < core.first) end = std::min(end, core.first);
    }
    const double updates = std::max(1.0, std::round(std::min(step, end - t) / updateInterval_));
    const double T = updates * updateInterval_;
    const double mid = t + 0.5 * T;
    const MotionState m = trajectory.at(mid);
    const ImuSample ideal = idealImuSample(trajectory, m, mid);
    LinearizationPoint p;
    p.C_nb = m.q_nb.toRotationMatrix();
    p.omega_b = ideal.gyro;
    p.f_b = ideal.accel;
    p.latitude = lat;
    p.height = spec_.site.height;
    p.carriedTurn = spec_.carried() && !segment.isStill();
    // The step's zero-motion updates are merged into one in the middle of the step:
    // half the propagation, the update, the other half. An update merged at the step's
    // end would credit the whole step's drift to every one of its updates; in the middle
    // the error is second order in the step (0.2 % of sigma at 1 s, against 11 % at
    // 0.5 s at the end: README). One update is made at the end, as the filter does, and
    // so are a core's (kCoreStep): its zero-rotation update belongs to the whole step.
    const bool split = updates > 1.0 && !inCore && !dense_;
    const double propagated = split ? 0.5 * T : T;
    const Transition Phi = discretize(errorDynamics(p), propagated, termCount_);
    NavMatrix Qk = discreteProcessNoise(Phi, p.C_nb, spec_.gyro.arw, spec_.accel.vrw, propagated);
    if (spec_.filter.turnClosure > 0.0 && !segment.isStill())  // the filter's: while turning, with its margin
      Qk.block<3, 3>(states::kAttitude, states::kAttitude).diagonal().array() +=
          turnClosureVariance(spec_.filter.turnClosure, excessForce(p.f_b, gravity_, forceNoise_), gravity_, propagated);
    if (dense_) propagateCovarianceDense(state.P, Phi, Qk, termCount_);
    else propagateCovariance(state.P, Phi, Qk, termCount_);
    if (inCore && hold > 0.0)
      state.holdWindow.add(Phi, p, Eigen::Vector3d::Zero(), spec_.gyro.arw, T);
    else if (inCore)
      updateStillRate(state.P, stillRateObservation(p, Phi, spec_.gyro.arw, T), termCount_);

    // The merged update: information adds, so R_step = R / sum of 1 / f^2 over the
    // updates, f the noise factor of each (the filter's turn detector with its
    // hysteresis, at each update). A carried unit has no update while turning and lets
    // its position go as a turn starts (as the filter does): the updates before that are
    // merged first.
    double information = 0.0;
    const double factor = spec_.filter.turningSigmaFactor;
    const bool detectTurns = !segment.isStill() && (factor != 1.0 || spec_.carried());
    if (segment.isStill()) state.turning = false;  // still: no rate, no inflation
    if (!detectTurns) information = updates;
    for (int k = 1; detectTurns && k <= int(updates); ++k) {
      const double rate = trajectory.rotationRate(t + k * updateInterval_);
      const bool wasTurning = state.turning;
      state.turning = isTurning(rate, state.turning, turningThreshold_);
      if (!spec_.carried()) {
        information += state.turning ? 1.0 / (factor * factor) : 1.0;
      } else if (!state.turning) {
        information += 1.0;
      } else if (!wasTurning) {
        update(state, information);
        information = 0.0;
        releasePosition(state.P, spec_.handMotion.carry);
      }
    }
    update(state, information);
    if (split) propagateCovariance(state.P, Phi, Qk, termCount_);
    t += T;
  }
  // The log ends here: the filter makes the open window's update as it finishes.
  if (state.holdWindow.open() && t1 >= trajectory.duration() - 1e-9) closeHoldWindow(state);
}

void CovarianceAnalysis::closeHoldWindow(CovarianceState& state) const {
  updateStillRate(state.P, state.holdWindow.observation(spec_.gyro.arw, spec_.handMotion.holdRate), termCount_);
  state.holdWindow.reset();
}

void CovarianceAnalysis::update(CovarianceState& state, double information) const {
  if (information <= 0.0) return;
  ZeroMotionNoise noise = zeroMotionNoise(spec_, false);
  noise.velocity /= std::sqrt(information);
  noise.position /= std::sqrt(information);
  const ZeroMotionGain gain =
      dense_ ? updateCovarianceDense(state.P, noise, termCount_) : updateCovariance(state.P, noise, termCount_);
  state.holdWindow.afterZeroMotionUpdate(gain.K);
}

TermVector CovarianceAnalysis::observability(const CovarianceState& state) const {
  TermVector degree = TermVector::Ones();
  degree.head(termCount_) = priorVariance_.head(termCount_)
                                .cwiseQuotient(state.P.diagonal().tail<kSensorStateCount>().head(termCount_))
                                .cwiseSqrt();
  return degree;
}

TermVector CovarianceAnalysis::sigma(const CovarianceState& state) {
  return state.P.diagonal().tail<kSensorStateCount>().cwiseSqrt();
}

namespace {

/// The path as planned: the planned motion, not a hand's (the filter's carry model
/// stays), nor its bad moments.
Trajectory idealTrajectory(const RotationSequence& sequence, const SensorSpec& spec) {
  SensorSpec ideal = spec;
  ideal.handMotion = {};
  ideal.simulation.badMoments = {};
  return buildTrajectory(sequence, ideal, 0);
}

}  // namespace

PathAnalysis analyzePath(const RotationSequence& sequence, const SensorSpec& spec, double step) {
  const Trajectory trajectory = idealTrajectory(sequence, spec);
  const CovarianceAnalysis analysis(spec, step);
  CovarianceState state = analysis.start(trajectory, sequence.initialStill);
  analysis.propagate(state, trajectory, 0.0, trajectory.duration());
  return {trajectory.duration(), analysis.observability(state), CovarianceAnalysis::sigma(state), spec.termCount()};
}

ObservabilityCurve predictedObservability(const RotationSequence& sequence, const SensorSpec& spec,
                                          double interval) {
  const Trajectory trajectory = idealTrajectory(sequence, spec);
  const CovarianceAnalysis analysis(spec);
  CovarianceState state = analysis.start(trajectory, sequence.initialStill);
  ObservabilityCurve curve;
  const double end = trajectory.duration();
  for (double t = 0.0;; t = std::min(t + interval, end)) {
    curve.times.push_back(t);
    curve.degrees.push_back(analysis.observability(state));
    if (t >= end) break;
    analysis.propagate(state, trajectory, t, std::min(t + interval, end));
  }
  return curve;
}

}  // namespace imucal
