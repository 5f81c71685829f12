#pragma once
// The guided calibration session as an explicit state machine (DESIGN.md sections 1, 10):
//
//   SetUp -> Planned -> InitialStill -> { Rotate -> CheckFace -> Dwell } per step
//         -> FinalStill -> Finishing -> Results          (Stopped from anywhere)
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
#include "imucal/plan/path_planner.h"
#include "imucal/model/sensor_spec.h"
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
  Finishing,     ///< data complete, the filter is finishing
  Results,
  Stopped
};

/// What to tell the operator now.
struct Guidance {
  enum class Cue { None, HoldStill, Rotate, WrongFace, MovedRestart, Wait, Done };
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

/// The short name of a state ("initial still", "rotate", ...), translated.
QString stateName(SessionState state);

class Session : public QObject {
  Q_OBJECT

 public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  /// A new spec: back to SetUp (the plan is dropped).
  void setSpec(const SensorSpec& spec);
  const SensorSpec& spec() const { return spec_; }
  /// The plan to follow: SetUp -> Planned.
  void setPlan(const Plan& plan);
  const std::optional<Plan>& plan() const { return plan_; }

  /// Planned -> InitialStill: the next sample is the first of the session.
  void start();
  /// Any running state -> Stopped.
  void stop();
  /// The data is complete (or ended): -> Finishing; results are then expected.
  void markFinishing();
  /// Finishing -> Results.
  void markResults();

  /// Feeds samples (times increasing); ignored unless running. Returns how many it
  /// used: it stops after the sample that ends the session's data, and, when the
  /// source makes the requested turns (setSourceMakesTurns), after the sample at which
  /// it asks for a turn, since the source's samples after that are void.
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
  /// When the unit started each turn so far (s, sample time).
  const std::vector<double>& rotationTimes() const { return rotationTimes_; }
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
  /// The unit started a turn at sample time t.
  void rotationStarted(double t);
  /// Once per batch of samples while running: measured() moved on.
  void attitudeMeasured();

 private:
  void processSample(const ImuSample& sample);
  void enterState(SessionState state);
  void enterRotate();
  void checkFace();
  void completeStill();
  double stillTarget() const;
  /// Planned time done so far (s), for the progress.
  double timeDone() const;
  Guidance makeGuidance() const;
  QString instructionText() const;
  void publishGuidance();

  SensorSpec spec_;
  std::optional<Plan> plan_;
  std::vector<Quaternion> stepAttitudes_;  ///< nominal attitude before step i (and after the last)
  SessionState state_ = SessionState::SetUp;
  std::unique_ptr<StillDetector> detector_;
  bool still_ = false;
  bool wasStill_ = false;     ///< still at some point in the current still period
  bool moved_ = false;        ///< moved during the current still period
  bool turnSeen_ = false;     ///< the unit moved since the current Rotate began
  bool wrongFace_ = false;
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
  Guidance guidance_;
  AttitudeTracker tracker_{earth::Site{}, Quaternion::Identity()};
};

}  // namespace imucal::workbench

Q_DECLARE_METATYPE(imucal::workbench::Guidance)
