#include "workbench/session.h"

#include <algorithm>
#include <cmath>

#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"
#include "imucal/plan/turns_made.h"
#include "imucal/widgets/display_text.h"
#include "imucal/sim/trajectory.h"

namespace imucal::workbench {

namespace {

/// Time constant of the moving average of the specific force that tells the face (s).
constexpr double kFaceAverageTime = 0.25;
/// A unit at rest is on a face when its specific force is this near a body axis.
constexpr double kFaceTolerance = 20.0 * units::kDeg;

/// "+90" for a turn's angle in degrees.
QString signedDegrees(double angle) {
  return QStringLiteral("+") + QString::number(angle / units::kDeg, 'f', 0);
}

}  // namespace

bool Guidance::operator==(const Guidance& o) const {
  return state == o.state && cue == o.cue && instruction == o.instruction && step == o.step &&
         stepCount == o.stepCount && std::lround(progress * 1000.0) == std::lround(o.progress * 1000.0) &&
         stillRestarts == o.stillRestarts;
}

QString stateName(SessionState state) {
  switch (state) {
    case SessionState::SetUp: return Session::tr("set-up");
    case SessionState::Planned: return Session::tr("planned");
    case SessionState::InitialStill: return Session::tr("initial still period");
    case SessionState::Rotate: return Session::tr("rotate");
    case SessionState::CheckFace: return Session::tr("check the face");
    case SessionState::Dwell: return Session::tr("dwell");
    case SessionState::FinalStill: return Session::tr("final still period");
    case SessionState::ExtraTurnsOffered: return Session::tr("extra turns offered");
    case SessionState::Finishing: return Session::tr("finishing");
    case SessionState::Results: return Session::tr("results");
    case SessionState::Stopped: return Session::tr("stopped");
  }
  return {};
}

Session::Session(QObject* parent) : QObject(parent), spec_(SensorSpec::defaults()) {
  guidance_ = makeGuidance();
}

Session::~Session() = default;

void Session::setSpec(const SensorSpec& spec) {
  spec_ = spec;
  plan_.reset();
  logPath_.reset();
  stillRestarts_ = 0;
  stepAttitudes_.clear();
  attitude_ = levelAttitude(spec.site.heading);
  enterState(SessionState::SetUp);
  publishGuidance();
}

void Session::setPlan(const Plan& plan) {
  plan_ = plan;
  logPath_.reset();
  stillRestarts_ = 0;
  stepAttitudes_ = nominalAttitudes(plan.sequence, spec_.site.heading);
  attitude_ = stepAttitudes_.front();
  enterState(SessionState::Planned);
  publishGuidance();
}

void Session::followLog(const LogPath& path, const Plan& plan) {
  setPlan(plan);
  logPath_ = path;
  stepAttitudes_ = path.attitudes();
  attitude_ = stepAttitudes_.front();
  publishGuidance();
}

void Session::repredictLog(const Plan& plan) {
  plan_ = plan;
  emit planChanged();
}

bool Session::isRunning() const {
  switch (state_) {
    case SessionState::InitialStill:
    case SessionState::Rotate:
    case SessionState::CheckFace:
    case SessionState::Dwell:
    case SessionState::FinalStill:
    case SessionState::ExtraTurnsOffered: return true;
    default: return false;
  }
}

void Session::start() {
  if (state_ != SessionState::Planned && state_ != SessionState::Results && state_ != SessionState::Stopped)
    return;
  if (!plan_) return;
  detector_ = std::make_unique<StillDetector>(StillDetectorConfig::forSpec(spec_), spec_.sampleRate);
  still_ = wasStill_ = moved_ = turnSeen_ = wrongFace_ = notOnAFace_ = haveAccel_ = false;
  pending_.reset();
  offer_.reset();
  endChecked_ = false;
  restUntil_ = 0.0;
  step_ = 0;
  stillElapsed_ = stillOffset_ = 0.0;
  stillRestarts_ = 0;
  rotationTimes_.clear();
  stepExtras_.clear();
  waitedSinceRotation_ = false;
  attitude_ = stepAttitudes_.front();
  tracker_ = AttitudeTracker(siteOf(spec_), attitude_);
  started_ = false;
  enterState(SessionState::InitialStill);
  publishGuidance();
}

void Session::stop() {
  if (!isRunning() && state_ != SessionState::Finishing) return;
  enterState(SessionState::Stopped);
  publishGuidance();
}

void Session::markFinishing() {
  if (!isRunning()) return;
  enterState(SessionState::Finishing);
  publishGuidance();
}

void Session::markResults() {
  enterState(SessionState::Results);
  publishGuidance();
}

Quaternion Session::targetAttitude() const {
  const std::optional<Turn> turn = currentTurn();
  if (!turn) return attitude_;
  if (logPath_) return stepAttitudes_[step_ + 1];
  return attitudeAfterTurn(attitude_, turn->axis, turn->angle);
}

std::optional<Turn> Session::currentTurn() const {
  if (!plan_ || step_ >= plan_->steps.size()) return std::nullopt;
  if (state_ != SessionState::Rotate && state_ != SessionState::CheckFace) return std::nullopt;
  return plan_->steps[step_].turn;
}

std::size_t Session::process(const std::vector<ImuSample>& samples) {
  if (!isRunning()) return 0;
  std::size_t used = 0;
  // A source that makes the turns also waits for the operator's answer to an offer.
  const auto waitsForAnswer = [this]() { return sourceMakesTurns_ && state_ == SessionState::ExtraTurnsOffered; };
  while (used < samples.size() && isRunning() && !waitsForPlan() && !waitsForAnswer()) {
    turnRequestedNow_ = false;
    processSample(samples[used++]);
    if (turnRequestedNow_ && sourceMakesTurns_) break;
  }
  publishGuidance();
  emit attitudeMeasured();
  return used;
}

void Session::processSample(const ImuSample& s) {
  if (!started_) startTime_ = s.t;
  started_ = true;
  still_ = detector_->push(s);
  tracker_.push(s, still_);
  lastTime_ = s.t;
  const double alpha = std::min(1.0, 1.0 / (kFaceAverageTime * spec_.sampleRate));
  meanAccel_ = haveAccel_ ? Eigen::Vector3d(meanAccel_ + alpha * (s.accel - meanAccel_)) : s.accel;
  haveAccel_ = true;
  if (logPath_) {
    followLogTo(s.t);
    return;
  }

  switch (state_) {
    case SessionState::InitialStill:
    case SessionState::Dwell:
    case SessionState::FinalStill:
      if (still_) {
        wasStill_ = true;
        // The detector's time in state counts from where the quiet window began.
        stillElapsed_ = detector_->timeInState() - stillOffset_;
        // At the end, the plan from here is asked for while the final still has
        // kReplanSettle left, so that it is there when the still is done.
        if (state_ == SessionState::FinalStill && policy_.extraTurns && !endChecked_ && !pending_ &&
            stillElapsed_ >= stillTarget() - kReplanSettle)
          requestReplan(ReplanRequest::Reason::End);
        if (stillElapsed_ >= stillTarget()) completeStill();
      } else if (wasStill_) {
        // Moved during a still period: it starts again.
        wasStill_ = false;
        moved_ = true;
        stillElapsed_ = 0.0;
        stillOffset_ = 0.0;
        ++stillRestarts_;
      }
      break;
    case SessionState::Rotate:
      if (!still_) {
        if (!turnSeen_) {
          turnSeen_ = true;
          turnStart_ = s.t;
          // A step that waited for a plan or for the operator's answer tells nothing of the pace.
          if (!rotationTimes_.empty() && !waitedSinceRotation_)
            stepExtras_.push_back(std::max(0.0, s.t - rotationTimes_.back() - plannedSinceRotation_));
          waitedSinceRotation_ = false;
          plannedSinceRotation_ = plan_->steps[step_].turn.duration() + plan_->steps[step_].turn.dwell;
          rotationTimes_.push_back(s.t);
          emit rotationStarted(s.t);
        }
      } else if (turnSeen_) {
        enterState(SessionState::CheckFace);
        checkFace();
      }
      break;
    case SessionState::CheckFace:
      if (!still_) {
        wrongFace_ = false;  // being moved onto another face
        enterState(SessionState::Rotate);
      }
      break;
    default: break;
  }
}

void Session::followLogTo(double t) {
  const std::vector<LogMotion>& motions = logPath_->motions;
  // The motions begun by t; the one under way, if it has not ended.
  std::size_t begun = rotationTimes_.size();
  while (begun < motions.size() && t >= motions[begun].start) {
    step_ = begun;
    rotationTimes_.push_back(motions[begun].start);
    emit rotationStarted(motions[begun].start);
    const LogMotion& motion = motions[begun];
    if (motion.aboutBodyAxis()) tracker_.beginTurn(motion.turn());
    else tracker_.endTurn();
    ++begun;
  }
  if (begun == 0) {
    enterState(SessionState::InitialStill);
    return;
  }
  const LogMotion& motion = motions[begun - 1];
  if (t < motion.end) {
    step_ = begun - 1;
    attitude_ = stepAttitudes_[step_];
    enterState(SessionState::Rotate);
    return;
  }
  if (state_ == SessionState::Rotate) tracker_.endTurn();
  step_ = begun;
  attitude_ = stepAttitudes_[step_];
  enterState(begun == motions.size() ? SessionState::FinalStill : SessionState::Dwell);
}

double Session::stillTarget() const {
  switch (state_) {
    case SessionState::InitialStill: return plan_->sequence.initialStill;
    case SessionState::FinalStill: return plan_->sequence.finalStill;
    case SessionState::Dwell: return plan_->steps[step_ - 1].turn.dwell;
    default: return 0.0;
  }
}

void Session::completeStill() {
  // After a request for a plan the unit rests until the plan came and until the
  // request's stillUntil, whenever the plan came: the same session at any speed.
  if (pending_ || lastTime_ < restUntil_ - 1e-9) return;
  if (state_ == SessionState::FinalStill && offer_) {
    enterState(SessionState::ExtraTurnsOffered);
    if (!policy_.askBeforeExtraTurns) acceptExtraTurns();
    return;
  }
  moved_ = false;
  wasStill_ = false;
  stillElapsed_ = 0.0;
  if (state_ == SessionState::FinalStill) {
    enterState(SessionState::Finishing);  // the data is all there: the controller finishes
    return;
  }
  if (step_ < plan_->steps.size()) {
    enterRotate();
  } else {
    enterState(SessionState::FinalStill);
    wasStill_ = still_;
    stillOffset_ = still_ ? detector_->timeInState() : 0.0;
  }
}

void Session::enterRotate() {
  turnSeen_ = false;
  wrongFace_ = false;
  enterState(SessionState::Rotate);
  tracker_.beginTurn(plan_->steps[step_].turn);
  turnRequestedNow_ = true;
  emit turnRequested(plan_->steps[step_].turn);
}

void Session::checkFace() {
  const SignedAxis down = downAxisFromSpecificForce(meanAccel_);
  const PlannedStep& planned = plan_->steps[step_];
  if (down != planned.downAfter) {
    wrongFace_ = true;
    notOnAFace_ = !onAFace();
    if (!policy_.wrongFace || notOnAFace_) return;
    // Another face: the turns as made take the step's place, and a plan from here follows.
    const TurnsMade made = turnsMade(stepAttitudes_[step_], down, tracker_.attitude(), planned.turn);
    wrongFace_ = false;
    if (made.turns.empty()) {  // back where it was: the same turn again
      enterRotate();
      return;
    }
    takeTurnsMade(made.turns, made.attitude);
    requestReplan(ReplanRequest::Reason::WrongFace);
  } else {
    wrongFace_ = false;
    ++step_;
    attitude_ = stepAttitudes_[step_];
    // After the last step the end's request follows, which asks before more turns.
    if (policy_.afterEachStep && step_ < plan_->steps.size()) requestReplan(ReplanRequest::Reason::AfterStep);
  }
  tracker_.endTurn();
  // The still period after the turn began when the unit stopped.
  enterState(SessionState::Dwell);
  wasStill_ = true;
  stillOffset_ = 0.0;
  stillElapsed_ = detector_->timeInState();
  if (stillElapsed_ >= stillTarget()) completeStill();
}

bool Session::onAFace() const {
  const Eigen::Vector3d down = downAxisFromSpecificForce(meanAccel_).vector();
  return std::acos(std::min(1.0, -down.dot(meanAccel_.normalized()))) < kFaceTolerance;
}

void Session::takeTurnsMade(const std::vector<Turn>& turns, const Quaternion& attitude) {
  std::vector<PlannedStep> steps(plan_->steps.begin(), plan_->steps.begin() + long(step_));
  double start = turnStart_ - startTime_;
  for (const Turn& turn : turns) {
    PlannedStep step;
    step.turn = turn;
    step.start = start;
    steps.push_back(step);
    start += turn.duration() + turn.dwell;
  }
  const std::size_t made = steps.size();
  // The planned turns after it stay, from the face the unit is on, until a new plan comes
  // (or none can be made).
  steps.insert(steps.end(), plan_->steps.begin() + long(step_) + 1, plan_->steps.end());
  Plan changed = *plan_;
  changed.steps = steps;
  step_ = made;
  attitude_ = attitude;
  replacePlan(changed);
}

void Session::replacePlan(const Plan& plan) {
  plan_ = plan;
  refreshSteps();
  emit planChanged();
}

void Session::refreshSteps() {
  plan_->sequence.turns.clear();
  for (const PlannedStep& step : plan_->steps) plan_->sequence.turns.push_back(step.turn);
  stepAttitudes_ = nominalAttitudes(plan_->sequence, spec_.site.heading);
  for (std::size_t i = 0; i < plan_->steps.size(); ++i) plan_->steps[i].downAfter = downAxis(stepAttitudes_[i + 1]);
}

double Session::extraStepTime() const {
  if (stepExtras_.empty()) return 0.0;
  std::vector<double> extras = stepExtras_;  // the median: one long hesitation is not the pace
  const auto middle = extras.begin() + long(extras.size() / 2);
  std::nth_element(extras.begin(), middle, extras.end());
  return *middle;
}

void Session::requestReplan(ReplanRequest::Reason reason) {
  ReplanRequest request;
  request.reason = reason;
  request.made.assign(plan_->steps.begin(), plan_->steps.begin() + long(step_));
  request.attitude = attitude_;
  request.at = lastTime_;
  // At rest for the dwell (the final still) still due, kReplanSettle at least.
  const double due = state_ == SessionState::FinalStill ? stillTarget() - stillElapsed_
                     : step_ > 0 ? plan_->steps[step_ - 1].turn.dwell - detector_->timeInState()
                                 : 0.0;
  request.stillUntil = lastTime_ + std::max(kReplanSettle, due);
  restUntil_ = request.stillUntil;
  pending_ = request;
  waitedSinceRotation_ = true;
  emit replanNeeded(request);
}

void Session::replan(const Plan& plan) {
  if (!pending_) return;
  const ReplanRequest request = *pending_;
  pending_.reset();
  if (request.reason == ReplanRequest::Reason::End) {  // offered when the final still is done
    endChecked_ = true;
    if (plan.steps.size() > request.made.size()) offer_ = plan;
    completeStillIfDone();
    publishGuidance();
    return;
  }
  replacePlan(plan);
  completeStillIfDone();
  publishGuidance();
}

void Session::completeStillIfDone() {
  const bool resting = state_ == SessionState::Dwell || state_ == SessionState::FinalStill;
  if (resting && still_ && stillElapsed_ >= stillTarget()) completeStill();
}

void Session::replanFailed() {
  if (!pending_) return;
  if (pending_->reason == ReplanRequest::Reason::End) endChecked_ = true;
  pending_.reset();
  completeStillIfDone();
  publishGuidance();
}

void Session::acceptExtraTurns() {
  if (state_ != SessionState::ExtraTurnsOffered || !offer_) return;
  const Plan offered = *offer_;
  offer_.reset();
  endChecked_ = false;
  replacePlan(offered);
  enterRotate();
  publishGuidance();
}

void Session::declineExtraTurns() {
  if (state_ != SessionState::ExtraTurnsOffered) return;
  offer_.reset();
  enterState(SessionState::Finishing);
  publishGuidance();
}

void Session::enterState(SessionState state) {
  if (state == state_) return;
  state_ = state;
  emit stateChanged(state);
}

double Session::timeDone() const {
  if (!plan_) return 0.0;
  const RotationSequence& seq = plan_->sequence;
  double done = 0.0;
  const auto stepTime = [&](std::size_t i) {
    return plan_->steps[i].turn.duration() + plan_->steps[i].turn.dwell;
  };
  switch (state_) {
    case SessionState::Planned:
    case SessionState::SetUp: return 0.0;
    case SessionState::Finishing:
    case SessionState::ExtraTurnsOffered:
    case SessionState::Results: return plan_->totalTime;
    case SessionState::InitialStill: return std::min(stillElapsed_, seq.initialStill);
    default: break;
  }
  done = seq.initialStill;
  for (std::size_t i = 0; i < step_ && i < plan_->steps.size(); ++i) done += stepTime(i);
  if (state_ == SessionState::Rotate && turnSeen_ && step_ < plan_->steps.size())
    done += std::min(lastTime_ - turnStart_, plan_->steps[step_].turn.duration());
  else if (state_ == SessionState::Dwell)
    done -= std::max(0.0, stillTarget() - stillElapsed_);
  else if (state_ == SessionState::FinalStill)
    done += std::min(stillElapsed_, seq.finalStill);
  return std::min(done, plan_->totalTime);
}

QString Session::logInstructionText() const {
  const LogPath& path = *logPath_;
  const int turns = static_cast<int>(path.motions.size());
  switch (state_) {
    case SessionState::Planned:
      return tr("a recorded log: %n turns found in %1 s; start to replay it", nullptr, turns)
          .arg(widgets::fixedText(path.duration(), 0));
    case SessionState::InitialStill:
      if (lastTime_ < path.startTime)
        return tr("the log: moving until the filter's start at t = %1 s").arg(widgets::fixedText(path.startTime, 2));
      return tr("the log: the still period the filter starts from, %1 s")
          .arg(widgets::fixedText(path.initialStill, 1));
    case SessionState::Rotate: {
      const LogMotion& motion = path.motions[step_];
      const QString angle = QString::number(std::lround(motion.angle / units::kDeg));
      return motion.aboutBodyAxis() ? tr("the log: turn %1 of %2, %3° about %4")
                                          .arg(step_ + 1)
                                          .arg(turns)
                                          .arg(angle, widgets::axisText(motion.nearestAxis))
                                    : tr("the log: turn %1 of %2, %3° about an oblique axis")
                                          .arg(step_ + 1)
                                          .arg(turns)
                                          .arg(angle);
    }
    case SessionState::Dwell: {
      const LogMotion& motion = path.motions[step_ - 1];
      return motion.onFace ? tr("the log: still after turn %1, %2 s, %3 down")
                                 .arg(step_)
                                 .arg(widgets::fixedText(motion.rest, 1), widgets::axisText(motion.downAfter))
                           : tr("the log: still after turn %1, %2 s, on no face")
                                 .arg(step_)
                                 .arg(widgets::fixedText(motion.rest, 1));
    }
    case SessionState::FinalStill:
      return tr("the log: the still at its end, %1 s").arg(widgets::fixedText(path.finalStill(), 1));
    case SessionState::Finishing: return tr("end of the log: the calibration is running");
    case SessionState::Results: return tr("results ready");
    case SessionState::Stopped: return tr("stopped");
    default: return {};
  }
}

QString Session::instructionText() const {
  if (logPath_ && state_ != SessionState::SetUp) return logInstructionText();
  const auto holdStill = [&]() {
    if (!still_ && moved_) return tr("moved during the still period: hold still, it starts again");
    if (!still_) return tr("hold still");
    if (pending_) return tr("hold still: planning the next turns from here");
    const double left = std::max(stillTarget() - stillElapsed_, restUntil_ - lastTime_);
    const int seconds = static_cast<int>(std::ceil(std::max(0.0, left)));
    return tr("hold still %1 s").arg(seconds);
  };
  switch (state_) {
    case SessionState::SetUp: return tr("set up the sensor spec, then plan the session");
    case SessionState::Planned:
      return tr("place the unit with %1 down, then start")
          .arg(widgets::axisText(downAxis(stepAttitudes_.front())));
    case SessionState::InitialStill:
    case SessionState::Dwell:
    case SessionState::FinalStill: return holdStill();
    case SessionState::Rotate: {
      const Turn& turn = plan_->steps[step_].turn;
      return tr("rotate %1° about %2").arg(signedDegrees(turn.angle), widgets::axisText(turn.axis));
    }
    case SessionState::CheckFace:
      if (wrongFace_ && notOnAFace_ && policy_.wrongFace) return tr("not on a face: set the unit down flat on a face");
      if (wrongFace_)
        return tr("wrong face: expected %1 down").arg(widgets::axisText(plan_->steps[step_].downAfter));
      return tr("hold still: checking the face");
    case SessionState::ExtraTurnsOffered: {
      const PlanTarget target(spec_);
      int met = 0;
      for (int i = 0; i < spec_.termCount(); ++i) met += target.met(offer_->finalObservability, i) ? 1 : 0;
      const int more = static_cast<int>(offer_->steps.size() - step_);
      return tr("extra turns: %n would bring %1 of %2 terms to their target; make them, or finish now", nullptr, more)
          .arg(met)
          .arg(spec_.termCount());
    }
    case SessionState::Finishing: return tr("done turning: the filter is finishing");
    case SessionState::Results: return tr("results ready");
    case SessionState::Stopped: return tr("stopped");
  }
  return {};
}

Guidance Session::makeGuidance() const {
  Guidance g;
  g.state = state_;
  g.instruction = instructionText();
  g.stepCount = plan_ ? static_cast<int>(plan_->steps.size()) : 0;
  g.stillRestarts = stillRestarts_;
  switch (state_) {
    case SessionState::InitialStill:
    case SessionState::Dwell:
    case SessionState::FinalStill:
      g.cue = !still_ && moved_ ? Guidance::Cue::MovedRestart : Guidance::Cue::HoldStill;
      break;
    case SessionState::Rotate: g.cue = Guidance::Cue::Rotate; break;
    case SessionState::ExtraTurnsOffered: g.cue = Guidance::Cue::ExtraTurns; break;
    case SessionState::CheckFace: g.cue = wrongFace_ ? Guidance::Cue::WrongFace : Guidance::Cue::HoldStill; break;
    case SessionState::Finishing: g.cue = Guidance::Cue::Wait; break;
    case SessionState::Results: g.cue = Guidance::Cue::Done; break;
    default: break;
  }
  const bool turning = state_ == SessionState::Rotate || state_ == SessionState::CheckFace;
  g.step = static_cast<int>(step_) + (turning ? 1 : 0);
  if (state_ == SessionState::FinalStill || state_ == SessionState::ExtraTurnsOffered ||
      state_ == SessionState::Finishing || state_ == SessionState::Results)
    g.step = g.stepCount;
  if (state_ == SessionState::SetUp || state_ == SessionState::Planned) g.step = 0;
  g.progress = plan_ && plan_->totalTime > 0.0 ? timeDone() / plan_->totalTime : 0.0;
  if (logPath_ && state_ != SessionState::SetUp && state_ != SessionState::Planned)
    g.progress = std::clamp((lastTime_ - logPath_->startTime) / std::max(logPath_->duration(), 1e-9), 0.0, 1.0);
  return g;
}

void Session::publishGuidance() {
  const Guidance g = makeGuidance();
  if (g == guidance_) return;
  guidance_ = g;
  emit guidanceChanged(guidance_);
}

}  // namespace imucal::workbench
