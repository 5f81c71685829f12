#pragma once
// The observability-driven path planner (DESIGN.md section 6, paper Sec. II-A).
//
// A plan is a sequence of hand turns from the start attitude. At each step the
// candidates (+/-90 deg about body x, y, z; optionally +/-180 deg) are weighed by the
// increase of the capped observability (DESIGN.md section 6: the printed eq. 2 has
// max[.] and before-minus-after, which makes every useful turn weigh <= 0; we use
//     w(e) = sum_p min(sigma_p(after), sigma_max) - sum_p min(sigma_p(before), sigma_max)),
// optionally per second of calibration time, each term capped at its target
// (plan_target.h: the target degree, or the degree a target sigma needs). Greedy (the
// paper's "improved Dijkstra" on the multi-fork tree) takes the best candidate each
// step. Beam search (plan_search.h) keeps the k best partial plans by their best
// continuation d turns deep, and takes the greedy continuation of each as a finished
// plan too, so it never ends later than greedy. The shortest search finds the fewest
// turns by iterative deepening with a bound on what the remaining turns can gain
// (gain_bound.h). Ties go to the first candidate in the fixed order +x, -x, +y, -y,
// +z, -z, so plans are reproducible.
//
// For a spec whose prior needs the coarse stage (coarse_coverage.h), the plan then gets
// the fewest turns that put every face down, each with the spec's dwell.

#include <stdexcept>
#include <string>
#include <vector>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal {

struct PlanOptions {
  enum class Method { Greedy, Beam, Shortest };
  Method method = Method::Greedy;
  int beamWidth = 1;       ///< k
  int lookahead = 1;       ///< d
  bool perSecond = false;  ///< weigh candidates by observability gained per second
  bool halfTurns = false;  ///< also +/-180 deg turns
  /// The wall time a search may take (s). Greedy then ends its plan where it is (the
  /// termination "time_limit"), beam search returns its best plan so far (never longer
  /// than greedy's), the shortest search the shortest plan found and the fewest turns
  /// it proved necessary.
  double timeLimit = 60.0;
  /// Covariance propagation step (s): coarser than the analysis default, still within
  /// 0.5 % of the full-rate sigma (test_path_planner).
  double step = 1.0;
  /// The plain reference planner: dense 30x30 matrices at every filter update, the
  /// candidates one after another. Same plan, for benchmarks and tests.
  bool reference = false;
  /// On this thread only: the same plans as on all cores (the tests compare them).
  bool serial = false;
  /// s of still a guided session adds after every turn beyond its dwell: the still
  /// detector's lag and the operator's pace (Session::extraStepTime). Modelled in the
  /// steps' times and the prediction, not asked for (a turn's dwell stays the spec's).
  double settle = 0.0;
};

/// The plan the workbench and `imucal plan` make unless told otherwise: beam search with
/// k = 6 plans kept and d = 2 turns looked ahead, the best plan found in about a second
/// (Table 1: 9 turns and 390 s, where the paper's greedy, PlanOptions{}, takes 10 and 420 s).
PlanOptions defaultPlanOptions();

/// One step of a plan: the turn and its dwell, when it starts (s from the start of the
/// session), the face down after it, and the predicted observability at its end.
struct PlannedStep {
  Turn turn;
  double start = 0.0;
  SignedAxis downAfter;
  TermVector observability = TermVector::Ones();
  bool replanned = false;  ///< planned during the session (planPathFrom), not before it
};

struct Plan {
  std::vector<PlannedStep> steps;
  RotationSequence sequence;  ///< the plan as a path (still, turns, still)
  double totalTime = 0.0;
  /// "target" (every term reached it, final still included), "max_rotations",
  /// "stagnation" (no candidate gains observability any more) or "time_limit" (the
  /// search ran out of PlanOptions::timeLimit).
  std::string termination;
  TermVector finalObservability = TermVector::Ones();  ///< after the final still
  int termCount = kBaseTermCount;  ///< the model's terms (21, or 30 with g-sensitivity)
  TermVector finalSigma = TermVector::Zero();          ///< after the final still (SI)
  TermVector targetSigma = TermVector::Zero();         ///< each term's target (SI), 0: none
  /// Shortest search: no plan of fewer turns (before any face-cover turns) reaches the
  /// target; equal to the plan's turns when it is proved shortest. 0: not searched.
  int fewestTurnsProved = 0;
};

/// A spec that cannot be planned (no target, no rotations allowed, zero rate, ...).
class PlanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The plan of a path made elsewhere (a file, a named path): each step's start and the
/// face down after it, from a level start at `heading`; no predicted observability
/// (every degree 1), termination "file".
Plan planOfPath(const RotationSequence& sequence, double heading);

/// Every reason the spec cannot be planned; empty when it can. Among them: turns that
/// move more than kMaxTurnPerSample (log_checks.h) between samples at their peak.
std::vector<std::string> planningProblems(const SensorSpec& spec);

/// The turns of a path made elsewhere (a plan file, --rotations, a named path) that
/// move more than kMaxTurnPerSample between samples at the spec's rate, each "turn N
/// (+x): the reason"; empty when none does. Neither simulated nor analysed.
std::vector<std::string> turnSamplingProblems(const RotationSequence& sequence, const SensorSpec& spec);

/// Plans a path for the spec; throws PlanError with the reasons when it cannot.
Plan planPath(const SensorSpec& spec, const PlanOptions& options = {});

/// Where a plan made during a session starts (re-planning): the filter's covariance at
/// `time` (s since the start of the session) with the unit still on `attitude` (face
/// aligned), `stillLeft` more seconds of still before the next turn, and the steps made
/// so far, their turns as made.
struct PlanStart {
  CovarianceState state;
  Quaternion attitude = Quaternion::Identity();
  double time = 0.0;
  double stillLeft = 0.0;
  std::vector<PlannedStep> steps;
};

/// The plan from `start` on: its steps are start.steps, then the new ones (replanned),
/// the face-cover turns and the final still; none new when the target is met already.
/// Throws PlanError as planPath does.
Plan planPathFrom(const SensorSpec& spec, const PlanStart& start, const PlanOptions& options = {});

/// Why `plan` ends short of its target, in a sentence for the user: how it ended, the
/// terms furthest below their target (degree of target), and what to check; empty when
/// it reaches the target.
std::string planShortfall(const Plan& plan, const SensorSpec& spec);

}  // namespace imucal
