#include "imucal/io/plan_steps_reader.h"

#include <QJsonArray>
#include <QString>

#include "imucal/io/json_source.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/terms_json.h"

namespace imucal::io {

namespace {

using KeyPath = std::vector<std::string>;

class PlanStepsReader {
 public:
  PlanStepsReader(const JsonSource& source, int termCount) : source_(source), termCount_(termCount) {}

  /// Fills `file.plan` from the turns already read into `sequence`.
  void read(const RotationSequence& sequence, double heading, PlanFile& file) const {
    const QJsonObject& root = source_.root();
    const QJsonArray steps = root.value(QStringLiteral("steps")).toArray();
    const std::vector<Quaternion> attitudes = nominalAttitudes(sequence, heading);
    Plan& plan = file.plan;
    plan.sequence = sequence;
    plan.termCount = termCount_;
    int predictedSteps = 0;
    double start = sequence.initialStill;
    for (std::size_t i = 0; i < sequence.turns.size(); ++i) {
      const std::string at = "steps[" + std::to_string(i) + "]";
      const QJsonObject object = steps[int(i)].toObject();
      PlannedStep step;
      step.turn = sequence.turns[i];
      step.start = optionalNumber(object, {at, "start_s"}, start);
      step.downAfter = down(object, {at, "down"}, downAxis(attitudes[i + 1]));
      if (object.contains(QStringLiteral("observability"))) {
        step.observability = perTerm(object, {at, "observability"});
        ++predictedSteps;
      } else if (predictedSteps > 0) {
        source_.fail({at, "observability"}, "missing, while earlier steps have one: give it for all steps or none");
      }
      const QJsonValue replanned = object.value(QStringLiteral("replanned"));
      if (!replanned.isUndefined() && !replanned.isBool()) source_.fail({at, "replanned"}, "must be true or false");
      step.replanned = replanned.toBool(false);
      plan.steps.push_back(step);
      start = step.start + step.turn.duration() + step.turn.dwell;
    }
    if (predictedSteps > 0 && predictedSteps < int(plan.steps.size()))
      source_.fail({"steps[0]", "observability"}, "given for some steps only: give it for all steps or none");
    file.predicted = !plan.steps.empty() && predictedSteps == int(plan.steps.size());
    plan.totalTime = optionalNumber(root, {"total_time_s"}, sequence.totalTime());
    plan.termination = optionalString(root, {"termination"});
    file.method = optionalString(root, {"method"});
    if (root.contains(QStringLiteral("final_observability")))
      plan.finalObservability = perTerm(root, {"final_observability"});
    else if (file.predicted)
      plan.finalObservability = plan.steps.back().observability;
  }

 private:
  static QJsonValue valueAt(const QJsonObject& object, const KeyPath& path) {
    return object.value(QString::fromStdString(path.back()));
  }

  double number(const QJsonValue& value, const KeyPath& path) const {
    if (!value.isDouble()) source_.fail(path, value.isUndefined() ? "missing" : "must be a number");
    return value.toDouble();
  }

  double optionalNumber(const QJsonObject& object, const KeyPath& path, double fallback) const {
    const QJsonValue value = valueAt(object, path);
    return value.isUndefined() ? fallback : number(value, path);
  }

  std::string optionalString(const QJsonObject& object, const KeyPath& path) const {
    const QJsonValue value = valueAt(object, path);
    if (value.isUndefined()) return {};
    if (!value.isString()) source_.fail(path, "must be a string");
    return value.toString().toStdString();
  }

  SignedAxis down(const QJsonObject& object, const KeyPath& path, const SignedAxis& fallback) const {
    const QJsonValue value = valueAt(object, path);
    if (value.isUndefined()) return fallback;
    const std::optional<SignedAxis> axis = parseSignedAxis(value.toString().toStdString());
    if (!value.isString() || !axis) source_.fail(path, "must be a signed body axis such as \"-z\"");
    return *axis;
  }

  TermVector perTerm(const QJsonObject& object, const KeyPath& path) const {
    const QJsonValue value = valueAt(object, path);
    if (!value.isObject()) source_.fail(path, "must be an object {\"Bgx\": o, ...}");
    TermVector v = TermVector::Ones();  // 1 beyond the spec's terms
    for (int i = 0; i < termCount_; ++i) {
      KeyPath at = path;
      at.emplace_back(kTermNames[i]);
      v(i) = number(value.toObject().value(termKey(i)), at);
    }
    return v;
  }

  const JsonSource& source_;
  int termCount_;  ///< the spec's: 21, or 30 with g-sensitivity
};

}  // namespace

PlanFile readPlanSteps(const std::string& path, const SensorSpec& spec) {
  const JsonSource source = JsonSource::fromFile(path);
  const RotationSequence sequence = readPlanFile(source, spec);  // the turns, with their errors
  PlanFile file;
  PlanStepsReader(source, spec.termCount()).read(sequence, spec.site.heading, file);
  return file;
}

}  // namespace imucal::io
