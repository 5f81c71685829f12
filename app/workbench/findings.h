#pragma once
// What a run found, as the Findings tab lists it (DESIGN.md section 13, rule 3: one list
// of findings, each with its action in the user's words): every event of the run with
// its time and severity, the log reader's warnings, and for a model mismatch that a spec
// option explains, what to change (the field's name and a value to try), which one click
// applies to the same log.
//
// A finding is generic: any event is one, its action optional. Decisions the calibration
// makes itself (the spec's `auto` options) arrive as events of the run and show the same
// way; where one comes with a change to try, actionFor() is the one place that says so.

#include <QJsonValue>
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "imucal/calibration/unit_calibration.h"

namespace imucal::workbench {

/// One value of the spec to change: its JSON key ("gyro.g_sensitivity_deg_s_g") and the
/// value in the key's unit, a number or a word ("auto", "off").
struct SpecChange {
  std::string key;
  QJsonValue value;
};

/// What to do about a finding: in the user's words, and the changes it makes.
struct FindingAction {
  QString text;  ///< "try “Gyroscope › g-sensitivity (1σ)” = 0.05 °/s/g"
  std::vector<SpecChange> changes;
};

struct Finding {
  enum class Origin { Log, LiveFilter, Calibration };
  double t = 0.0;      ///< s, the log's time
  bool timed = true;   ///< false: of the whole run or file
  FilterEvent::Severity severity = FilterEvent::Severity::Info;
  Origin origin = Origin::Calibration;
  QString text;        ///< in the user's words (keys named by their field)
  std::optional<FindingAction> action;
};

/// The findings of a finished calibration of `spec`: its events in time order, each model
/// mismatch with its action, and what its stages found that is no event (stagesOf's
/// findings). The stages' events carry the log's first time, `logStart`: they are of the
/// whole run.
std::vector<Finding> findingsOf(const UnitCalibration& calibration, const SensorSpec& spec, double logStart);
/// The live filter's warnings and errors so far.
std::vector<Finding> liveFindings(const std::vector<FilterEvent>& events);
/// The log reader's warnings (io::ImuLog::warnings).
std::vector<Finding> logFindings(const std::vector<std::string>& warnings);

/// What to change for the model check's finding `index` (in ModelCheck::findings), if a
/// spec option explains it.
std::optional<FindingAction> actionFor(const ModelCheck& check, std::size_t index, const SensorSpec& spec);

/// `spec` with `changes` made, read back as a spec file is (throws io::InputError where
/// a value is refused).
SensorSpec withChanges(const SensorSpec& spec, const std::vector<SpecChange>& changes);

/// "info", "warning", "error", translated.
QString severityText(FilterEvent::Severity severity);

}  // namespace imucal::workbench
