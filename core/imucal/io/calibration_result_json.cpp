#include "imucal/io/calibration_result_json.h"

#include <QJsonArray>
#include <QJsonObject>
#include <string>

#include "imucal/io/compensation_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

QJsonObject perTerm(const TermVector& v) {
  QJsonObject o;
  for (int i = 0; i < kTermCount; ++i) o.insert(termKey(i), v(i));
  return o;
}

QJsonObject status(const TermVector& observability, double target) {
  QJsonArray atTarget, belowTarget, notObservable;
  for (int i = 0; i < kTermCount; ++i) {
    switch (termStatus(observability(i), target)) {
      case TermStatus::AtTarget: atTarget.append(termKey(i)); break;
      case TermStatus::BelowTarget: belowTarget.append(termKey(i)); break;
      case TermStatus::NotObservable: notObservable.append(termKey(i)); break;
    }
  }
  return QJsonObject{{QStringLiteral("at_target"), atTarget},
                     {QStringLiteral("below_target"), belowTarget},
                     {QStringLiteral("not_observable"), notObservable}};
}

/// Seven significant digits: plenty for plots and reports, and a third of the text.
double forHistory(double value) { return std::stod(QByteArray::number(value, 'g', 7).toStdString()); }

QJsonObject history(const std::vector<CalibrationSnapshot>& snapshots) {
  QJsonArray t;
  QJsonArray estimate[kTermCount], sigma[kTermCount], observability[kTermCount];
  for (const CalibrationSnapshot& s : snapshots) {
    t.append(forHistory(s.t));
    for (int i = 0; i < kTermCount; ++i) {
      estimate[i].append(forHistory(s.estimate(i)));
      sigma[i].append(forHistory(s.sigma(i)));
      observability[i].append(forHistory(s.observability(i)));
    }
  }
  QJsonObject e, sg, o;
  for (int i = 0; i < kTermCount; ++i) {
    e.insert(termKey(i), estimate[i]);
    sg.insert(termKey(i), sigma[i]);
    o.insert(termKey(i), observability[i]);
  }
  return QJsonObject{{QStringLiteral("t_s"), t},
                     {QStringLiteral("estimate"), e},
                     {QStringLiteral("sigma"), sg},
                     {QStringLiteral("observability"), o}};
}

QString severityName(FilterEvent::Severity s) {
  switch (s) {
    case FilterEvent::Severity::Info: return QStringLiteral("info");
    case FilterEvent::Severity::Warning: return QStringLiteral("warning");
    case FilterEvent::Severity::Error: break;
  }
  return QStringLiteral("error");
}

}  // namespace

TermStatus termStatus(double observability, double target) {
  if (observability >= target) return TermStatus::AtTarget;
  if (observability >= kNotObservableBelow) return TermStatus::BelowTarget;
  return TermStatus::NotObservable;
}

void writeCalibrationResult(const std::string& path, const CalibrationRun& run, const SensorSpec& spec,
                            const std::string& logPath) {
  TermsFile file;
  file.value = run.final.estimate;
  file.sigma = run.final.sigma;
  QJsonArray events, turns;
  for (const FilterEvent& e : run.events)
    events.append(QJsonObject{{QStringLiteral("t_s"), e.t},
                              {QStringLiteral("severity"), severityName(e.severity)},
                              {QStringLiteral("message"), QString::fromStdString(e.message)}});
  for (const auto& [start, end] : run.turns) turns.append(QJsonArray{start, end});
  file.extra = QJsonObject{{QStringLiteral("generator"), QStringLiteral("imucal calibrate")},
                           {QStringLiteral("spec"), QString::fromStdString(spec.name)},
                           {QStringLiteral("log"), QString::fromStdString(logPath)},
                           {QStringLiteral("observability"), perTerm(run.final.observability)},
                           {QStringLiteral("status"), status(run.final.observability, spec.plan.targetObservability)},
                           {QStringLiteral("compensation"), compensationJson(ErrorTerms::fromVector(run.final.estimate))},
                           {QStringLiteral("events"), events},
                           {QStringLiteral("turns"), turns},
                           {QStringLiteral("history"), history(run.history)}};
  writeTermsFile(path, file);
}

}  // namespace imucal::io
