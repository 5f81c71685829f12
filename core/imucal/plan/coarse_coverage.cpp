#include "imucal/plan/coarse_coverage.h"


#include "imucal/coarse/multi_position.h"
#include "imucal/model/number_text.h"
#include "imucal/discrete/six_position.h"

namespace imucal {

double coarsePoseTime() {
  const StillDetectorConfig detector;
  const MultiPositionOptions options;
  return detector.window + detector.holdTime + 2.0 * options.poseMargin + options.minPoseDuration;
}

std::array<bool, 6> facesWithPose(const RotationSequence& sequence, const SensorSpec& spec) {
  std::array<bool, 6> faces{};
  const std::vector<Quaternion> attitudes = nominalAttitudes(sequence, spec.site.heading);
  const auto mark = [&](const Quaternion& q) { faces[static_cast<std::size_t>(poseIndex(downAxis(q)))] = true; };
  const double needed = coarsePoseTime();
  if (sequence.initialStill >= needed) mark(attitudes.front());
  for (std::size_t i = 0; i < sequence.turns.size(); ++i) {
    const bool last = i + 1 == sequence.turns.size();
    const double still = sequence.turns[i].dwell + (last ? sequence.finalStill : 0.0);
    if (still >= needed) mark(attitudes[i + 1]);
  }
  return faces;
}

std::vector<std::string> coarseCoverageProblems(const RotationSequence& sequence, const SensorSpec& spec) {
  std::vector<std::string> problems;
  if (!coarseStageNeeded(spec)) return problems;
  const std::array<bool, 6> faces = facesWithPose(sequence, spec);
  std::string missing;
  for (int i = 0; i < kPoseCount; ++i)
    if (!faces[static_cast<std::size_t>(i)]) missing += (missing.empty() ? "" : ", ") + poseName(i);
  if (missing.empty()) return problems;
  const std::string time = numberText(coarsePoseTime(), "%.1f");
  problems.push_back("the spec's prior is too wide for the filter alone, and the path has no still pose of " +
                     time + " s with " + missing +
                     ": the coarse stage needs a pose on every face (plan.dwell_s of at least " + time + " s)");
  return problems;
}

}  // namespace imucal
