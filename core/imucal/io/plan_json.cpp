#include "imucal/io/plan_json.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QString>

#include <QJsonDocument>

#include "imucal/io/atomic_file.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/json_source.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

enum class Bound { Positive, NonNegative };

/// The range a plan number must lie in (README, "Limits"), in the file's unit.
struct Range {
  double low;
  double high;
  std::string_view unit;
};
constexpr Range kAngleRange{0.0, limits::kTurnAngleDeg, "deg"};
constexpr Range kRateRange{limits::kTurnRateMinDegS, limits::kTurnRateMaxDegS, "deg/s"};
constexpr Range kTimeRange{0.0, limits::kPlanSeconds, "s"};

class PlanReader {
 public:
  PlanReader(const JsonSource& source, const SensorSpec& spec) : source_(source), spec_(spec) {}

  RotationSequence read() const {
    const QJsonObject& root = source_.root();
    RotationSequence sequence;
    sequence.name =
        QFileInfo(QString::fromStdString(source_.file())).completeBaseName().toStdString();
    sequence.initialStill = optionalSi(root, {"initial_still_s"}, 1.0, Bound::NonNegative, kTimeRange,
                                       spec_.plan.initialStill);
    sequence.finalStill =
        optionalSi(root, {"final_still_s"}, 1.0, Bound::NonNegative, kTimeRange, spec_.plan.finalStill);
    const QJsonValue steps = root.value(QStringLiteral("steps"));
    if (!steps.isArray())
      source_.fail({"steps"}, steps.isUndefined() ? "missing: a plan needs a \"steps\" array"
                                                  : "must be an array of steps");
    const QJsonArray array = steps.toArray();
    if (static_cast<std::size_t>(array.size()) > limits::kPlanSteps)
      source_.fail({"steps"}, limits::tooManySteps(static_cast<std::size_t>(array.size())));
    double total = sequence.initialStill + sequence.finalStill;
    requireWithinADay(total, {"final_still_s"});
    for (int i = 0; i < array.size(); ++i) {
      sequence.turns.push_back(readTurn(array[i], i));
      total += sequence.turns.back().duration() + sequence.turns.back().dwell;
      requireWithinADay(total, {"steps[" + std::to_string(i) + "]"});
    }
    return sequence;
  }

 private:
  /// A step: axis, sign and angle, rate and dwell (the spec's when absent).
  Turn readTurn(const QJsonValue& step, int index) const {
    const std::string at = "steps[" + std::to_string(index) + "]";
    if (!step.isObject())
      source_.fail({at}, "must be an object {\"axis\": ..., \"sign\": ..., ...}");
    const QJsonObject object = step.toObject();
    Turn turn;
    turn.axis.axis = axisIndex(object, {at, "axis"});
    turn.axis.sign = sign(object, {at, "sign"});
    turn.angle = number(object, {at, "angle_deg"}, Bound::Positive, kAngleRange) * units::kDeg;
    turn.rate = optionalSi(object, {at, "rate_deg_s"}, units::kDegPerSecond, Bound::Positive, kRateRange,
                           spec_.plan.rotationRate);
    if (!(turn.rate > 0.0))
      source_.fail({at, "rate_deg_s"}, "missing, and the spec's plan.rotation_rate_deg_s is 0");
    turn.dwell = optionalSi(object, {at, "dwell_s"}, 1.0, Bound::NonNegative, kTimeRange, spec_.plan.dwell);
    return turn;
  }

  /// A plan of more than a day (still periods, turns and dwells) is refused at the key
  /// `path` that made it so.
  void requireWithinADay(double total, const std::vector<std::string>& path) const {
    if (total > limits::kPlanSeconds) source_.fail(path, limits::planTooLong(total));
  }

  /// The value of the last key of `path` in `object` (the object at the rest of `path`).
  static QJsonValue valueAt(const QJsonObject& object, const std::vector<std::string>& path) {
    return object.value(QString::fromStdString(path.back()));
  }

  int axisIndex(const QJsonObject& object, const std::vector<std::string>& path) const {
    const QJsonValue value = valueAt(object, path);
    for (int axis = 0; axis < 3; ++axis)
      if (value.toString() == QLatin1Char("xyz"[axis])) return axis;
    source_.fail(path, value.isUndefined() ? "missing" : "must be \"x\", \"y\" or \"z\"");
  }

  int sign(const QJsonObject& object, const std::vector<std::string>& path) const {
    const QJsonValue value = valueAt(object, path);
    const double number = value.toDouble();
    if (!value.isDouble() || (number != 1.0 && number != -1.0))
      source_.fail(path, value.isUndefined() ? "missing" : "must be 1 or -1");
    return number > 0.0 ? 1 : -1;
  }

  double number(const QJsonObject& object, const std::vector<std::string>& path, Bound bound,
                const Range& range) const {
    const QJsonValue value = valueAt(object, path);
    if (!value.isDouble()) source_.fail(path, value.isUndefined() ? "missing" : "must be a number");
    const double number = value.toDouble();
    if (bound == Bound::Positive && !(number > 0.0)) source_.fail(path, "must be greater than 0");
    if (bound == Bound::NonNegative && !(number >= 0.0)) source_.fail(path, "must not be negative");
    if (!(number >= range.low && number <= range.high))
      source_.fail(path, "out of range: " + limits::between(range.low, range.high, range.unit));
    return number;
  }

  /// The number in SI, or `fallbackSi` when the key is absent.
  double optionalSi(const QJsonObject& object, const std::vector<std::string>& path, double toSi,
                    Bound bound, const Range& range, double fallbackSi) const {
    return valueAt(object, path).isUndefined() ? fallbackSi : number(object, path, bound, range) * toSi;
  }

  const JsonSource& source_;
  const SensorSpec& spec_;
};

}  // namespace

RotationSequence readPlanFile(const std::string& path, const SensorSpec& spec) {
  return readPlanFile(JsonSource::fromFile(path), spec);
}

RotationSequence readPlanFile(const JsonSource& source, const SensorSpec& spec) {
  return PlanReader(source, spec).read();
}

namespace {

/// {"Bgx": v, ...}: observability degrees, or sigmas in SI.
QJsonObject perTermValues(const TermVector& values, int termCount) {
  QJsonObject o;
  for (int i = 0; i < termCount; ++i)
    o.insert(termKey(i), values(i));
  return o;
}

}  // namespace

void writePlanFile(const std::string& path, const Plan& plan, const std::string& method) {
  QJsonArray steps;
  for (const PlannedStep& s : plan.steps) {
    QJsonObject step{{QStringLiteral("axis"), QString(QLatin1Char(char('x' + s.turn.axis.axis)))},
                      {QStringLiteral("sign"), s.turn.axis.sign},
                      {QStringLiteral("angle_deg"), s.turn.angle / units::kDeg},
                      {QStringLiteral("rate_deg_s"), s.turn.rate / units::kDeg},
                      {QStringLiteral("dwell_s"), s.turn.dwell},
                      {QStringLiteral("start_s"), s.start},
                      {QStringLiteral("duration_s"), s.turn.duration()},
                      {QStringLiteral("down"), QString::fromStdString(s.downAfter.name())},
                      {QStringLiteral("observability"), perTermValues(s.observability, plan.termCount)}};
    if (s.replanned) step.insert(QStringLiteral("replanned"), true);
    steps.append(step);
  }
  QJsonObject root{{QStringLiteral("steps"), steps},
                         {QStringLiteral("initial_still_s"), plan.sequence.initialStill},
                         {QStringLiteral("final_still_s"), plan.sequence.finalStill},
                         {QStringLiteral("total_time_s"), plan.totalTime},
                         {QStringLiteral("termination"), QString::fromStdString(plan.termination)},
                         {QStringLiteral("method"), QString::fromStdString(method)},
                         {QStringLiteral("final_observability"), perTermValues(plan.finalObservability, plan.termCount)}};
  if (plan.finalSigma.maxCoeff() > 0.0) {  // a plan the planner made: its prediction and targets
    root.insert(QStringLiteral("units"), QStringLiteral("SI"));
    root.insert(QStringLiteral("final_sigma"), perTermValues(plan.finalSigma, plan.termCount));
    root.insert(QStringLiteral("target_sigma"), perTermValues(plan.targetSigma, plan.termCount));
  }
  if (plan.fewestTurnsProved > 0) root.insert(QStringLiteral("fewest_turns_proved"), plan.fewestTurnsProved);
  writeFileAtomically(path, QJsonDocument(root).toJson().toStdString());
}

void writeAnalysisFile(const std::string& path, const PathAnalysis& analysis, const std::string& pathName) {
  QJsonObject terms;
  for (int i = 0; i < analysis.termCount; ++i)
    terms.insert(termKey(i),
                 QJsonObject{{QStringLiteral("observability"), analysis.observability(i)},
                             {QStringLiteral("sigma"), analysis.sigma(i)}});
  const QJsonObject root{{QStringLiteral("total_time_s"), analysis.totalTime},
                         {QStringLiteral("path"), QString::fromStdString(pathName)},
                         {QStringLiteral("units"), QStringLiteral("SI")},
                         {QStringLiteral("terms"), terms}};
  writeFileAtomically(path, QJsonDocument(root).toJson().toStdString());
}

}  // namespace imucal::io
