#include "workbench/findings.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>

#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/spec_fields.h"

namespace imucal::workbench {

namespace {

const char* const kContext = "imucal::workbench::FindingsPanel";

/// A value to try, rounded up to `digits` significant digits (a prior a little wider
/// than the evidence, and a number a user would type).
double roundedUp(double value, int digits) {
  if (!(value > 0.0)) return value;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(value))));
  return std::ceil(value * scale - 1e-9) / scale;
}

/// A carried unit's reach to try: a hand moves a unit this far between poses on a bench
/// (README, "A unit carried between poses").
constexpr double kCarryToTry = 0.3;  ///< m
/// The g-sensitivity prior to try: this many times the pose rates the model leaves
/// unexplained, per g (a 1-sigma prior that holds them at three sigma).
constexpr double kGSensitivityMargin = 3.0;
constexpr double kGSensitivityLeast = 0.01;  ///< deg/s/g

/// "“Gyroscope › g-sensitivity (1σ)” = 0.05 °/s/g" for each change.
QString changesText(const std::vector<SpecChange>& changes) {
  QStringList parts;
  for (const SpecChange& c : changes) {
    const widgets::SpecField* field = widgets::specFieldOf(c.key);
    const QString value = c.value.isDouble() ? widgets::significantText(c.value.toDouble(), 2) : c.value.toString();
    const QString unit = field ? widgets::unitText(field->unit) : QString();
    parts << QCoreApplication::translate(kContext, "“%1” = %2 %3")
                 .arg(widgets::specFieldName(c.key), value, unit)
                 .trimmed();
  }
  return QCoreApplication::translate(kContext, "try %1").arg(parts.join(QStringLiteral(", ")));
}

std::optional<FindingAction> actionOf(std::vector<SpecChange> changes) {
  if (changes.empty()) return std::nullopt;
  return FindingAction{changesText(changes), std::move(changes)};
}

SpecChange gSensitivityToTry(const ModelCheck& check) {
  const double perG = check.stills.rateRms / units::kDeg;  // deg/s at 1 g
  return {"gyro.g_sensitivity_deg_s_g", std::max(kGSensitivityLeast, roundedUp(kGSensitivityMargin * perG, 1))};
}

}  // namespace

QString severityText(FilterEvent::Severity severity) {
  switch (severity) {
    case FilterEvent::Severity::Info: return QCoreApplication::translate(kContext, "info");
    case FilterEvent::Severity::Warning: return QCoreApplication::translate(kContext, "warning");
    case FilterEvent::Severity::Error: break;
  }
  return QCoreApplication::translate(kContext, "error");
}

std::optional<FindingAction> actionFor(const ModelCheck& check, std::size_t index, const SensorSpec& spec) {
  // The checks that failed, in the order checkModel writes their findings.
  enum class Check { Noise, Stills, Innovations };
  std::vector<Check> failed;
  if (check.noise.apart()) failed.push_back(Check::Noise);
  if (check.stills.test.exceeded()) failed.push_back(Check::Stills);
  if (check.innovations.test.exceeded()) failed.push_back(Check::Innovations);
  if (failed.size() != check.findings.size() || index >= failed.size()) return std::nullopt;
  std::vector<SpecChange> changes;
  switch (failed[index]) {
    case Check::Noise: {
      // The measured noise, where it is beyond the limit either way.
      const NoiseCheck& n = check.noise;
      const auto apart = [](double ratio) { return ratio > kNoiseRatioLimit || ratio * kNoiseRatioLimit < 1.0; };
      if (n.measured && apart(n.gyroRatio))
        changes.push_back({"gyro.arw_deg_sqrt_h", roundedUp(n.gyroDensity / units::kDegPerSqrtHour, 2)});
      if (n.measured && apart(n.accelRatio))
        changes.push_back({"accel.vrw_ug_sqrt_hz", roundedUp(n.accelDensity / units::kMicroGPerSqrtHz, 2)});
      break;
    }
    case Check::Stills:
      if (!spec.hasGSensitivity()) changes.push_back(gSensitivityToTry(check));
      break;
    case Check::Innovations:
      if (!spec.carried()) changes.push_back({"hand_motion.carry_m", kCarryToTry});
      // The stills' finding offers G already where it fired.
      if (!spec.hasGSensitivity() && !check.stills.test.exceeded()) changes.push_back(gSensitivityToTry(check));
      break;
  }
  return actionOf(changes);
}

std::vector<Finding> findingsOf(const UnitCalibration& calibration, const SensorSpec& spec, double logStart) {
  std::vector<Finding> findings;
  const ModelCheck& check = calibration.check;
  for (const FilterEvent& e : calibration.run.events) {
    Finding f;
    f.t = e.t;
    f.timed = e.t > logStart;
    f.severity = e.severity;
    f.origin = Finding::Origin::Calibration;
    f.text = widgets::withFieldNames(QString::fromStdString(e.message));
    const auto found = std::find(check.findings.begin(), check.findings.end(), e.message);
    if (found != check.findings.end())
      f.action = actionFor(check, static_cast<std::size_t>(found - check.findings.begin()), spec);
    findings.push_back(f);
  }
  // What the stages found that is no event (CalibrationStages::findings: where decisions
  // of the calibration's own may be written), of the whole run.
  for (const std::string& text : stagesOf(calibration).findings) {
    const bool listed = std::any_of(calibration.run.events.begin(), calibration.run.events.end(),
                                    [&](const FilterEvent& e) { return e.message == text; });
    if (listed) continue;
    Finding f;
    f.timed = false;
    f.severity = FilterEvent::Severity::Info;
    f.text = widgets::withFieldNames(QString::fromStdString(text));
    findings.push_back(f);
  }
  // Those of the whole run first, then in time order.
  std::stable_sort(findings.begin(), findings.end(), [](const Finding& a, const Finding& b) {
    return a.timed != b.timed ? !a.timed : a.t < b.t;
  });
  return findings;
}

std::vector<Finding> liveFindings(const std::vector<FilterEvent>& events) {
  std::vector<Finding> findings;
  for (const FilterEvent& e : events) {
    if (e.severity == FilterEvent::Severity::Info) continue;
    Finding f;
    f.t = e.t;
    f.severity = e.severity;
    f.origin = Finding::Origin::LiveFilter;
    f.text = widgets::withFieldNames(QString::fromStdString(e.message));
    findings.push_back(f);
  }
  return findings;
}

std::vector<Finding> logFindings(const std::vector<std::string>& warnings) {
  std::vector<Finding> findings;
  for (const std::string& w : warnings) {
    Finding f;
    f.timed = false;
    f.severity = FilterEvent::Severity::Warning;
    f.origin = Finding::Origin::Log;
    f.text = widgets::withFieldNames(QString::fromStdString(w));
    findings.push_back(f);
  }
  return findings;
}

namespace {

/// `object` with the value at the dotted `path` set.
QJsonObject withValue(QJsonObject object, const QStringList& path, const QJsonValue& value) {
  if (path.size() == 1) {
    object.insert(path.front(), value);
    return object;
  }
  object.insert(path.front(), withValue(object.value(path.front()).toObject(), path.mid(1), value));
  return object;
}

}  // namespace

SensorSpec withChanges(const SensorSpec& spec, const std::vector<SpecChange>& changes) {
  QJsonObject root = QJsonDocument::fromJson(io::sensorSpecToJson(spec)).object();
  for (const SpecChange& c : changes)
    root = withValue(root, QString::fromStdString(c.key).split(QLatin1Char('.')), c.value);
  return io::parseSensorSpec(QJsonDocument(root).toJson(), "the spec with the change");
}

}  // namespace imucal::workbench
