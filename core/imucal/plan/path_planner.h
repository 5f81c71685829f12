#pragma once
// The observability-driven path planner (DESIGN.md section 6, paper Sec. II-A).
//
// A plan is a sequence of hand turns from the start attitude. At each step the
// candidates (+/-90 deg about body x, y, z; optionally +/-180 deg) are weighed by the
// increase of the capped observability (DESIGN.md section 6: the printed eq. 2 has
// max[.] and before-minus-after, which makes every useful turn weigh <= 0; we use
//     w(e) = sum_p min(sigma_p(after), sigma_max) - sum_p min(sigma_p(before), sigma_max)),
// optionally per second of calibration time. Greedy (the paper's "improved Dijkstra"
// on the multi-fork tree) takes the best candidate each step; beam search keeps the k
// best partial plans and scores each move by its best continuation d turns deep
// (k = d = 1 is exactly greedy). Ties go to the first candidate in the fixed order
// +x, -x, +y, -y, +z, -z, so plans are reproducible.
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
  enum class Method { Greedy, Beam };
  Method method = Method::Greedy;
  int beamWidth = 1;       ///< k
  int lookahead = 1;       ///< d
  bool perSecond = false;  ///< weigh candidates by observability gained per second
  bool halfTurns = false;  ///< also +/-180 deg turns
  /// Covariance propagation step (s): coarser than the analysis default, still within
  /// 0.5 % of the full-rate sigma (test_path_planner).
  double step = 0.2;
  /// The plain reference planner: dense 30x30 matrices at every filter update, the
  /// candidates one after another. Same plan, for benchmarks and tests.
  bool reference = false;
};

/// One step of a plan: the turn and its dwell, when it starts (s from the start of the
/// session), the face down after it, and the predicted observability at its end.
struct PlannedStep {
  Turn turn;
  double start = 0.0;
  SignedAxis downAfter;
  TermVector observability = TermVector::Ones();
};

struct Plan {
  std::vector<PlannedStep> steps;
  RotationSequence sequence;  ///< the plan as a path (still, turns, still)
  double totalTime = 0.0;
  /// "target" (every term reached it, final still included), "max_rotations" or
  /// "stagnation" (no candidate gains observability any more).
  std::string termination;
  TermVector finalObservability = TermVector::Ones();  ///< after the final still
  int termCount = kBaseTermCount;  ///< the model's terms (21, or 30 with g-sensitivity)
};

/// A spec that cannot be planned (target <= 1, no rotations allowed, zero rate, ...).
class PlanError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The plan of a path made elsewhere (a file, a named path): each step's start and the
/// face down after it, from a level start at `heading`; no predicted observability
/// (every degree 1), termination "file".
Plan planOfPath(const RotationSequence& sequence, double heading);

/// Every reason the spec cannot be planned; empty when it can.
std::vector<std::string> planningProblems(const SensorSpec& spec);

/// Plans a path for the spec; throws PlanError with the reasons when it cannot.
Plan planPath(const SensorSpec& spec, const PlanOptions& options = {});

}  // namespace imucal
