#include "workbench/findings.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>

#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/spec_limits.h"
#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/spec_fields.h"

namespace imucal::workbench {

namespace {

/// The words of the findings, translated in the Findings tab's context.
class FindingsText {
  Q_DECLARE_TR_FUNCTIONS(imucal::workbench::FindingsPanel)
};

/// A value to try, rounded up to `digits` significant digits (a figure a little wider
/// than the evidence, and a number a user would type).
double roundedUp(double value, int digits) {
  if (!(value > 0.0)) return value;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(value))));
  return std::ceil(value * scale - 1e-9) / scale;
}

/// The word of the spec file that lets the log decide (sensor_spec_json.h).
const QString kAuto = QStringLiteral("auto");

/// A change's value as the user reads it: a number with its field's unit, "auto" or
/// "off" in the panel's words, "yes" or "no" for a check box.
QString valueText(const SpecChange& c) {
  const widgets::SpecField* field = widgets::specFieldOf(c.key);
  if (c.value.isBool()) return widgets::flagText(c.value.toBool());
  if (c.value.isDouble())
    return QStringLiteral("%1 %2")
        .arg(widgets::significantText(c.value.toDouble(), 2), field ? widgets::unitText(field->unit) : QString())
        .trimmed();
  const QString word = c.value.toString();
  return widgets::isAutoText(word) ? widgets::autoText() : widgets::isOffText(word) ? widgets::offText() : word;
}

/// "try “Hand motion › Rotation during holds” = auto, ..." for the changes.
QString changesText(const std::vector<SpecChange>& changes) {
  QStringList parts;
  for (const SpecChange& c : changes)
    parts << FindingsText::tr("“%1” = %2").arg(widgets::specFieldName(c.key), valueText(c));
  return FindingsText::tr("try %1").arg(parts.join(QStringLiteral(", ")));
}

std::optional<FindingAction> actionOf(std::vector<SpecChange> changes) {
  if (changes.empty()) return std::nullopt;
  return FindingAction{changesText(changes), std::move(changes)};
}

/// "auto" for an option the spec turned off (a number the user gave stays).
void offerAuto(std::vector<SpecChange>& changes, const char* key, OptionSetting setting) {
  if (setting == OptionSetting::Off) changes.push_back({key, kAuto});
}

/// A hand session for a unit the spec says turns about a fixed centre; the hand's carry
/// where a hand session had none.
void offerCarry(std::vector<SpecChange>& changes, const SensorSpec& inForce) {
  if (inForce.handMotion.fixedCentre) changes.push_back({"hand_motion.fixed_centre", false});
  if (!inForce.carried()) changes.push_back({"hand_motion.carry_m", kHandCarry});
}

/// Twice the passes (at most the spec's limit) for a calibration whose passes reached no
/// fixed point (unit_calibration.cpp's "not converged: ..." warning).
std::optional<FindingAction> morePasses(const SensorSpec& inForce) {
  const int most = static_cast<int>(io::specLimit("filter.max_passes")->high);
  std::vector<SpecChange> changes;
  if (inForce.filter.maxPasses < most)
    changes.push_back({"filter.max_passes", static_cast<double>(std::min(2 * inForce.filter.maxPasses, most))});
  return actionOf(changes);
}

/// Whether an event is one of the calibration's words on a model option (unit_calibration.cpp
/// writes "model option " + ModelDecision::text(), and again where a pass sized one anew):
/// the decisions themselves are listed instead, once each.
bool isDecisionEvent(const FilterEvent& e) {
  return e.severity == FilterEvent::Severity::Info && e.message.rfind("model option ", 0) == 0;
}

}  // namespace

QString decisionText(const ModelDecision& d) {
  QString head = QStringLiteral("“%1” %2").arg(widgets::specFieldName(d.key),
                                             d.on ? FindingsText::tr("on")
                                                  : FindingsText::tr("off"));
  if (d.on && !d.value.empty()) head = FindingsText::tr("%1, %2").arg(head, QString::fromStdString(d.value));
  return FindingsText::tr("model option %1: %2")
      .arg(head, widgets::withFieldNames(QString::fromStdString(d.evidence)));
}

QString severityText(FilterEvent::Severity severity) {
  switch (severity) {
    case FilterEvent::Severity::Info: return FindingsText::tr("info");
    case FilterEvent::Severity::Warning: return FindingsText::tr("warning");
    case FilterEvent::Severity::Error: break;
  }
  return FindingsText::tr("error");
}

std::optional<FindingAction> actionFor(const ModelCheck& check, std::size_t index, const SensorSpec& inForce) {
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
      if (inForce.filter.noiseSetting == OptionSetting::Off) {
        changes.push_back({"filter.noise", kAuto});
        break;
      }
      // The log decided, and the check still finds the noise apart: the measured figures.
      const NoiseCheck& n = check.noise;
      const auto apart = [](double ratio) { return ratio > kNoiseRatioLimit || ratio * kNoiseRatioLimit < 1.0; };
      if (n.measured && apart(n.gyroRatio))
        changes.push_back({"gyro.arw_deg_sqrt_h", roundedUp(n.gyroDensity / units::kDegPerSqrtHour, 2)});
      if (n.measured && apart(n.accelRatio))
        changes.push_back({"accel.vrw_ug_sqrt_hz", roundedUp(n.accelDensity / units::kMicroGPerSqrtHz, 2)});
      break;
    }
    case Check::Stills:
      // The rates' part: what the model has only with its option (model_check.cpp's
      // rateCauses). The gravity norms' part has no option to offer: the finding names
      // the site's gravity, a number only the user can know.
      if (check.stills.rate.exceeded()) {
        offerAuto(changes, "hand_motion.hold_rate_deg_s", inForce.handMotion.holdRateSetting);
        offerAuto(changes, "gyro.g_sensitivity_deg_s_g", inForce.gyro.gSensitivitySetting);
        offerAuto(changes, "filter.turn_closure_deg", inForce.filter.turnClosureSetting);
      }
      break;
    case Check::Innovations:  // innovationCauses
      offerCarry(changes, inForce);
      offerAuto(changes, "gyro.g_sensitivity_deg_s_g", inForce.gyro.gSensitivitySetting);
      offerAuto(changes, "filter.turn_closure_deg", inForce.filter.turnClosureSetting);
      break;
  }
  return actionOf(changes);
}

std::vector<Finding> findingsOf(const UnitCalibration& calibration, double logStart) {
  std::vector<Finding> findings;
  const ModelCheck& check = calibration.check;
  bool decisionsListed = false;
  for (const FilterEvent& e : calibration.run.events) {
    if (isDecisionEvent(e)) {
      // Where the calibration first spoke of them, each option the log decided, as decided last.
      if (decisionsListed) continue;
      decisionsListed = true;
      for (const ModelDecision& d : calibration.decisions) {
        if (!d.automatic) continue;
        Finding f;
        f.t = e.t;
        f.timed = false;
        f.severity = FilterEvent::Severity::Info;
        f.text = decisionText(d);
        findings.push_back(f);
      }
      continue;
    }
    Finding f;
    f.t = e.t;
    f.timed = e.t > logStart;
    f.severity = e.severity;
    f.origin = Finding::Origin::Calibration;
    f.text = widgets::withFieldNames(QString::fromStdString(e.message));
    const auto found = std::find(check.findings.begin(), check.findings.end(), e.message);
    if (found != check.findings.end())
      f.action = actionFor(check, static_cast<std::size_t>(found - check.findings.begin()), calibration.spec);
    else if (!calibration.converged && e.message.rfind("not converged", 0) == 0)
      f.action = morePasses(calibration.spec);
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
