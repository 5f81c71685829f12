#include "imucal/io/discrete_result_json.h"

#include "imucal/io/compensation_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QJsonArray posesJson(const SixPositionResult& result) {
  QJsonArray poses;
  for (int i = 0; i < kPoseCount; ++i) {
    const DiscretePose& p = result.poses[static_cast<std::size_t>(i)];
    poses.append(QJsonObject{{QStringLiteral("pose"), qs(poseName(i))},
                             {QStringLiteral("down"), qs(p.down.name())},
                             {QStringLiteral("start_s"), p.startTime},
                             {QStringLiteral("end_s"), p.endTime},
                             {QStringLiteral("samples"), double(p.samples.size())},
                             {QStringLiteral("mean_gyro_rad_s"), vectorJson(p.meanGyro)},
                             {QStringLiteral("mean_accel_m_s2"), vectorJson(p.meanAccel)},
                             {QStringLiteral("tilt_deg"), p.tilt / units::kDeg}});
  }
  return poses;
}

QJsonArray rotationsJson(const SixPositionResult& result) {
  QJsonArray rotations;
  const bool rateTable = result.gyroMethod == "rate-table";
  for (const DiscreteRotation& r : result.rotations) {
    QJsonObject o{{QStringLiteral("axis"), qs(r.axis.name())},
                  {QStringLiteral("down_before"), qs(r.downBefore.name())},
                  {QStringLiteral("start_s"), r.startTime},
                  {QStringLiteral("end_s"), r.endTime},
                  {rateTable ? QStringLiteral("rate_deg_s") : QStringLiteral("angle_deg"), r.measured / units::kDeg},
                  {QStringLiteral("used"), r.used}};
    if (!r.used) o.insert(QStringLiteral("reason"), qs(r.reason));
    rotations.append(o);
  }
  return rotations;
}

}  // namespace

void writeDiscreteResult(const std::string& path, const SixPositionResult& result, const SensorSpec& spec,
                         const std::string& logPath) {
  TermsFile file;
  file.value = result.terms.value;
  file.sigma = result.terms.sigma;
  QJsonObject bound;
  for (int i = 0; i < kBaseTermCount; ++i) bound.insert(termKey(i), result.earthRateBound(i));
  QJsonArray notes;
  for (const std::string& note : result.notes) notes.append(qs(note));
  file.extra = QJsonObject{{QStringLiteral("generator"), QStringLiteral("imucal sixpos")},
                           {QStringLiteral("spec"), qs(spec.name)},
                           {QStringLiteral("log"), qs(logPath)},
                           {QStringLiteral("method"), QStringLiteral("six-position")},
                           {QStringLiteral("gyro_method"), qs(result.gyroMethod)},
                           {QStringLiteral("gravity_m_s2"), result.gravity},
                           {QStringLiteral("placement_sigma_deg"), result.placementSigma / units::kDeg},
                           {QStringLiteral("placement_pairs"), result.placementPairs},
                           {QStringLiteral("earth_rate_bound"), bound},
                           {QStringLiteral("frame_rotation"), matrixRowsJson(result.frameRotation)},
                           {QStringLiteral("accel_pose_frame"), matrixRowsJson(result.accelPoseFrame)},
                           {QStringLiteral("gyro_pose_frame"), matrixRowsJson(result.gyroPoseFrame)},
                           {QStringLiteral("poses"), posesJson(result)},
                           {QStringLiteral("rotations"), rotationsJson(result)},
                           {QStringLiteral("notes"), notes},
                           {QStringLiteral("compensation"), compensationJson(ErrorTerms::fromVector(result.terms.value))}};
  writeTermsFile(path, file);
}

}  // namespace imucal::io
