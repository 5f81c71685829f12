#pragma once
// Covariance-only analysis of a rotation sequence (DESIGN.md section 6): for a linear
// Kalman filter the covariance depends on the trajectory and the noise, not on the
// data, so the filter's P can be predicted without simulating a single sample. The
// same model as the filter (error_state_model.h), linearised along the ideal
// trajectory, with the filter's zero-motion updates and its noise inflation while
// turning.
//
// Speed: the covariance is stepped at `step` seconds instead of at every update; the
// n updates of a step are merged into one with R / n in the middle of the step (half
// the propagation before it, half after), which is exact to second order in the step.
// The default step, and the planner's, keep every sigma within 0.5 % of the full-rate
// result (test_path_planner). With G, the zero-rotation update of the filter's still
// cores, one per step of at most kCoreStep.

#include <utility>
#include <vector>

#include "imucal/filter/error_state_model.h"
#include "imucal/filter/still_rate_window.h"
#include "imucal/sim/trajectory.h"

namespace imucal {

struct CovarianceState {
  StateMatrix P = StateMatrix::Zero();
  bool turning = false;  ///< the turn detector's state (it has hysteresis)
  /// The zero-rotation update's window over a still core, with a hold rate (as the
  /// filter's, still_rate_window.h): open until the core ends.
  StillRateWindow holdWindow;
};

class CovarianceAnalysis {
 public:
  static constexpr double kDefaultStep = 0.1;  ///< s
  /// At least this many steps per turn.
  static constexpr double kStepsPerTurn = 30.0;
  /// A still's step is at most this share of the time since the still began.
  static constexpr double kStillStepGrowth = 0.1;
  /// At most this step for a carried unit: its position is let go at every turn and
  /// settles again within a second or so after it.
  static constexpr double kCarriedStep = 0.2;  ///< s
  /// At most this step in the core of a still, where models with G make their
  /// zero-rotation update: a core's steps are not split (the zero-rotation update
  /// belongs to the whole step it integrates), so their zero-motion updates are merged
  /// at the step's end too, a first-order error that this short step keeps small.
  static constexpr double kCoreStep = 0.2;  ///< s

  /// step: the propagation step (s); 0 or less: one step per filter update. dense: the
  /// plain 30x30 propagation and update (the reference for benchmarks).
  explicit CovarianceAnalysis(const SensorSpec& spec, double step = kDefaultStep, bool dense = false);

  /// P0 of the filter for a trajectory's start (levelled from the initial still).
  CovarianceState start(const Trajectory& trajectory, double initialStill) const;
  /// Propagates and updates over [t0, t1] of the trajectory. `turnFollows`: a turn
  /// starts where the trajectory ends (a plan's step), which ends the core of a still
  /// there (the zero-rotation update, models with G).
  void propagate(CovarianceState& state, const Trajectory& trajectory, double t0, double t1,
                 bool turnFollows = false) const;

  /// sqrt(P0 / P) of the model's terms (paper eq. 3; 1 beyond them) and their sigma.
  TermVector observability(const CovarianceState& state) const;
  static TermVector sigma(const CovarianceState& state);

  const SensorSpec& spec() const { return spec_; }

 private:
  SensorSpec spec_;
  double step_;
  bool dense_;
  double updateInterval_;
  double turningThreshold_;
  int termCount_;
  bool zeroRotation_;  ///< the filter's zero-rotation update at stills (models with G)
  double gravity_;     ///< the site's (m/s^2)
  double forceNoise_;  ///< the noise of the mean force over the turn closure's window (m/s^2)
  TermVector priorVariance_;

  /// The core of a still segment where the filter makes its zero-rotation update.
  std::pair<double, double> stillCore(const Trajectory& trajectory, const TrajectorySegment& still,
                                      bool turnFollows) const;

  /// The zero-motion update of `information` merged updates (none for 0).
  void update(CovarianceState& state, double information) const;
  /// The zero-rotation update of the hold window so far, which it closes.
  void closeHoldWindow(CovarianceState& state) const;
};

/// The predicted result of a whole path.
struct PathAnalysis {
  double totalTime = 0.0;
  TermVector observability = TermVector::Ones();
  TermVector sigma = TermVector::Zero();
  int termCount = kBaseTermCount;  ///< the model's terms (21 or 30)
};
PathAnalysis analyzePath(const RotationSequence& sequence, const SensorSpec& spec,
                         double step = CovarianceAnalysis::kDefaultStep);

/// The predicted observability along a path, every `interval` s from its start and at
/// its end: the curve the live plot shows beside the filter's.
struct ObservabilityCurve {
  std::vector<double> times;
  std::vector<TermVector> degrees;
};
ObservabilityCurve predictedObservability(const RotationSequence& sequence, const SensorSpec& spec,
                                          double interval = 5.0);

}  // namespace imucal
