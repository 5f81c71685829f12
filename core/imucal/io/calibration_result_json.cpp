#include "imucal/io/calibration_result_json.h"

#include <QJsonArray>
#include <QJsonObject>
#include <cmath>
#include <string>

#include "imucal/io/compensation_json.h"
#include "imucal/io/multi_position_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"

namespace imucal::io {

namespace {

QJsonObject perTerm(const TermVector& v, int count) {
  QJsonObject o;
  for (int i = 0; i < count; ++i) o.insert(termKey(i), v(i));
  return o;
}

QJsonObject status(const TermVector& observability, double inflation, const PlanTarget& target, int count) {
  QJsonArray atTarget, belowTarget, notObservable;
  for (int i = 0; i < count; ++i) {
    switch (resultStatus(observability(i), inflation, target.degree()(i))) {
      case TermStatus::AtTarget: atTarget.append(termKey(i)); break;
      case TermStatus::BelowTarget: belowTarget.append(termKey(i)); break;
      case TermStatus::NotObservable: notObservable.append(termKey(i)); break;
    }
  }
  return QJsonObject{{QStringLiteral("at_target"), atTarget},
                     {QStringLiteral("below_target"), belowTarget},
                     {QStringLiteral("not_observable"), notObservable}};
}

/// The history as compact JSON text: {"estimate": {"Bgx": [...], ...}, "observability":
/// ..., "sigma": ..., "t_s": [...]}. Seven significant digits: plenty for plots and
/// reports, and a third of the text. It is most of a result file, so it is written here
/// and not through QJsonValue, whose formatting of it took a fifth of `imucal calibrate`
/// (docs/profile.md).
std::string historyJson(const std::vector<CalibrationSnapshot>& snapshots, int count) {
  std::string text;
  const auto appendSeries = [&](auto valueOf) {
    text += '[';
    for (std::size_t k = 0; k < snapshots.size(); ++k) {
      if (k > 0) text += ',';
      const double value = valueOf(snapshots[k]);
      if (std::isfinite(value))
        appendNumber(text, value, 7);
      else
        text += "null";  // as QJsonValue writes a value JSON cannot hold
    }
    text += ']';
  };
  const auto appendPerTerm = [&](const char* key, TermVector CalibrationSnapshot::*member) {
    text += std::string("\"") + key + "\":{";
    for (int i = 0; i < count; ++i) {
      text += i > 0 ? ",\"" : "\"";
      text += kTermNames[std::size_t(i)];
      text += "\":";
      appendSeries([&](const CalibrationSnapshot& s) { return (s.*member)(i); });
    }
    text += "},";
  };
  text.reserve(snapshots.size() * std::size_t(3 * count + 1) * 14);
  text += '{';
  appendPerTerm("estimate", &CalibrationSnapshot::estimate);
  appendPerTerm("observability", &CalibrationSnapshot::observability);
  appendPerTerm("sigma", &CalibrationSnapshot::sigma);
  text += "\"t_s\":";
  appendSeries([](const CalibrationSnapshot& s) { return s.t; });
  return text + '}';
}

QString severityName(FilterEvent::Severity s) {
  switch (s) {
    case FilterEvent::Severity::Info: return QStringLiteral("info");
    case FilterEvent::Severity::Warning: return QStringLiteral("warning");
    case FilterEvent::Severity::Error: break;
  }
  return QStringLiteral("error");
}

QJsonArray strings(const std::vector<std::string>& texts) {
  QJsonArray a;
  for (const std::string& t : texts) a.append(QString::fromStdString(t));
  return a;
}

QJsonArray decisionsJson(const std::vector<ModelDecision>& decisions) {
  QJsonArray a;
  for (const ModelDecision& d : decisions)
    a.append(QJsonObject{{QStringLiteral("key"), QString::fromStdString(d.key)},
                         {QStringLiteral("name"), QString::fromStdString(d.name)},
                         {QStringLiteral("automatic"), d.automatic},
                         {QStringLiteral("on"), d.on},
                         {QStringLiteral("value"), QString::fromStdString(d.value)},
                         {QStringLiteral("evidence"), QString::fromStdString(d.evidence)}});
  return a;
}

QJsonObject stagesJson(const CalibrationStages& stages) {
  return QJsonObject{{QStringLiteral("coarse"), QString::fromStdString(stages.coarse)},
                     {QStringLiteral("coarse_notes"), strings(stages.coarseNotes)},
                     {QStringLiteral("passes"), stages.passes},
                     {QStringLiteral("last_change_sigma"), stages.lastChange},
                     {QStringLiteral("converged"), stages.converged},
                     {QStringLiteral("model_options"), decisionsJson(stages.decisions)}};
}

QJsonObject modelCheckJson(const ModelCheck& check) {
  const NoiseCheck& noise = check.noise;
  const StillResidualCheck& stills = check.stills;
  const NisCheck& nis = check.innovations;
  return QJsonObject{
      {QStringLiteral("mismatch"), check.mismatch()},
      {QStringLiteral("sigma_inflation"), check.inflation},
      {QStringLiteral("findings"), strings(check.findings)},
      {QStringLiteral("noise"), QJsonObject{{QStringLiteral("measured"), noise.measured},
                                            {QStringLiteral("arw_deg_sqrt_h"), noise.gyroDensity / units::kDegPerSqrtHour},
                                            {QStringLiteral("vrw_ug_sqrt_hz"), noise.accelDensity / units::kMicroGPerSqrtHz},
                                            {QStringLiteral("gyro_ratio"), noise.gyroRatio},
                                            {QStringLiteral("accel_ratio"), noise.accelRatio}}},
      {QStringLiteral("still_residuals"),
       QJsonObject{{QStringLiteral("poses"), stills.poses},
                   {QStringLiteral("gravity_norm_rms_m_s2"), stills.normRms},
                   {QStringLiteral("rate_rms_deg_h"), stills.rateRms / units::kDegPerHour},
                   {QStringLiteral("chi_square"), stills.test.chiSquare},
                   {QStringLiteral("degrees_of_freedom"), stills.test.degreesOfFreedom},
                   {QStringLiteral("bound_99"), stills.test.bound}}},
      {QStringLiteral("nis"), QJsonObject{{QStringLiteral("mean"), nis.nis.mean()},
                                          {QStringLiteral("updates"), nis.nis.count},
                                          {QStringLiteral("bound_99"),
                                           nis.nis.count > 0 ? nis.test.bound / nis.nis.count : 0.0}}}};
}

}  // namespace

TermStatus termStatus(double observability, double target) {
  if (observability >= target) return TermStatus::AtTarget;
  if (observability >= kNotObservableBelow) return TermStatus::BelowTarget;
  return TermStatus::NotObservable;
}

TermVector resultDegree(const TermVector& observability, double inflation) {
  return inflation > 1.0 ? TermVector(observability / inflation) : observability;
}

TermStatus resultStatus(double observability, double inflation, double required) {
  const TermStatus filter = termStatus(observability, required);
  if (filter == TermStatus::NotObservable || !(inflation > 1.0)) return filter;
  return observability / inflation >= required ? TermStatus::AtTarget : TermStatus::BelowTarget;
}

std::string termNameList(const std::vector<int>& terms) {
  std::string names;
  for (int i : terms) names += (names.empty() ? "" : ", ") + std::string(kTermNames[std::size_t(i)]);
  return names;
}

std::vector<int> notObservableTerms(const TermVector& observability, int termCount) {
  std::vector<int> terms;
  for (int i = 0; i < termCount; ++i)
    if (!(observability(i) >= kNotObservableBelow)) terms.push_back(i);
  return terms;
}

void writeCalibrationResult(const std::string& path, const UnitCalibration& calibration, const SensorSpec& spec,
                            const std::string& logPath) {
  const CalibrationRun& run = calibration.run;
  TermsFile file;
  file.value = run.final.estimate;
  file.sigma = run.final.sigma;
  const int count = writtenTermCount(file);  // every per-term block as long as "terms"
  QJsonArray events, turns;
  for (const FilterEvent& e : run.events)
    events.append(QJsonObject{{QStringLiteral("t_s"), e.t},
                              {QStringLiteral("severity"), severityName(e.severity)},
                              {QStringLiteral("message"), QString::fromStdString(e.message)}});
  for (const auto& [start, end] : run.turns) turns.append(QJsonArray{start, end});
  file.extra = QJsonObject{{QStringLiteral("generator"), QStringLiteral("imucal calibrate")},
                           {QStringLiteral("spec"), QString::fromStdString(spec.name)},
                           {QStringLiteral("log"), QString::fromStdString(logPath)},
                           {QStringLiteral("observability"), perTerm(run.final.observability, count)},
                           {QStringLiteral("status"),
                            status(run.final.observability, calibration.check.inflation, PlanTarget(spec), count)},
                           {QStringLiteral("compensation"), compensationJson(ErrorTerms::fromVector(run.final.estimate))},
                           {QStringLiteral("events"), events},
                           {QStringLiteral("turns"), turns},
                           {QStringLiteral("sigma_inflation"), calibration.check.inflation},
                           {QStringLiteral("stages"), stagesJson(stagesOf(calibration))},
                           {QStringLiteral("model_check"), modelCheckJson(calibration.check)}};
  file.extraJson.emplace(QStringLiteral("history"), historyJson(run.history, count));
  if (calibration.coarse) {
    QJsonObject coarse = multiPositionJson(*calibration.coarse, spec);
    QJsonObject terms;
    for (int i = 0; i < count; ++i)
      terms.insert(termKey(i), QJsonObject{{QStringLiteral("value"), calibration.coarse->terms.value(i)},
                                           {QStringLiteral("sigma"), (*calibration.coarse->terms.sigma)(i)}});
    coarse.insert(QStringLiteral("terms"), terms);
    file.extra.insert(QStringLiteral("coarse_stage"), coarse);
  }
  writeTermsFile(path, file);
}

}  // namespace imucal::io
