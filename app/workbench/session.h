#pragma once
// The guided calibration session as an explicit state machine (DESIGN.md sections 1, 10):
//
//   SetUp -> Planned -> InitialStill -> { Rotate -> CheckFace -> Dwell } per step
//         -> FinalStill [-> ExtraTurnsOffered -> Rotate ...] -> Finishing -> Results
//                                                        (Stopped from anywhere)
//
// Re-planning (ReplanPolicy): when the unit comes to rest on another face than planned,
// the session takes the turns as made (turns_made.h) and asks for a plan from there
// (replanNeeded); so it may after every step, and at the end of the final still, where
// a plan with more turns is offered to the operator (the paper's iteration, Sec. V-B).
// While a plan is asked for, the unit holds still, kReplanSettle s at least (the filter,
// a second behind its input with G, then has the covariance the plan starts from). A
// batch of samples stops there while the plan has not come, so the session goes the
// same whatever the batches and the speed.
//
// A recorded log is followed, not guided (followLog; DESIGN.md section 13, rule 3): its
// own path (log_path.h) is the plan, and the states follow that path's times (still,
// then each motion and the still after it) instead of the still detector, so that
// nothing is asked of an operator who is not there: no still period starts again, no
// face is wrong, no plan is made; the log's end is the session's.
//
// It sees every sample, runs the one still detector (still_detector.h, with its
// hysteresis) and decides what the operator must do now: hold still with a countdown,
// rotate, put the unit on the expected face, or hold still again after moving during a
// still period (that period starts again). It also follows the unit's attitude as
// measured (attitude_tracker.h, levelled whenever the detector says still) and how far
// the turn due has gone. It knows no widget, no thread and no filter: the controller
// feeds it samples and the filter's latest estimate, and acts on its signals.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "imucal/model/attitude.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/plan/log_path.h"
#include "imucal/plan/path_planner.h"
#include "imucal/signal/attitude_tracker.h"
#include "imucal/signal/still_detector.h"

namespace imucal::workbench {

enum class SessionState {
  SetUp,         ///< no plan yet
  Planned,       ///< a plan, waiting for start
  InitialStill,  ///< the still period the filter starts from
  Rotate,        ///< waiting for the turn of the current step, or in it
  CheckFace,     ///< the unit stopped: is the expected face down?
  Dwell,         ///< still after a step's turn
  FinalStill,
  ExtraTurnsOffered,  ///< the final still is done, more turns would reach the target
  Finishing,     ///< data complete, the filter is finishing
  Results,
  Stopped
};

/// What to tell the operator now.
struct Guidance {
  enum class Cue { None, HoldStill, Rotate, WrongFace, MovedRestart, ExtraTurns, Wait, Done };
  SessionState state = SessionState::SetUp;
  Cue cue = Cue::None;
  QString instruction;       ///< "hold still 23 s", "rotate +90° about +y", ...
  int step = 0;              ///< the current step, 1-based; 0 before the first turn
  int stepCount = 0;
  double progress = 0.0;     ///< 0..1 over the plan's time
  int stillRestarts = 0;     ///< still periods started again because the unit moved
  bool operator==(const Guidance& o) const;
  bool operator!=(const Guidance& o) const { return !(*this == o); }
};

/// When the session asks for a plan from where the unit lies. Off by default.
struct ReplanPolicy {
  bool wrongFace = false;      ///< the unit came to rest on another face than planned
  bool afterEachStep = false;  ///< after every step
  bool extraTurns = false;     ///< at the end, when more turns would gain
  /// Extra turns wait for the operator (ExtraTurnsOffered); else they are made at once.
  bool askBeforeExtraTurns = true;
};

/// What a plan from here starts from (path_planner.h, PlanStart), but the covariance.
struct ReplanRequest {
  enum class Reason { WrongFace, AfterStep, End };
  Reason reason = Reason::WrongFace;
  std::vector<PlannedStep> made;  ///< the steps made so far, their turns as made
  Quaternion attitude = Quaternion::Identity();  ///< the face-aligned attitude now
  /// Sample time of the request: the plan starts from the filter's covariance at its
  /// first update at or after it.
  double at = 0.0;
  /// The unit rests until this sample time at least, from `at` on (s).
  double stillUntil = 0.0;
};

/// The short name of a state ("initial still", "rotate", ...), translated.
QString stateName(SessionState state);

class Session : public QObject {
  Q_OBJECT

 public:
  /// s the unit rests after a request for a plan, at least.
  static constexpr double kReplanSettle = 2.0;

  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  /// A new spec: back to SetUp (the plan is dropped).
  void setSpec(const SensorSpec& spec);
  const SensorSpec& spec() const { return spec_; }
  /// The plan to follow: SetUp -> Planned.
  void setPlan(const Plan& plan);
  const std::optional<Plan>& plan() const { return plan_; }
  /// A recorded log to follow: its path and that path as a plan (planOfLogPath).
  /// SetUp -> Planned; setPlan() and setSpec() end it.
  void followLog(const LogPath& path, const Plan& plan);
  /// The log followed, if the session follows one.
  const std::optional<LogPath>& logPath() const { return logPath_; }
  /// The followed log's plan predicted again (its steps the same, planOfLogPath with
  /// another spec in force): planChanged.
  void repredictLog(const Plan& plan);

  /// Planned -> InitialStill: the next sample is the first of the session.
  void start();
  /// Any running state -> Stopped.
  void stop();

  void setReplanPolicy(const ReplanPolicy& policy) { policy_ = policy; }
  const ReplanPolicy& replanPolicy() const { return policy_; }
  /// The plan asked for (replanNeeded) that has not come yet.
  const std::optional<ReplanRequest>& pendingReplan() const { return pending_; }
  /// The session cannot take another sample before that plan comes: the unit rested
  /// until the request's stillUntil.
  bool waitsForPlan() const { return pending_ && lastTime_ >= pending_->stillUntil - 1e-9; }
  /// The plan asked for: its steps begin with the request's made steps. At the end, a
  /// plan with more steps is offered (ExtraTurnsOffered), whether or not it reaches
  /// every target (the instruction says how many it brings there), and none ends the
  /// data.
  void replan(const Plan& plan);
  /// No plan could be made: the session goes on without one (the plan so far).
  void replanFailed();
  /// The plan offered at the end (ExtraTurnsOffered).
  const std::optional<Plan>& offeredPlan() const { return offer_; }
  /// ExtraTurnsOffered -> Rotate, on the offered plan; or -> Finishing.
  void acceptExtraTurns();
  void declineExtraTurns();
  /// The data is complete (or ended): -> Finishing; results are then expected.
  void markFinishing();
  /// Finishing -> Results.
  void markResults();

  /// Feeds samples (times increasing); ignored unless running. Returns how many it
  /// used: it stops after the sample that ends the session's data, after the sample at
  /// which it cannot go on without the plan it asked for (the caller gives the rest
  /// again once replan() came), and, when the source makes the requested turns
  /// (setSourceMakesTurns), after the sample at which it asks for a turn or offers extra
  /// turns, since the source's samples after that are void (it takes none while the
  /// offer waits for an answer).
  std::size_t process(const std::vector<ImuSample>& samples);
  /// The simulated unit makes each turn from the sample after the request: a batch
  /// stops there, so that a session is the same at every speed and batch size.
  void setSourceMakesTurns(bool makesTurns) { sourceMakesTurns_ = makesTurns; }
  /// The time of the last sample processed (s).
  double time() const { return lastTime_; }
  /// The time of the session's first sample (s): where the plan's time 0 falls.
  double startTime() const { return startTime_; }

  SessionState state() const { return state_; }
  bool isRunning() const;
  const Guidance& guidance() const { return guidance_; }
  /// The nominal attitude of the unit now (the face it is on, as planned), for the cube.
  const Quaternion& attitude() const { return attitude_; }
  /// The turn of the current step while one is due; nothing otherwise.
  std::optional<Turn> currentTurn() const;
  /// The attitude the unit should reach: after the turn due, or the one it is on. A
  /// log's motion ends where the log's path says, whatever its axis.
  Quaternion targetAttitude() const;
  /// When the unit started each turn so far (s, sample time).
  const std::vector<double>& rotationTimes() const { return rotationTimes_; }
  /// The mean time the steps so far took beyond their turn and dwell as planned (s, 0
  /// before the second turn): the still detector's lag and the operator's pace, which
  /// the plans made as the session goes count on (PlanOptions::settle).
  double extraStepTime() const;
  /// The attitude as measured, and the angle and rate of the turn due (attitudeMeasured).
  const AttitudeTracker& measured() const { return tracker_; }
  /// The filter's latest estimate of the unit's error terms, which the measured attitude
  /// is compensated with from the next sample on.
  void setEstimate(const ErrorTerms& terms) { tracker_.setCompensation(terms); }

 signals:
  void stateChanged(imucal::workbench::SessionState state);
  /// At most once per batch of samples, when something the operator sees changed.
  void guidanceChanged(const imucal::workbench::Guidance& guidance);
  /// The operator should now make this turn (the simulated unit makes it).
  void turnRequested(const imucal::Turn& turn);
  /// A plan from here is wanted (replan() or replanFailed() answers).
  void replanNeeded(const imucal::workbench::ReplanRequest& request);
  /// plan() changed while the session runs (a turn made another way, a new plan).
  void planChanged();
  /// The unit started a turn at sample time t.
  void rotationStarted(double t);
  /// Once per batch of samples while running: measured() moved on.
  void attitudeMeasured();

 private:
  void processSample(const ImuSample& sample);
  /// A log's sample at time t: the state its path has there.
  void followLogTo(double t);
  QString logInstructionText() const;
  void enterState(SessionState state);
  void enterRotate();
  void checkFace();
  /// The step due was made another way, by `turns` to `attitude`: they take its place
  /// in the plan, whose later steps wait for a new one.
  void takeTurnsMade(const std::vector<Turn>& turns, const Quaternion& attitude);
  void requestReplan(ReplanRequest::Reason reason);
  /// plan_'s sequence, the nominal attitudes and the faces down from its steps.
  void refreshSteps();
  /// `plan` is the plan from now on (planChanged).
  void replacePlan(const Plan& plan);
  /// A still period that is done (a plan was waited for): what follows it.
  void completeStillIfDone();
  /// Whether the mean specific force is within kFaceTolerance of a body axis.
  bool onAFace() const;
  void completeStill();
  double stillTarget() const;
  /// Planned time done so far (s), for the progress.
  double timeDone() const;
  Guidance makeGuidance() const;
  QString instructionText() const;
  void publishGuidance();

  SensorSpec spec_;
  std::optional<Plan> plan_;
  std::optional<LogPath> logPath_;
  std::vector<Quaternion> stepAttitudes_;  ///< nominal attitude before step i (and after the last)
  SessionState state_ = SessionState::SetUp;
  std::unique_ptr<StillDetector> detector_;
  bool still_ = false;
  bool wasStill_ = false;     ///< still at some point in the current still period
  bool moved_ = false;        ///< moved during the current still period
  bool turnSeen_ = false;     ///< the unit moved since the current Rotate began
  bool wrongFace_ = false;
  bool notOnAFace_ = false;   ///< at rest, but not on a face (re-planning needs one)
  ReplanPolicy policy_;
  std::optional<ReplanRequest> pending_;
  std::optional<Plan> offer_;
  bool endChecked_ = false;  ///< the final still's plan from here came
  double restUntil_ = 0.0;   ///< the last request's stillUntil: no turn before it
  std::size_t step_ = 0;      ///< index of the current step
  double stillElapsed_ = 0.0; ///< s of the current still period so far
  /// The detector's time in state when the current still period began (a final still
  /// that follows a dwell without motion between them starts where the dwell ended).
  double stillOffset_ = 0.0;
  double turnStart_ = 0.0;
  double lastTime_ = 0.0;
  double startTime_ = 0.0;
  bool started_ = false;  ///< a sample came since start()
  bool sourceMakesTurns_ = false;
  bool turnRequestedNow_ = false;  ///< a turn was asked for at the sample just processed
  Eigen::Vector3d meanAccel_ = Eigen::Vector3d::Zero();  ///< short moving average of f^b
  bool haveAccel_ = false;
  int stillRestarts_ = 0;
  Quaternion attitude_ = Quaternion::Identity();
  std::vector<double> rotationTimes_;
  std::vector<double> stepExtras_;  ///< per step: its time beyond the planned turn and dwell
  double plannedSinceRotation_ = 0.0;  ///< planned time from the last turn's start to the next
  bool waitedSinceRotation_ = false;   ///< for a plan or an answer, since the last turn began
  Guidance guidance_;
  AttitudeTracker tracker_{earth::Site{}, Quaternion::Identity()};
};

}  // namespace imucal::workbench

Q_DECLARE_METATYPE(imucal::workbench::Guidance)
Q_DECLARE_METATYPE(imucal::workbench::ReplanRequest)
