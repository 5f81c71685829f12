#include "imucal/coarse/multi_position.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "imucal/coarse/accel_pose_fit.h"
#include "imucal/model/earth.h"

#include "imucal/model/number_text.h"

namespace imucal {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}


/// Gyro motions between consecutive poses that the gyro can measure: none of its
/// samples at the spec's full scale.
std::vector<PoseMotion> measurableMotions(const std::vector<ImuSample>& samples, const std::vector<HeldPose>& poses,
                                          const SensorSpec& spec, std::vector<std::string>& notes) {
  std::vector<PoseMotion> motions;
  for (std::size_t p = 0; p + 1 < poses.size(); ++p) {
    const SampleRange range{poses[p].samples.last, poses[p + 1].samples.first};
    bool saturated = false;
    for (std::size_t k = range.first; k <= range.last && !saturated; ++k)
      saturated = gyroClipped(samples[k].gyro, spec.gyro.range);
    if (saturated)
      notes.push_back("the motion from " + numberText(poses[p].endTime, "%.1f") + " s to " +
                      numberText(poses[p + 1].startTime, "%.1f") +
                      " s reaches the gyro's full scale (gyro.range_deg_s) and is not used");
    else
      motions.push_back({p, range});
  }
  return motions;
}

}  // namespace

std::vector<std::string> MultiPositionResult::undeterminedTerms(double determinedFactor) const {
  std::vector<std::string> names;
  for (int i = 0; i < termCount; ++i)
    if (determination(i) < determinedFactor) names.emplace_back(kTermNames[i]);
  return names;
}

MultiPositionResult multiPositionCalibration(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                             const MultiPositionOptions& options) {
  MultiPositionResult result;
  result.poses = findHeldPoses(samples, spec, options.minPoseDuration, options.poseMargin);
  const std::size_t n = result.poses.size();
  if (n < 3)
    throw MultiPositionError("the log holds " + std::to_string(n) + " still pose" + (n == 1 ? "" : "s") + " of at least " +
                             numberText(options.minPoseDuration, "%.1f") +
                             " s; the coarse stage needs a pose on every face, or at least " +
                             std::to_string(options.minSpreadPoses) + " poses spread over the sphere");
  const double gravity = spec.gravity();

  // Accelerometer: the norm where it determines everything, else the faces, else what
  // the norm can do.
  AccelPoseFit accel = fitGravityNorm(result.poses, gravity, spec);
  const bool normDetermines = static_cast<int>(n) >= options.minSpreadPoses &&
                              accel.determination(spec).minCoeff() >= options.determinedFactor;
  const auto faces = poseFaces(result.poses, options.maxFaceTilt);
  const std::vector<std::string> missing = missingFaces(faces);
  std::string facesLack = missing.empty() ? std::string() : "none with " + joined(missing);
  if (!normDetermines && missing.empty()) {
    const AccelPoseFit onFaces = fitFaceVectors(result.poses, faces, gravity);
    if (onFaces.maxFaceTilt <= options.faceAlignment) {
      accel = onFaces;
      result.accelMethod = AccelCoarseMethod::FaceVectors;
    } else {
      facesLack = "they do not lie on their faces (one is " + numberText(onFaces.maxFaceTilt / units::kDeg, "%.1f") +
                  " deg off)";
    }
  }
  if (!normDetermines && result.accelMethod == AccelCoarseMethod::GravityNorm)
    result.notes.push_back("the still poses do not determine every accelerometer term: " + std::to_string(n) +
                           " poses, " + facesLack + "; the coarse stage needs a pose on every face, or at least " +
                           std::to_string(options.minSpreadPoses) + " poses spread over the sphere");
  result.gravityNormRmsRaw = gravityNormRms(result.poses, accel.poses, Eigen::Vector3d::Zero(),
                                            Eigen::Matrix3d::Zero(), gravity);
  result.gravityNormRms = accel.normRms;
  result.accelVarianceFactor = accel.varianceFactor;

  // Gyro, on the accelerometer terms.
  result.motions = measurableMotions(samples, result.poses, spec, result.notes);
  PoseCompensation compensation;
  compensation.accelBias = accel.bias;
  compensation.accelMatrix = accel.matrix;
  compensation.accelCovariance = accel.covariance;
  const GyroRotationFit gyro = fitGyroRotations(samples, result.poses, result.motions, compensation, spec);
  result.directionRms = gyro.directionRms;
  result.motionMisfits = gyro.misfits;
  result.gyroVarianceFactor = gyro.varianceFactor;

  ErrorTerms terms;
  terms.gyroBias = gyro.bias;
  terms.gyroMatrix = gyro.matrix;
  terms.accelBias = accel.bias;
  terms.accelMatrix = accel.matrix;
  terms.gSensitivity = gyro.gSensitivity;
  result.terms.value = terms.toVector();
  result.termCount = spec.termCount();
  const TermVector prior = spec.termPriorSigma();
  TermVector sigma = prior;
  const GyroTermVector gyroSigma = gyro.covariance.diagonal().cwiseSqrt();
  const AccelTermVector accelSigma = accel.covariance.diagonal().cwiseSqrt();
  sigma.head<kBaseTermCount>() << gyroSigma.head<3>(), accelSigma.head<3>(), gyroSigma.segment<9>(3),
      accelSigma.tail<6>();
  if (spec.hasGSensitivity()) sigma.segment<9>(kGSensitivityOffset) = gyroSigma.tail<9>();
  result.terms.sigma = sigma;
  const int count = result.termCount;
  result.determination.head(count) = prior.head(count).cwiseQuotient(sigma.head(count));

  const std::vector<std::string> undetermined = result.undeterminedTerms(options.determinedFactor);
  if (!undetermined.empty())
    result.notes.push_back("not determined by the poses and motions (sigma above a third of the prior): " +
                           joined(undetermined));
  return result;
}

std::vector<MotionMisfit> motionMisfitsAt(const std::vector<ImuSample>& samples, const SensorSpec& spec,
                                          const ErrorTerms& terms, const TermMatrix& covariance,
                                          const MultiPositionOptions& options) {
  const std::vector<HeldPose> poses = findHeldPoses(samples, spec, options.minPoseDuration, options.poseMargin);
  if (poses.size() < 3) return {};
  std::vector<std::string> notes;
  const std::vector<PoseMotion> motions = measurableMotions(samples, poses, spec, notes);
  PoseCompensation accel;
  accel.accelBias = terms.accelBias;
  accel.accelMatrix = terms.accelMatrix;
  // Ba (terms 3-5) and dKa (15-20) in the order of accel_pose_fit.h.
  const std::array<int, 9> index = {3, 4, 5, 15, 16, 17, 18, 19, 20};
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) accel.accelCovariance(i, j) = covariance(index[i], index[j]);
  const GyroTermVector start = gyroTermsOf(terms);
  return fitGyroRotations(samples, poses, motions, accel, spec, &start).misfits;
}

bool coarseStageNeeded(const SensorSpec& spec) {
  const double turn = spec.plan.rotationAngle;
  const double turnTime = spec.plan.rotationRate > 0.0 ? turn / spec.plan.rotationRate : 0.0;
  const double g = units::kG;
  const double angle = std::max({spec.gyro.scale * turn, spec.gyro.nonorth * turn, spec.gyro.bias * turnTime,
                                 spec.gyro.gSensitivity * g * turnTime, spec.accel.bias / g, spec.accel.scale,
                                 spec.accel.nonorth});
  return angle > kLinearRangeAngle;
}

}  // namespace imucal
