#include "imucal/discrete/six_position_segments.h"

#include <algorithm>
#include <cmath>

#include "imucal/signal/still_detector.h"

namespace imucal {

namespace {

std::size_t samplesIn(double seconds, double rate) {
  return static_cast<std::size_t>(std::lround(seconds * rate));
}

double meanRate(const std::vector<ImuSample>& samples) {
  if (samples.size() < 2) return 1.0;
  return static_cast<double>(samples.size() - 1) / (samples.back().t - samples.front().t);
}

std::string timeText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", t);
  return text;
}

/// Mean specific force at the start of a range: the face down when a turn begins.
SignedAxis downAtStart(const std::vector<ImuSample>& samples, const SampleRange& range) {
  const std::size_t last = std::min(range.last, range.first + 9);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (std::size_t k = range.first; k <= last; ++k) f += samples[k].accel;
  return downAxisFromSpecificForce(f);
}

void checkRange(const SampleRange& range, std::size_t count, const std::string& what) {
  if (range.first > range.last || range.last >= count)
    throw SixPositionError("the section for " + what + " (samples " + std::to_string(range.first) + " to " +
                           std::to_string(range.last) + ") is not inside the log's " + std::to_string(count) +
                           " samples");
}

std::vector<RotationCandidate> fromSections(const std::vector<ImuSample>& samples,
                                            const SixPositionSections& sections, SixPositionResult& result) {
  for (int i = 0; i < kPoseCount; ++i) {
    const auto& range = sections.poses[static_cast<std::size_t>(i)];
    if (!range) throw SixPositionError("the section list has no section for the pose " + poseName(i));
    checkRange(*range, samples.size(), "the pose " + poseName(i));
    DiscretePose pose = measurePose(samples, *range);
    if (pose.down != poseDownAxis(i))
      throw SixPositionError("the section for the pose " + poseName(i) + " has " + pose.down.name() +
                             " down (mean specific force)");
    result.poses[static_cast<std::size_t>(i)] = pose;
  }
  std::vector<RotationCandidate> candidates;
  for (int k = 0; k < 3; ++k) {
    const auto& range = sections.turns[static_cast<std::size_t>(k)];
    const std::string name = std::string("the turn about ") + static_cast<char>('x' + k);
    if (!range) throw SixPositionError("the section list has no section for " + name);
    checkRange(*range, samples.size(), name);
    candidates.push_back({*range, downAtStart(samples, *range), k});
  }
  return candidates;
}

/// A still period the detector found: its face from the whole period, and the pose its
/// inside gives (trimmed by the margin), when long enough.
struct StillPose {
  StillPeriod period;
  SignedAxis face;
  std::optional<DiscretePose> pose;
};

std::vector<StillPose> stillPoses(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                  const SixPositionOptions& options) {
  const double rate = meanRate(samples);
  const std::size_t margin = samplesIn(options.margin, rate);
  std::vector<StillPose> out;
  for (const StillPeriod& period :
       findStillPeriods(samples, StillDetectorConfig::forSpec(spec), rate, options.minPoseDuration)) {
    StillPose p{period, downAxisFromSpecificForce(period.meanAccel), std::nullopt};
    if (period.last >= period.first + 2 * margin + samplesIn(options.minPoseDuration, rate))
      p.pose = measurePose(samples, {period.first + margin, period.last - margin});
    out.push_back(p);
  }
  return out;
}

/// How repeatably the unit is put down on a face: from each pair of poses on the same
/// face, the difference of their horizontal specific force less what the white noise
/// of the two means explains.
void measurePlacement(const std::vector<StillPose>& stills, SixPositionResult& result) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t a = 0; a < stills.size(); ++a)
    for (std::size_t b = a + 1; b < stills.size(); ++b) {
      const auto &pa = stills[a].pose, &pb = stills[b].pose;
      if (!pa || !pb || pa->down != pb->down) continue;
      const double g = pa->meanAccel.norm();
      const Eigen::Vector3d varA = meanVariance(pa->accelNoise, *pa), varB = meanVariance(pb->accelNoise, *pb);
      for (int i = 0; i < 3; ++i) {
        if (i == pa->down.axis) continue;  // a tilt shows across the vertical only
        const double d = pa->meanAccel(i) - pb->meanAccel(i);
        sum += (d * d - varA(i) - varB(i)) / (g * g);
        ++count;
      }
      ++result.placementPairs;
    }
  // Each difference holds two placements' tilts.
  if (count > 0) result.placementSigma = std::sqrt(std::max(0.0, sum / count / 2.0));
}

std::vector<RotationCandidate> detect(const std::vector<ImuSample>& samples, const std::vector<StillPose>& stills,
                                      const SixPositionOptions& options, SixPositionResult& result) {
  std::array<bool, kPoseCount> found{};
  for (const StillPose& still : stills) {
    if (!still.pose) continue;
    const DiscretePose& pose = *still.pose;
    if (pose.tilt > options.maxPoseTilt) {
      result.notes.push_back("the still period at " + timeText(still.period.startTime) + " is " +
                             std::to_string(static_cast<int>(std::lround(pose.tilt / units::kDeg))) +
                             " deg from the nearest face; not used as a pose");
      continue;
    }
    const auto i = static_cast<std::size_t>(poseIndex(pose.down));
    if (!found[i] || pose.samples.size() > result.poses[i].samples.size()) result.poses[i] = pose;
    found[i] = true;
  }

  std::string have, missing;
  for (int i = 0; i < kPoseCount; ++i) {
    std::string& list = found[static_cast<std::size_t>(i)] ? have : missing;
    list += (list.empty() ? "" : ", ") + poseName(i);
  }
  if (!missing.empty())
    throw SixPositionError("the log has no still pose with " + missing + " (still poses found: " +
                           (have.empty() ? std::string("none") : have) + ")");

  // A motion that starts and ends on the same face may be a turn about the vertical
  // or a rate-table segment; it is integrated from inside the still periods around it.
  const std::size_t margin = samplesIn(options.margin, meanRate(samples));
  std::vector<RotationCandidate> candidates;
  for (std::size_t j = 1; j < stills.size(); ++j) {
    if (stills[j].face != stills[j - 1].face) continue;
    const StillPeriod &before = stills[j - 1].period, &after = stills[j].period;
    const SampleRange whole{std::max(before.first, before.last - std::min(before.last, margin)),
                            std::min(after.last, after.first + margin)};
    candidates.push_back({whole, stills[j - 1].face, std::nullopt});
  }
  return candidates;
}

}  // namespace

DiscretePose measurePose(const std::vector<ImuSample>& samples, const SampleRange& range) {
  DiscretePose pose;
  static_cast<HeldPose&>(pose) = measureHeldPose(samples, range);
  pose.down = downAxisFromSpecificForce(pose.meanAccel);
  const Eigen::Vector3d up = -pose.down.vector();
  pose.tilt = std::atan2(pose.meanAccel.cross(up).norm(), pose.meanAccel.dot(up));
  return pose;
}

Eigen::Vector3d meanVariance(const Eigen::Vector3d& noise, const DiscretePose& pose) {
  return noise.cwiseAbs2() / static_cast<double>(pose.samples.size());
}

MotionIntegral integrateMotion(const std::vector<ImuSample>& samples, const SampleRange& whole,
                               const SampleRange& summed, const Eigen::Vector3d& gyroBias,
                               const Eigen::Vector3d& earthRate) {
  MotionIntegral m;
  Quaternion q = Quaternion::Identity();  // R_k as a rotation
  for (std::size_t k = whole.first; k <= summed.last; ++k) {
    if (k > whole.first) {
      const Eigen::Vector3d meanRate =
          (samples[k - 1].gyro + samples[k].gyro) / 2.0 - gyroBias - q * earthRate;
      q = (rotationVectorToQuaternion(-meanRate * (samples[k].t - samples[k - 1].t)) * q).normalized();
    }
    if (k < summed.first) continue;
    const double w = (samples[std::min(k + 1, summed.last)].t - samples[std::max(k, summed.first + 1) - 1].t) / 2.0;
    m.rate += w * (samples[k].gyro - gyroBias);
    m.attitude += w * q.toRotationMatrix();
    m.duration += w;
    m.weightSquares += w * w;
    m.timeMoment += w * (samples[k].t - samples[whole.first].t);
  }
  return m;
}

std::optional<SampleRange> constantRatePart(const std::vector<ImuSample>& samples, const SampleRange& whole,
                                            const Eigen::Vector3d& gyroBias, double rate,
                                            const SixPositionOptions& options) {
  std::optional<std::size_t> first, last;
  for (std::size_t k = whole.first; k <= whole.last; ++k) {
    if (std::abs((samples[k].gyro - gyroBias).norm() - rate) > options.rateTolerance * rate) continue;
    if (!first) first = k;
    last = k;
  }
  const std::size_t margin = samplesIn(options.margin, meanRate(samples));
  if (!first || *last < *first + 2 * margin + 1) return std::nullopt;
  return SampleRange{*first + margin, *last - margin};
}

std::vector<RotationCandidate> findPosesAndMotions(const std::vector<ImuSample>& samples,
                                                   const SensorSpec& spec, const SixPositionOptions& options,
                                                   const std::optional<SixPositionSections>& sections,
                                                   SixPositionResult& result) {
  if (samples.size() < 2) throw SixPositionError("the log has fewer than two samples");
  if (sections && options.rateTableRate > 0.0)
    throw SixPositionError("rate-table segments are found by the still detector; a section list gives turns");
  const std::vector<StillPose> stills = stillPoses(samples, spec, options);
  measurePlacement(stills, result);
  return sections ? fromSections(samples, *sections, result) : detect(samples, stills, options, result);
}

}  // namespace imucal
