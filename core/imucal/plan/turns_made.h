#pragma once
// What the operator did when the unit ended up on another face than planned: the turns
// that took it there, for re-planning from where it lies (path_planner.h, planPathFrom).

#include <vector>

#include "imucal/sim/rotation_sequence.h"

namespace imucal {

struct TurnsMade {
  /// The fewest turns about body axes (quarter turns, a half turn where two quarter turns
  /// about one axis follow each other) from the attitude before to `attitude`; each at
  /// the planned turn's rate, the last with its dwell.
  std::vector<Turn> turns;
  Quaternion attitude = Quaternion::Identity();  ///< face-aligned, where the unit lies
};

/// The unit was face-aligned at `from` and is still again with `down` down; `measured`
/// is its attitude as tracked (attitude_tracker.h), good to well within 45 degrees of
/// heading. Of the four face-aligned attitudes with `down` down, the nearest to
/// `measured`, and the fewest turns (at most three) that reach it from `from`. `planned`:
/// the turn that was due, for the rate and the dwell.
TurnsMade turnsMade(const Quaternion& from, const SignedAxis& down, const Quaternion& measured, const Turn& planned);

}  // namespace imucal
