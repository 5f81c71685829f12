#include "imucal/io/multi_position_json.h"

#include <QJsonArray>

#include "imucal/model/earth.h"
#include "imucal/io/compensation_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QJsonArray posesJson(const MultiPositionResult& result) {
  QJsonArray poses;
  for (const HeldPose& p : result.poses)
    poses.append(QJsonObject{{QStringLiteral("start_s"), p.startTime},
                             {QStringLiteral("end_s"), p.endTime},
                             {QStringLiteral("samples"), double(p.samples.size())},
                             {QStringLiteral("mean_gyro_rad_s"), vectorJson(p.meanGyro)},
                             {QStringLiteral("mean_accel_m_s2"), vectorJson(p.meanAccel)}});
  return poses;
}

}  // namespace

QJsonObject multiPositionJson(const MultiPositionResult& result, const SensorSpec& spec) {
  QJsonObject determination;
  for (int i = 0; i < spec.termCount(); ++i) determination.insert(termKey(i), result.determination(i));
  QJsonArray notes;
  for (const std::string& note : result.notes) notes.append(qs(note));
  const bool norm = result.accelMethod == AccelCoarseMethod::GravityNorm;
  return QJsonObject{
      {QStringLiteral("method"), QStringLiteral("multi-position")},
      {QStringLiteral("accel_method"), norm ? QStringLiteral("gravity-norm") : QStringLiteral("face-vectors")},
      {QStringLiteral("gravity_m_s2"), spec.gravity()},
      {QStringLiteral("determination"), determination},
      {QStringLiteral("residuals"),
       QJsonObject{{QStringLiteral("gravity_norm_rms_raw_m_s2"), result.gravityNormRmsRaw},
                   {QStringLiteral("gravity_norm_rms_m_s2"), result.gravityNormRms},
                   {QStringLiteral("direction_rms_deg"), result.directionRms / units::kDeg},
                   {QStringLiteral("accel_variance_factor"), result.accelVarianceFactor},
                   {QStringLiteral("gyro_variance_factor"), result.gyroVarianceFactor}}},
      {QStringLiteral("poses"), posesJson(result)},
      {QStringLiteral("motions_used"), static_cast<int>(result.motions.size())},
      {QStringLiteral("notes"), notes}};
}

void writeMultiPositionResult(const std::string& path, const MultiPositionResult& result, const SensorSpec& spec,
                              const std::string& logPath) {
  TermsFile file;
  file.value = result.terms.value;
  file.sigma = result.terms.sigma;
  file.extra = multiPositionJson(result, spec);
  file.extra.insert(QStringLiteral("generator"), QStringLiteral("imucal multipos"));
  file.extra.insert(QStringLiteral("spec"), qs(spec.name));
  file.extra.insert(QStringLiteral("log"), qs(logPath));
  file.extra.insert(QStringLiteral("compensation"), compensationJson(result.errorTerms()));
  writeTermsFile(path, file);
}

}  // namespace imucal::io
