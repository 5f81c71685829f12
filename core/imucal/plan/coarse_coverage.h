#pragma once
// What the coarse stage (multi_position.h) needs of a path, for the planner and for
// `imucal analyze`: where the spec's prior is too wide for the filter alone
// (coarseStageNeeded), the path's still poses must put every face down (the planner's
// turns are about body axes, so its poses lie on faces, where the gravity-norm fit leaves
// the non-orthogonality undetermined and the face-vector solution needs all six), and
// each pose must be still long enough to be found.

#include <array>
#include <string>
#include <vector>

#include "imucal/sim/rotation_sequence.h"
#include "imucal/model/sensor_spec.h"

namespace imucal {

/// The still time a path's pose needs for the coarse stage to find it (s): the still
/// detector's warm-up, the trims at both ends and the pose's own minimum.
double coarsePoseTime();

/// For each face in poseIndex order (x up, x down, ...): whether a still pose of the path
/// lies on it (the initial and final stills and every dwell of coarsePoseTime()).
std::array<bool, 6> facesWithPose(const RotationSequence& sequence, const SensorSpec& spec);

/// Why the coarse stage cannot run on the path, for a spec that needs it; empty when it
/// can or when the spec does not need it.
std::vector<std::string> coarseCoverageProblems(const RotationSequence& sequence, const SensorSpec& spec);

}  // namespace imucal
