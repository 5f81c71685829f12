#include "imucal/io/calibration_result_reader.h"

#include <QJsonArray>
#include <QString>
#include <cmath>
#include <vector>

#include "imucal/io/json_source.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

using KeyPath = std::vector<std::string>;

std::string indexed(const std::string& key, int index) { return key + "[" + std::to_string(index) + "]"; }

class ResultReader {
 public:
  explicit ResultReader(const JsonSource& source) : source_(source) {}

  void read(const TermsFile& terms, CalibrationResultFile& file) const {
    const QJsonObject& root = source_.root();
    if (!terms.sigma) source_.fail({"terms", "Bgx", "sigma"}, "missing: a result gives every term's sigma");
    CalibrationRun& run = file.run;
    run.final.estimate = terms.value;
    run.final.sigma = *terms.sigma;
    count_ = terms.termCount;
    run.final.observability = perTerm(object(root, {"observability"}), {"observability"});
    file.specName = optionalString(root, {"spec"});
    file.logPath = optionalString(root, {"log"});
    readEvents(run);
    readTurns(run);
    readHistory(run);
    if (!run.history.empty()) run.final.t = run.history.back().t;
    readStages(file.stages);
  }

 private:
  /// The object at `path` (whose last key is looked up in `parent`).
  QJsonObject object(const QJsonObject& parent, const KeyPath& path) const {
    const QJsonValue value = parent.value(QString::fromStdString(path.back()));
    if (!value.isObject()) source_.fail(path, value.isUndefined() ? "missing" : "must be an object {...}");
    return value.toObject();
  }

  QJsonArray array(const QJsonObject& parent, const KeyPath& path) const {
    const QJsonValue value = parent.value(QString::fromStdString(path.back()));
    if (!value.isArray()) source_.fail(path, value.isUndefined() ? "missing" : "must be an array [...]");
    return value.toArray();
  }

  double number(const QJsonValue& value, const KeyPath& path) const {
    if (!value.isDouble()) source_.fail(path, value.isUndefined() ? "missing" : "must be a number");
    return value.toDouble();
  }

  std::string optionalString(const QJsonObject& parent, const KeyPath& path) const {
    const QJsonValue value = parent.value(QString::fromStdString(path.back()));
    if (value.isUndefined()) return {};
    if (!value.isString()) source_.fail(path, "must be a string");
    return value.toString().toStdString();
  }

  TermVector perTerm(const QJsonObject& terms, const KeyPath& path) const {
    TermVector v = TermVector::Ones();  // observability 1 beyond the file's terms
    for (int i = 0; i < count_; ++i) {
      KeyPath at = path;
      at.emplace_back(kTermNames[i]);
      v(i) = number(terms.value(termKey(i)), at);
    }
    return v;
  }

  std::vector<std::string> strings(const QJsonObject& parent, const KeyPath& path) const {
    std::vector<std::string> out;
    const QJsonArray a = array(parent, path);
    for (int k = 0; k < a.size(); ++k) {
      if (!a[k].isString()) source_.fail({path.front(), indexed(path.back(), k)}, "must be a string");
      out.push_back(a[k].toString().toStdString());
    }
    return out;
  }

  bool boolean(const QJsonObject& parent, const KeyPath& path) const {
    const QJsonValue value = parent.value(QString::fromStdString(path.back()));
    if (!value.isBool()) source_.fail(path, value.isUndefined() ? "missing" : "must be true or false");
    return value.toBool();
  }

  void readStages(CalibrationStages& stages) const {
    const QJsonObject& root = source_.root();
    if (root.contains(QStringLiteral("stages"))) {
      const QJsonObject s = object(root, {"stages"});
      stages.coarse = optionalString(s, {"stages", "coarse"});
      stages.coarseNotes = strings(s, {"stages", "coarse_notes"});
      const double passes = number(s.value(QStringLiteral("passes")), {"stages", "passes"});
      if (passes < 1 || passes != std::floor(passes)) source_.fail({"stages", "passes"}, "must be a whole number >= 1");
      stages.passes = static_cast<int>(passes);
      stages.lastChange = number(s.value(QStringLiteral("last_change_sigma")), {"stages", "last_change_sigma"});
      stages.converged = boolean(s, {"stages", "converged"});
      if (s.contains(QStringLiteral("model_options"))) readDecisions(array(s, {"stages", "model_options"}), stages);
    }
    if (root.contains(QStringLiteral("model_check"))) {
      const QJsonObject m = object(root, {"model_check"});
      stages.inflation = number(m.value(QStringLiteral("sigma_inflation")), {"model_check", "sigma_inflation"});
      if (stages.inflation < 1.0) source_.fail({"model_check", "sigma_inflation"}, "must be at least 1");
      stages.findings = strings(m, {"model_check", "findings"});
    }
  }

  /// stages.model_options: what the log decided of each model option (files written
  /// before it have none).
  void readDecisions(const QJsonArray& options, CalibrationStages& stages) const {
    for (int k = 0; k < options.size(); ++k) {
      const std::string at = indexed("model_options", k);
      if (!options[k].isObject())
        source_.fail({"stages", at}, "must be an object {\"key\", \"name\", \"automatic\", \"on\", \"value\", \"evidence\"}");
      const QJsonObject o = options[k].toObject();
      ModelDecision d;
      d.key = requiredString(o, {"stages", at, "key"});
      d.name = requiredString(o, {"stages", at, "name"});
      d.automatic = boolean(o, {"stages", at, "automatic"});
      d.on = boolean(o, {"stages", at, "on"});
      d.value = optionalString(o, {"stages", at, "value"});
      d.evidence = requiredString(o, {"stages", at, "evidence"});
      stages.decisions.push_back(d);
    }
  }

  std::string requiredString(const QJsonObject& parent, const KeyPath& path) const {
    if (!parent.value(QString::fromStdString(path.back())).isString())
      source_.fail(path, parent.contains(QString::fromStdString(path.back())) ? "must be a string" : "missing");
    return optionalString(parent, path);
  }

  void readEvents(CalibrationRun& run) const {
    const QJsonArray events = array(source_.root(), {"events"});
    for (int k = 0; k < events.size(); ++k) {
      const std::string at = indexed("events", k);
      if (!events[k].isObject()) source_.fail({at}, "must be an object {\"t_s\", \"severity\", \"message\"}");
      const QJsonObject e = events[k].toObject();
      FilterEvent event;
      event.t = number(e.value(QStringLiteral("t_s")), {at, "t_s"});
      event.severity = severity(e.value(QStringLiteral("severity")), {at, "severity"});
      const QJsonValue message = e.value(QStringLiteral("message"));
      if (!message.isString()) source_.fail({at, "message"}, message.isUndefined() ? "missing" : "must be a string");
      event.message = message.toString().toStdString();
      if (event.severity == FilterEvent::Severity::Error) run.failed = true;
      run.events.push_back(event);
    }
  }

  FilterEvent::Severity severity(const QJsonValue& value, const KeyPath& path) const {
    if (value == QJsonValue(QStringLiteral("info"))) return FilterEvent::Severity::Info;
    if (value == QJsonValue(QStringLiteral("warning"))) return FilterEvent::Severity::Warning;
    if (value == QJsonValue(QStringLiteral("error"))) return FilterEvent::Severity::Error;
    source_.fail(path, value.isUndefined() ? "missing" : "must be \"info\", \"warning\" or \"error\"");
  }

  void readTurns(CalibrationRun& run) const {
    const QJsonArray turns = array(source_.root(), {"turns"});
    for (int k = 0; k < turns.size(); ++k) {
      const QJsonArray pair = turns[k].toArray();
      if (!turns[k].isArray() || pair.size() != 2) source_.fail({indexed("turns", k)}, "must be [start_s, end_s]");
      const double start = number(pair[0], {indexed("turns", k) + "[0]"});
      const double end = number(pair[1], {indexed("turns", k) + "[1]"});
      if (end < start) source_.fail({indexed("turns", k)}, "ends before it starts");
      run.turns.emplace_back(start, end);
    }
  }

  void readHistory(CalibrationRun& run) const {
    const QJsonObject history = object(source_.root(), {"history"});
    const QJsonArray t = array(history, {"history", "t_s"});
    run.history.resize(static_cast<std::size_t>(t.size()));
    for (int k = 0; k < t.size(); ++k) run.history[std::size_t(k)].t = number(t[k], {"history", indexed("t_s", k)});
    readColumns(history, "estimate", &CalibrationSnapshot::estimate, run.history);
    readColumns(history, "sigma", &CalibrationSnapshot::sigma, run.history);
    readColumns(history, "observability", &CalibrationSnapshot::observability, run.history);
  }

  /// history.<key>.<term>: one array per term, as long as t_s.
  void readColumns(const QJsonObject& history, const std::string& key, TermVector CalibrationSnapshot::*member,
                   std::vector<CalibrationSnapshot>& snapshots) const {
    const QJsonObject columns = object(history, {"history", key});
    for (int i = 0; i < count_; ++i) {
      const std::string name(kTermNames[i]);
      const QJsonArray column = array(columns, {"history", key, name});
      if (column.size() != int(snapshots.size()))
        source_.fail({"history", key, name}, "has " + std::to_string(column.size()) + " values where t_s has " +
                                                 std::to_string(snapshots.size()));
      for (int k = 0; k < column.size(); ++k)
        (snapshots[std::size_t(k)].*member)(i) = number(column[k], {"history", key, indexed(name, k)});
    }
  }

  const JsonSource& source_;
  mutable int count_ = kBaseTermCount;  ///< the terms the file gives (21 or 30)
};

}  // namespace

CalibrationResultFile readCalibrationResult(const std::string& path) {
  const JsonSource source = JsonSource::fromFile(path);
  CalibrationResultFile file;
  ResultReader(source).read(readTermsFile(source), file);
  return file;
}

}  // namespace imucal::io
