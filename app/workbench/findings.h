#pragma once
// What a run found, as the Findings tab lists it (DESIGN.md section 13, rule 3: one list
// of findings, each with its action in the user's words): every event of the run with
// its time and severity, the log reader's warnings, and for a model mismatch that a spec
// option explains, what to change (the field's name and a value to try), which one click
// applies to the same log.
//
// A finding is generic: any event is one, its action optional. The decisions the
// calibration makes itself (the spec's `auto` options, UnitCalibration::decisions) show
// as one note each, the option named by its field; where a model check's finding comes
// with a change to try, actionFor() is the one place that says so, and passes that
// reached no fixed point are offered twice the passes (findingsOf).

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
  QString text;  ///< "try “Gyroscope › g-sensitivity (1σ)” = auto"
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

/// The findings of a finished calibration: its events in time order, each model mismatch
/// with its action (for the spec in force, calibration.spec), each model option the log
/// decided once, and what its stages found that is no event (stagesOf's findings). The
/// stages' events carry the log's first time, `logStart`: they are of the whole run.
std::vector<Finding> findingsOf(const UnitCalibration& calibration, double logStart);
/// The live filter's warnings and errors so far.
std::vector<Finding> liveFindings(const std::vector<FilterEvent>& events);
/// The log reader's warnings (io::ImuLog::warnings).
std::vector<Finding> logFindings(const std::vector<std::string>& warnings);

/// What to change for the model check's finding `index` (in ModelCheck::findings), if a
/// spec option explains it: `inForce` is the spec the calibration ran with
/// (UnitCalibration::spec). An option the spec turned off is offered "auto" (the log
/// decides); a unit taken about a fixed centre, a hand session.
std::optional<FindingAction> actionFor(const ModelCheck& check, std::size_t index, const SensorSpec& inForce);

/// A model option the log decided, as the Findings tab lists it: "model option
/// “Gyroscope › g-sensitivity (1σ)” off: G f does not explain ...".
QString decisionText(const ModelDecision& decision);

/// `spec` with `changes` made, read back as a spec file is (throws io::InputError where
/// a value is refused).
SensorSpec withChanges(const SensorSpec& spec, const std::vector<SpecChange>& changes);

/// "info", "warning", "error", translated.
QString severityText(FilterEvent::Severity severity);

}  // namespace imucal::workbench
