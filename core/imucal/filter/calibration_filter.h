#pragma once
// The system-level calibration filter (DESIGN.md section 5; 30 states, 39 with the
// gyro's g-sensitivity): strapdown navigation of the raw samples, zero-velocity and
// zero-position-change updates (for a unit carried between poses, at the still periods
// only, the position held from each still's start), closed-loop correction of the
// navigation states, and the 21 (30) sensor terms with honest 1-sigma. Incremental: push samples as they arrive (a worker thread in the workbench,
// a loop over a log in batch), read snapshots at any time.
//
// Start-up: the first still period (filter.start_still_s, 10 s by default) levels the unit from its mean
// specific force and gives a coarse gyro bias (mean rate minus the Earth rate) that
// the strapdown compensates from then on, so that a MEMS bias of hundreds of deg/h
// does not break the small-angle model. The filter then runs from the first sample.
// The coarse bias is only the linearization point: each term's estimate starts at its
// prior mean (0 with the spec's sigma unless given), so the start-up data is not counted
// twice.
//
// Robust updates (issue 27): each zero-motion update is gated against its innovation
// covariance at kGateNis. An update beyond it sets the stretch of the log aside: no
// zero-motion or zero-rotation update is made until the still detector of held poses
// (held_poses.h: a hand's tremor counts as still) finds the unit still again, or for
// kSetAsideLongest where it goes on turning (that and the detector's warm-up where it does
// not turn); there the velocity and position start anew
// and the attitude is let go by kSetAsideAttitude, and the next update anchors them, so
// that one bad moment (a knock, a drop, a turn the model cannot follow) costs its own
// segment, not the calibration. Each such stretch is a warning event and is listed by
// setAside(). Where the still after a stretch shows the attitude further off than the
// let-go covers (kRelevelSigmas), the attitude is levelled again from that still's mean
// force (relevelAttitude). Divergence is local too: where the covariance is no longer
// positive, or an innovation not a number, the filter goes back to the last trustworthy
// still (a checkpoint at most kCheckpointInterval old), sets aside everything since, and
// levels again at the next still. A motion between two holds that ends where it began
// (a grip, a double turn) is followed and named (followMotion).
//
// With G the filter also has the zero-rotation update (error_state_model.h) in the core
// of each still period, which needs to know whether a turn starts within
// kStillCoreMargin: the filter then runs that far behind the samples it is given (its
// snapshots are that much older), and finish() runs it to the end. So it does where a
// turn's span rate is below half its threshold (filter.turn_span_rate_deg_s, as
// calibrateUnit sizes it): a turn then starts where its rate rose above the span, which
// only the samples after tell.

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "imucal/filter/error_state_model.h"
#include "imucal/filter/still_rate_window.h"
#include "imucal/model/imu_sample.h"
#include "imucal/signal/still_detector.h"
#include "imucal/signal/strapdown.h"
#include "imucal/signal/turn_detector.h"

namespace imucal {

/// The filter's estimates at one moment, in SI. Terms beyond the model's (G without
/// g-sensitivity) are 0 with sigma 0 and observability 1.
struct CalibrationSnapshot {
  double t = 0.0;
  TermVector estimate = TermVector::Zero();
  TermVector sigma = TermVector::Zero();
  TermVector observability = TermVector::Ones();  ///< sqrt(P0 / P) per term (paper eq. 3)
  bool turning = false;
};

/// The normalized innovation squared of the still updates over a run: for a filter whose
/// model fits, each is chi-square with 6 degrees of freedom (at most: the zero-motion
/// sigmas are an upper bound of what the data hold).
struct NisStatistics {
  double sum = 0.0;
  int count = 0;
  double mean() const { return count > 0 ? sum / count : 0.0; }
};

/// A Gaussian prior of the 21 terms, independent per term.
struct TermPrior {
  TermVector mean = TermVector::Zero();
  TermVector sigma = TermVector::Zero();
};

/// Something the user must hear about, at a time in the log.
struct FilterEvent {
  enum class Severity { Info, Warning, Error };
  double t = 0.0;
  Severity severity = Severity::Info;
  std::string message;
};

/// Thrown when a log cannot be calibrated at all (no still start, too short).
class CalibrationInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CalibrationFilter {
 public:
  enum class Phase { WaitingForStill, Running, Failed };
  enum class Covariance { Structured, DenseReference };

  /// Structured: the block form of error_state_model.h. DenseReference: plain 30x30
  /// products, the same filter written the straightforward way (benchmarks, tests).
  /// `prior`: the prior of the 21 terms, the spec's (mean 0) when not given; a coarse
  /// stage narrows it and a pass on compensated samples moves its mean
  /// (unit_calibration.h). The observability degree is always relative to the spec's
  /// prior sigma (paper eq. 3).
  explicit CalibrationFilter(const SensorSpec& spec, Covariance mode = Covariance::Structured,
                             const std::optional<TermPrior>& prior = std::nullopt);

  /// Adds a sample (times strictly increasing).
  void push(const ImuSample& sample);
  Phase phase() const { return phase_; }

  /// Estimates now; meaningful once running.
  CalibrationSnapshot snapshot() const;
  /// The covariance of the estimates now (zero beyond the model's terms).
  TermMatrix termCovariance() const { return P_.bottomRightCorner<kSensorStateCount, kSensorStateCount>(); }
  /// The covariance of every state (navigation errors and terms) as of covarianceTime():
  /// the time of the last update (a still span's is the mean time of its intervals, and
  /// its step on to its end is put off to the next update's), where a plan made during a
  /// session starts.
  const StateMatrix& covariance() const { return P_; }
  double covarianceTime() const { return intervalStart_ - (deferred_ ? deferred_->T : 0.0); }
  /// NIS of the still (not turning) updates so far.
  const NisStatistics& stillNis() const { return stillNis_; }
  /// Snapshots at about 10 Hz since the start, for plots and reports.
  const std::vector<CalibrationSnapshot>& history() const { return history_; }
  /// Start-up facts, warnings (zero-velocity assumption violated) and errors (divergence).
  const std::vector<FilterEvent>& events() const { return events_; }
  /// Start and end times of the stretches set aside (robust updates, above).
  const std::vector<std::pair<double, double>>& setAside() const { return setAside_; }
  /// Start and end times of the turns the filter saw (measured rate above threshold).
  const std::vector<std::pair<double, double>>& turns() const { return turns_.turns(); }
  /// The attitude the start-up found (levelled, heading from the spec or gyrocompassing)
  /// and the 1-sigma of its heading (rad).
  const Quaternion& startAttitude() const { return startAttitude_; }
  double startHeadingSigma() const { return startHeadingSigma_; }

  /// Ends the run: throws CalibrationInputError when the filter never started (with
  /// the reason), and closes an open turn.
  void finish();

 private:
  void start();
  /// Whether samples wait kStillCoreMargin before they are processed: for the still
  /// cores (with the zero-rotation update) and for where a turn starts (a span below the
  /// turn's hysteresis, TurnDetector).
  bool lookAhead() const { return zeroRotation_ || turns_.spansBelowHysteresis(); }
  /// Processes `sample` now, or (lookAhead) once kStillCoreMargin of samples after it
  /// are known.
  void admit(const ImuSample& sample);
  /// Processes the oldest waiting sample; `lastKnown`: the newest sample's time.
  void processPending(double lastKnown);
  void process(const ImuSample& sample, bool stillCore);
  /// Whether the samples waiting after the one at `t` reach the turning threshold, and
  /// turn TurnDetector::spanAngleAt(t), before their rate falls below the span: the
  /// sample at t is then the start of that turn (TurnDetector::mayStartAhead).
  bool turnAhead(double t) const;
  /// A base interval (filter.update_rate_hz) ends at t: the update, or in a still the
  /// next base interval too, up to filter.still_update_span of them in one update.
  void closeBaseInterval(double t);
  /// Whether the zero-rotation window lets the span under way go on past t.
  bool windowAllowsSpan(double t) const;
  /// What a zero-motion update measures now: the strapdown's velocity and displacement.
  Vector6 strapdownMotion() const;
  /// Whether the zero-motion update of z would pass at 1 % (kQuietNis).
  bool quiet(const Vector6& z) const;
  void propagateAndUpdate();
  /// Whether the interval under way goes on with the still of the span before it (still,
  /// not turning or clipped, nothing set aside, in the same zero-rotation window or
  /// none), so that its first covariance step can take the span's step put off.
  bool continuesStill() const;
  /// Whether the zero-rotation window takes the interval under way: with G, in a still
  /// core, nothing set aside.
  bool inStillRateWindow() const;
  /// The span's step put off (deferred_), made now as it would have been.
  void makeDeferredStep();
  /// The navigation errors over T by F (as discretize's Phi would take them).
  void propagateState(const ErrorDynamics& F, double T);
  /// P by Phi, with the process noise Qk.
  void propagateCovariance(const Transition& Phi, const NavMatrix& Qk);
  void record(double t);
  void checkInnovation(double nis, bool turning);
  /// Whether the zero-motion update of `innovation` is set aside (robust updates);
  /// begins and ends the stretches. `nis`: the update's NIS, against the covariance
  /// before it (0 where it is set aside or anchors a stretch's end).
  bool setAsideUpdate(const Vector6& innovation, const ZeroMotionNoise& noise, double& nis);
  /// Ends the stretch set aside at `t`: its event, and the navigation anchored anew
  /// (anchorNavigation) with the zero-motion `noise` in force.
  void endSetAside(double t, const ZeroMotionNoise& noise);
  /// Whether the update just made left the filter diverged: the covariance no longer
  /// positive, a state or the update's `nis` not a number; the reason, or empty.
  std::string divergence(double nis) const;
  /// Divergence is local: back to the checkpoint, everything since set aside, and the
  /// attitude levelled again at the next still; fails where there is no checkpoint yet.
  void recover(const std::string& reason);
  /// At a stretch's end (the unit still again): the attitude's tilt against the still's
  /// mean force, levelled again where it is off beyond kRelevelSigmas, or always after a
  /// divergence. Returns what it did, none where it did not level.
  struct Relevelling {
    double angle;         ///< how far the tilt was off (rad)
    double headingLetGo;  ///< what the heading was let go by (rad)
  };
  std::optional<Relevelling> relevel();
  /// Follows the motions (kMotionRate) and names one that ends where it began
  /// (kUndoneMotion); `rate`: the rate relative to the level frame now (rad/s), held for `dt`.
  void followMotion(double rate, double dt);
  /// The larger tilt sigma, with the stretch's let-go (rad).
  double tiltSigma() const;
  /// Whether the stretch set aside now can only end at a still, levelled again there:
  /// after a divergence, or where the tilt's sigma is beyond the small-angle model.
  bool mustLevel() const;
  /// The zero-rotation update of the window so far; closes it.
  void applyStillRate();
  void fail(const std::string& message);
  /// The terms as reported: the centred estimate plus the prior mean's pull (start()).
  TermVector estimate() const;
  /// The terms the state holds, started at the pass's point: what F is evaluated at.
  TermVector centredEstimate() const;
  void refreshLinearization();

  SensorSpec spec_;
  Covariance mode_;
  Phase phase_ = Phase::WaitingForStill;
  StillDetector stillDetector_;
  double stillWarmUp_;  ///< how long the still detector needs before it can say "still" (s)
  std::vector<ImuSample> startBuffer_;

  std::optional<Strapdown> nav_;
  Eigen::Vector3d coarseGyroBias_ = Eigen::Vector3d::Zero();
  Quaternion startAttitude_ = Quaternion::Identity();
  double startHeadingSigma_ = 0.0;
  StateVector x_ = StateVector::Zero();  ///< navigation errors and residual sensor terms
  StateMatrix P_ = StateMatrix::Zero();
  TermVector priorVariance_ = TermVector::Ones();  ///< the spec's, for the observability degree
  TermPrior prior_;                                 ///< what P0 holds, and the mean the pull adds
  TermVector priorPull_ = TermVector::Zero();       ///< P0^-1 (prior mean - start), start()
  std::optional<ImuSample> previous_;  ///< last sample, compensated with the coarse gyro bias
  /// The model is linearised at the rate and specific force compensated with the
  /// current estimate of all terms (the true input, as well as it is known): the
  /// Jacobians multiply the terms by the true w and f (paper eqs. 4-5).
  ErrorTerms linearization_;
  Eigen::Matrix3d gyroInverse_ = Eigen::Matrix3d::Identity();   ///< (I + dKg)^-1
  Eigen::Matrix3d accelInverse_ = Eigen::Matrix3d::Identity();  ///< (I + dKa)^-1

  // The current update interval: sums for the mean linearization point.
  double intervalStart_ = 0.0;
  int intervalSamples_ = 0;
  Eigen::Matrix3d sumC_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sumOmega_ = Eigen::Vector3d::Zero(), sumF_ = Eigen::Vector3d::Zero();
  bool intervalTurning_ = false;
  int intervalSaturated_ = 0;  ///< gyro samples at full scale in the interval
  bool saturationReported_ = false;  ///< the present turn's clipped samples have their event
  double updateInterval_;
  int stillMergeCount_;        ///< base intervals a still update spans (closeBaseInterval)
  double baseStart_ = 0.0;     ///< where the base interval under way started
  int mergedIntervals_ = 0;    ///< complete base intervals the update under way spans
  /// Over those intervals: the sums of the strapdown's velocity and displacement at their
  /// ends, and of the end times (s).
  Vector6 spanZ_ = Vector6::Zero();
  double spanTime_ = 0.0;
  /// A still span's covariance step from its update on to its end, put off to the next
  /// update's first step where that goes on with the still (continuesStill): one step a
  /// span fewer. Its linearization point, its length (s), whether the zero-rotation
  /// window takes it, and the window's angle over it (rad).
  struct DeferredStep {
    LinearizationPoint point;
    double T = 0.0;
    bool inWindow = false;
    Eigen::Vector3d angle = Eigen::Vector3d::Zero();
  };
  std::optional<DeferredStep> deferred_;
  int termCount_;  ///< 21, or 30 with g-sensitivity
  bool previousIntervalTurning_ = false;  ///< for the start of a carried turn
  bool zeroRotation_;                     ///< the zero-rotation update (models with G)
  double gravity_;                        ///< the site's (m/s^2)
  Eigen::Vector3d siteEarthRate_;         ///< omega_ie^n at the site's latitude (rad/s)
  Eigen::Vector3d sumInputForce_ = Eigen::Vector3d::Zero();  ///< of the interval's samples as given
  // The turn closure's window (turn_closure.h): the force summed over its samples.
  Eigen::Vector3d closureForce_ = Eigen::Vector3d::Zero();
  int closureSamples_ = 0;
  double closureTime_ = 0.0;
  std::deque<ImuSample> pending_;         ///< samples admitted, not yet processed
  std::deque<double> rotatingTimes_;      ///< times of admitted samples above kStillCoreRate
  bool intervalStillCore_ = true;         ///< every sample of the interval in a still core
  StillRateWindow stillRate_;
  Eigen::Vector3d sumGyro_ = Eigen::Vector3d::Zero();  ///< the rate the strapdown integrates

  TurnDetector turns_;  ///< at turningRateThreshold() and turnSpanRate()
  std::vector<double> recentNis_;  ///< NIS of the last second of still updates
  double nisSum_ = 0.0;
  std::size_t nisNext_ = 0;
  bool zuptWarningActive_ = false;
  NisStatistics stillNis_;

  // Robust updates: the held-pose still detector on every sample after the start, the
  // stretch set aside now (its start, its largest NIS, whether the unit turned in it).
  StillDetector heldDetector_;
  bool stillNow_ = false;
  std::optional<double> setAsideStart_;
  double setAsideNis_ = 0.0;
  bool setAsideTurning_ = false;
  std::vector<std::pair<double, double>> setAside_;
  /// The stretch set aside now began where the filter diverged: it ends only at a still,
  /// where the attitude is levelled again.
  bool diverged_ = false;
  /// The filter at the last trustworthy still (an update that passed its gate, the unit
  /// still and not turning): what a divergence goes back to. The navigation goes on
  /// (a sample it cannot integrate is taken as missing), levelled again after.
  struct Checkpoint {
    double t = 0.0;
    TermVector terms = TermVector::Zero();
    StateMatrix P = StateMatrix::Zero();
  };
  std::optional<Checkpoint> checkpoint_;
  /// The motion now: its start, its last moving sample, the attitude at its start, the
  /// angle turned since, and whether a stretch of it was set aside.
  struct Motion {
    double start = 0.0, lastMoving = 0.0;
    Quaternion q_nb = Quaternion::Identity();
    double path = 0.0;
    bool setAside = false;
  };
  std::optional<Motion> motion_;

  std::vector<CalibrationSnapshot> history_;
  double nextRecord_ = 0.0;
  std::vector<FilterEvent> events_;
};

/// What a finished run of the filter leaves.
struct CalibrationRun {
  CalibrationSnapshot final;
  TermMatrix covariance = TermMatrix::Zero();  ///< of final.estimate
  NisStatistics stillNis;
  std::vector<CalibrationSnapshot> history;
  std::vector<FilterEvent> events;
  std::vector<std::pair<double, double>> turns;
  std::vector<std::pair<double, double>> setAside;  ///< stretches of the log set aside
  bool failed = false;  ///< diverged after starting; the history up to then is kept
};

/// Ends the run of `filter` (CalibrationFilter::finish) and collects it. Throws
/// CalibrationInputError when the filter never started, or failed before its first
/// snapshot; a filter that diverged later gives a run marked failed.
CalibrationRun finishRun(CalibrationFilter& filter);

/// Replays a whole log through the filter (the same code as live) and finishes the run.
CalibrationRun calibrateLog(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                            CalibrationFilter::Covariance mode = CalibrationFilter::Covariance::Structured,
                            const std::optional<TermPrior>& prior = std::nullopt);

}  // namespace imucal
