#include "imucal/io/sensor_spec_json.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <vector>

#include "imucal/io/atomic_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/json_source.h"
#include "imucal/io/spec_limits.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

using namespace imucal::units;

/// How many numbers a key holds.
enum class Shape {
  One,        ///< a number
  Three,      ///< [x, y, z]
  OneOrThree  ///< [x, y, z], or one number for all three axes
};

/// A numeric key of the file: where it stands, its display unit as a factor to SI, and
/// the SI field(s) of SensorSpec it fills.
struct NumberKey {
  std::string_view section;  ///< "" at the top level, "plan.target_sigma" for one inside another
  std::string_view name;
  double toSi;
  Shape shape;
  double* (*field)(SensorSpec&);  ///< the first of the 1 or 3 doubles
};

/// The section inside "plan" (DESIGN.md section 12).
constexpr std::string_view kTargetSigma = "plan.target_sigma";

const std::vector<NumberKey>& numberKeys() {
  static const std::vector<NumberKey> keys = {
      {"gyro", "bias_deg_h", kDegPerHour, Shape::One, [](SensorSpec& s) { return &s.gyro.bias; }},
      {"gyro", "scale_ppm", kPpm, Shape::One, [](SensorSpec& s) { return &s.gyro.scale; }},
      {"gyro", "nonorth_arcsec", kArcsec, Shape::One,
       [](SensorSpec& s) { return &s.gyro.nonorth; }},
      {"gyro", "arw_deg_sqrt_h", kDegPerSqrtHour, Shape::One,
       [](SensorSpec& s) { return &s.gyro.arw; }},
      {"gyro", "bias_instability_deg_h", kDegPerHour, Shape::One,
       [](SensorSpec& s) { return &s.gyro.biasInstability; }},
      {"gyro", "bias_correlation_s", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.gyro.biasCorrelationTime; }},
      {"gyro", "quantization_deg_s", kDegPerSecond, Shape::One,
       [](SensorSpec& s) { return &s.gyro.quantization; }},
      {"gyro", "range_deg_s", kDegPerSecond, Shape::One,
       [](SensorSpec& s) { return &s.gyro.range; }},
      {"accel", "bias_mg", kMilliG, Shape::One, [](SensorSpec& s) { return &s.accel.bias; }},
      {"accel", "scale_ppm", kPpm, Shape::One, [](SensorSpec& s) { return &s.accel.scale; }},
      {"accel", "nonorth_arcsec", kArcsec, Shape::One,
       [](SensorSpec& s) { return &s.accel.nonorth; }},
      {"accel", "vrw_ug_sqrt_hz", kMicroGPerSqrtHz, Shape::One,
       [](SensorSpec& s) { return &s.accel.vrw; }},
      {"accel", "bias_instability_ug", kMicroG, Shape::One,
       [](SensorSpec& s) { return &s.accel.biasInstability; }},
      {"accel", "bias_correlation_s", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.accel.biasCorrelationTime; }},
      {"accel", "quantization_mg", kMilliG, Shape::One,
       [](SensorSpec& s) { return &s.accel.quantization; }},
      {"accel", "range_g", kG, Shape::One, [](SensorSpec& s) { return &s.accel.range; }},
      {"", "sample_rate_hz", 1.0, Shape::One, [](SensorSpec& s) { return &s.sampleRate; }},
      {"site", "latitude_deg", kDeg, Shape::One, [](SensorSpec& s) { return &s.site.latitude; }},
      {"site", "height_m", 1.0, Shape::One, [](SensorSpec& s) { return &s.site.height; }},
      {"site", "heading_deg", kDeg, Shape::One, [](SensorSpec& s) { return &s.site.heading; }},
      {"site", "gravity_m_s2", 1.0, Shape::One, [](SensorSpec& s) { return &s.site.gravity; }},
      {"filter", "attitude_sigma_arcmin", kArcmin, Shape::Three,
       [](SensorSpec& s) { return s.filter.attitudeSigma.data(); }},
      {"filter", "zupt_sigma_m_s", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.filter.zuptSigma; }},
      {"filter", "position_sigma_m", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.filter.positionSigma; }},
      {"filter", "turning_sigma_factor", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.filter.turningSigmaFactor; }},
      {"filter", "turn_span_rate_deg_s", kDegPerSecond, Shape::One,
       [](SensorSpec& s) { return &s.filter.turnSpanRate; }},
      {"filter", "update_rate_hz", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.filter.updateRate; }},
      {"filter", "start_still_s", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.filter.startStill; }},
      {"plan", "rotation_rate_deg_s", kDegPerSecond, Shape::One,
       [](SensorSpec& s) { return &s.plan.rotationRate; }},
      {"plan", "rotation_angle_deg", kDeg, Shape::One,
       [](SensorSpec& s) { return &s.plan.rotationAngle; }},
      {"plan", "dwell_s", 1.0, Shape::One, [](SensorSpec& s) { return &s.plan.dwell; }},
      {"plan", "initial_still_s", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.plan.initialStill; }},
      {"plan", "final_still_s", 1.0, Shape::One, [](SensorSpec& s) { return &s.plan.finalStill; }},
      {"plan", "target_observability", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetObservability; }},
      {kTargetSigma, "gyro_bias_deg_h", kDegPerHour, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.gyroBias; }},
      {kTargetSigma, "gyro_scale_ppm", kPpm, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.gyroScale; }},
      {kTargetSigma, "gyro_nonorth_arcsec", kArcsec, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.gyroNonorth; }},
      {kTargetSigma, "accel_bias_ug", kMicroG, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.accelBias; }},
      {kTargetSigma, "accel_scale_ppm", kPpm, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.accelScale; }},
      {kTargetSigma, "accel_nonorth_arcsec", kArcsec, Shape::One,
       [](SensorSpec& s) { return &s.plan.targetSigma.accelNonorth; }},
      {"raw", "gyro_deg_s_per_count", kDegPerSecond, Shape::OneOrThree,
       [](SensorSpec& s) { return s.raw.gyroScale.data(); }},
      {"raw", "gyro_offset_counts", 1.0, Shape::OneOrThree,
       [](SensorSpec& s) { return s.raw.gyroOffset.data(); }},
      {"raw", "accel_mg_per_count", kMilliG, Shape::OneOrThree,
       [](SensorSpec& s) { return s.raw.accelScale.data(); }},
      {"raw", "accel_offset_counts", 1.0, Shape::OneOrThree,
       [](SensorSpec& s) { return s.raw.accelOffset.data(); }},
      {"hand_motion", "axis_error_deg", kDeg, Shape::One,
       [](SensorSpec& s) { return &s.handMotion.axisError; }},
      {"hand_motion", "rate_unevenness", 1.0, Shape::One,
       [](SensorSpec& s) { return &s.handMotion.rateUnevenness; }},
      {"hand_motion", "lever_arm_m", 1.0, Shape::Three,
       [](SensorSpec& s) { return s.handMotion.leverArm.data(); }},
      {"hand_motion", "carry_m", 1.0, Shape::One, [](SensorSpec& s) { return &s.handMotion.carry; }},
      {"simulation", "g_sensitivity_deg_s_g", kDegPerSecond / kG, Shape::One,
       [](SensorSpec& s) { return &s.simulation.gSensitivity; }},
      {"simulation", "hold_rate_deg_s", kDegPerSecond, Shape::One,
       [](SensorSpec& s) { return &s.simulation.holdRate; }},
      {"simulation", "turn_closure_deg", kDeg, Shape::One,
       [](SensorSpec& s) { return &s.simulation.turnClosure; }},
      {"simulation", "noise_factor", 1.0, Shape::One, [](SensorSpec& s) { return &s.simulation.noiseFactor; }},
      {"simulation", "warm_up_drift_deg_h", kDegPerHour, Shape::One,
       [](SensorSpec& s) { return &s.simulation.warmUpDrift; }},
      {"simulation", "warm_up_time_s", 1.0, Shape::One, [](SensorSpec& s) { return &s.simulation.warmUpTime; }},
      {"simulation", "gyro_random_walk_deg_h_sqrt_h", kDegPerHour / 60.0, Shape::One,
       [](SensorSpec& s) { return &s.simulation.gyroRandomWalk; }},
      {"simulation", "accel_random_walk_ug_sqrt_s", kMicroG, Shape::One,
       [](SensorSpec& s) { return &s.simulation.accelRandomWalk; }},
  };
  return keys;
}

/// The words an option key takes besides a number (DESIGN.md section 13).
constexpr std::string_view kAuto = "auto";
constexpr std::string_view kOff = "off";

/// A model option of DESIGN.md section 13: "auto" (the default), "off" or a number in
/// its display unit (0 is off).
struct OptionKey {
  std::string_view section;
  std::string_view name;
  double toSi;
  double* (*field)(SensorSpec&);
  OptionSetting* (*setting)(SensorSpec&);
};

const std::vector<OptionKey>& optionKeys() {
  static const std::vector<OptionKey> keys = {
      {"gyro", "g_sensitivity_deg_s_g", kDegPerSecond / kG, [](SensorSpec& s) { return &s.gyro.gSensitivity; },
       [](SensorSpec& s) { return &s.gyro.gSensitivitySetting; }},
      {"filter", "turn_closure_deg", kDeg, [](SensorSpec& s) { return &s.filter.turnClosure; },
       [](SensorSpec& s) { return &s.filter.turnClosureSetting; }},
      {"hand_motion", "hold_rate_deg_s", kDegPerSecond, [](SensorSpec& s) { return &s.handMotion.holdRate; },
       [](SensorSpec& s) { return &s.handMotion.holdRateSetting; }},
  };
  return keys;
}

/// A key that holds a whole number (a count, no unit).
struct WholeNumberKey {
  std::string_view section;
  std::string_view name;
  int* (*field)(SensorSpec&);
};

const std::vector<WholeNumberKey>& wholeNumberKeys() {
  static const std::vector<WholeNumberKey> keys = {
      {"filter", "max_passes", [](SensorSpec& s) { return &s.filter.maxPasses; }},
      {"filter", "still_update_span", [](SensorSpec& s) { return &s.filter.stillUpdateSpan; }},
      {"log", "preamble_lines", [](SensorSpec& s) { return &s.log.preambleLines; }},
      {"plan", "max_rotations", [](SensorSpec& s) { return &s.plan.maxRotations; }},
      {"simulation", "knock_after_turn", [](SensorSpec& s) { return &s.simulation.badMoments.knock; }},
      {"simulation", "drop_after_turn", [](SensorSpec& s) { return &s.simulation.badMoments.drop; }},
      {"simulation", "grip_after_turn", [](SensorSpec& s) { return &s.simulation.badMoments.grip; }},
      {"simulation", "double_turn_after_turn", [](SensorSpec& s) { return &s.simulation.badMoments.doubleTurn; }},
  };
  return keys;
}

/// The keys that are not numbers, each read by its own function below.
constexpr std::string_view kNameKey = "name";
constexpr std::string_view kLogSection = "log";
constexpr std::string_view kColumnsKey = "columns";
constexpr std::string_view kTimeKey = "time";
constexpr std::string_view kHeaderKey = "header";
/// The values of log.time: a time or counter column, or none (rows at the sample rate).
constexpr std::string_view kTimeFromColumn = "column";
constexpr std::string_view kTimeFromRows = "rows";
/// filter.noise: "auto" or "off" (DESIGN.md section 13); hand_motion.fixed_centre: a bool.
constexpr std::string_view kFilterSection = "filter";
constexpr std::string_view kNoiseKey = "noise";
constexpr std::string_view kHandSection = "hand_motion";
constexpr std::string_view kFixedCentreKey = "fixed_centre";
constexpr std::string_view kCarryKey = "carry_m";

struct KeyName {
  std::string_view section;
  std::string_view name;
};

/// Every key of the file, in the order of the table above.
const std::vector<KeyName>& allKeys() {
  static const std::vector<KeyName> keys = [] {
    std::vector<KeyName> all = {{"", kNameKey}};
    for (const NumberKey& key : numberKeys()) all.push_back({key.section, key.name});
    for (const WholeNumberKey& key : wholeNumberKeys()) all.push_back({key.section, key.name});
    for (const OptionKey& key : optionKeys()) all.push_back({key.section, key.name});
    all.push_back({kFilterSection, kNoiseKey});
    all.push_back({kHandSection, kFixedCentreKey});
    all.push_back({kLogSection, kColumnsKey});
    all.push_back({kLogSection, kTimeKey});
    all.push_back({kLogSection, kHeaderKey});
    return all;
  }();
  return keys;
}

/// The sections in order of first appearance.
std::vector<std::string_view> sectionNames() {
  std::vector<std::string_view> sections;
  for (const KeyName& key : allKeys())
    if (!key.section.empty() &&
        std::find(sections.begin(), sections.end(), key.section) == sections.end())
      sections.push_back(key.section);
  return sections;
}

/// The section that holds `section` ("" for the top level) and its own name in it.
std::pair<std::string_view, std::string_view> parentAndName(std::string_view section) {
  const std::size_t dot = section.rfind('.');
  if (dot == std::string_view::npos) return {"", section};
  return {section.substr(0, dot), section.substr(dot + 1)};
}

/// The names allowed directly in `section` ("" for the top level): its keys and sections.
std::vector<std::string_view> allowedNames(std::string_view section) {
  std::vector<std::string_view> names;
  for (const KeyName& key : allKeys())
    if (key.section == section) names.push_back(key.name);
  for (std::string_view s : sectionNames())
    if (parentAndName(s).first == section) names.push_back(parentAndName(s).second);
  return names;
}

/// "a.b" and "c" as {"a", "b", "c"}: the key path of JsonSource.
std::vector<std::string> keyPath(std::string_view section, std::string_view name) {
  std::vector<std::string> path;
  for (std::size_t start = 0; !section.empty() && start <= section.size();) {
    const std::size_t dot = std::min(section.find('.', start), section.size());
    path.emplace_back(section.substr(start, dot - start));
    start = dot + 1;
  }
  path.emplace_back(name);
  return path;
}

QString qs(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<int>(text.size()));
}

/// Reads a spec from a parsed source; each step throws at the first problem it finds.
class SpecReader {
 public:
  explicit SpecReader(const JsonSource& source) : source_(source) {}

  SensorSpec read() {
    requireKnownKeys(source_.root(), "");
    for (std::string_view section : sectionNames()) {  // outer sections first
      const auto [parent, name] = parentAndName(section);
      const QJsonValue value = valueAt(parent, name);
      if (value.isUndefined()) continue;
      if (!value.isObject()) source_.fail(keyPath(parent, name), "must be an object {...}");
      requireKnownKeys(value.toObject(), section);
    }
    SensorSpec spec = SensorSpec::defaults();
    for (const NumberKey& key : numberKeys()) readNumbers(key, key.field(spec));
    readName(spec);
    for (const WholeNumberKey& key : wholeNumberKeys()) readWholeNumber(key, key.field(spec));
    for (const OptionKey& key : optionKeys()) readOption(key, spec);
    readNoise(spec);
    readHandMotion(spec);
    readColumns(spec);
    readTime(spec);
    requireValid(spec);
    for (const NumberKey& key : numberKeys()) requireWithinLimits(key, key.field(spec));
    readLogHeader(spec);
    return spec;
  }

 private:
  /// The value at section.name; undefined when absent.
  QJsonValue valueAt(std::string_view section, std::string_view name) const {
    QJsonObject object = source_.root();
    const std::vector<std::string> path = keyPath(section, name);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) object = object.value(QString::fromStdString(path[i])).toObject();
    return object.value(qs(name));
  }

  void requireKnownKeys(const QJsonObject& object, std::string_view section) const {
    const std::vector<std::string_view> allowed = allowedNames(section);
    for (auto it = object.begin(); it != object.end(); ++it) {
      const std::string name = it.key().toStdString();
      if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      source_.fail(keyPath(section, name), "unknown key '" + name + "'; allowed: " + list);
    }
  }

  void readNumbers(const NumberKey& key, double* field) const {
    const QJsonValue value = valueAt(key.section, key.name);
    if (value.isUndefined()) return;
    const auto path = keyPath(key.section, key.name);
    if (value.isDouble() && key.shape != Shape::Three) {
      const int count = key.shape == Shape::One ? 1 : 3;
      for (int i = 0; i < count; ++i) field[i] = value.toDouble() * key.toSi;
      return;
    }
    if (key.shape == Shape::One) source_.fail(path, "must be a number");
    const QJsonArray array = value.toArray();
    const bool threeNumbers =
        value.isArray() && array.size() == 3 &&
        std::all_of(array.begin(), array.end(), [](const QJsonValue& v) { return v.isDouble(); });
    if (!threeNumbers)
      source_.fail(path, key.shape == Shape::Three ? "must be an array of 3 numbers"
                                                   : "must be a number or an array of 3 numbers");
    for (int i = 0; i < 3; ++i) field[i] = array[i].toDouble() * key.toSi;
  }

  /// A missing option is "auto"; a number 0 is off.
  void readOption(const OptionKey& key, SensorSpec& spec) const {
    const QJsonValue value = valueAt(key.section, key.name);
    double& field = *key.field(spec);
    OptionSetting& setting = *key.setting(spec);
    field = 0.0;
    setting = OptionSetting::Auto;
    if (value.isUndefined() || value == QJsonValue(qs(kAuto))) return;
    if (value == QJsonValue(qs(kOff))) {
      setting = OptionSetting::Off;
      return;
    }
    if (!value.isDouble())
      source_.fail(keyPath(key.section, key.name), "must be \"auto\" (the log decides), \"off\" or a number");
    requireWithinLimit(key.section, key.name, value.toDouble());
    field = value.toDouble() * key.toSi;
    setting = field > 0.0 ? OptionSetting::Value : OptionSetting::Off;
  }

  void readNoise(SensorSpec& spec) const {
    const QJsonValue value = valueAt(kFilterSection, kNoiseKey);
    spec.filter.noiseSetting = OptionSetting::Auto;
    if (value.isUndefined() || value == QJsonValue(qs(kAuto))) return;
    if (value != QJsonValue(qs(kOff)))
      source_.fail(keyPath(kFilterSection, kNoiseKey),
                   "must be \"auto\" (the first still period's noise where it differs from the spec's) or \"off\" "
                   "(the spec's ARW and VRW as given)");
    spec.filter.noiseSetting = OptionSetting::Off;
  }

  /// By hand unless fixed_centre says otherwise; a hand carries the unit kHandCarry
  /// where carry_m does not say how far.
  void readHandMotion(SensorSpec& spec) const {
    const QJsonValue fixed = valueAt(kHandSection, kFixedCentreKey);
    if (!fixed.isUndefined() && !fixed.isBool())
      source_.fail(keyPath(kHandSection, kFixedCentreKey),
                   "must be true (the unit turns about a fixed centre: a turntable, a gimbal) or false (by hand)");
    spec.handMotion.fixedCentre = fixed.toBool(false);
    const bool carryGiven = !valueAt(kHandSection, kCarryKey).isUndefined();
    if (spec.handMotion.fixedCentre && spec.handMotion.carry > 0.0)
      source_.fail(keyPath(kHandSection, kCarryKey),
                   "must be 0 or absent for a unit turned about a fixed centre (hand_motion.fixed_centre)");
    if (!spec.handMotion.fixedCentre && !carryGiven) spec.handMotion.carry = kHandCarry;
  }

  void readName(SensorSpec& spec) const {
    const QJsonValue value = valueAt("", kNameKey);
    if (value.isUndefined()) return;
    if (!value.isString()) source_.fail(keyPath("", kNameKey), "must be a string");
    spec.name = value.toString().toStdString();
  }

  void readWholeNumber(const WholeNumberKey& key, int* field) const {
    const QJsonValue value = valueAt(key.section, key.name);
    if (value.isUndefined()) return;
    const double number = value.toDouble();
    if (!value.isDouble() || std::floor(number) != number || std::abs(number) > 1e9)
      source_.fail(keyPath(key.section, key.name), "must be a whole number");
    requireWithinLimit(key.section, key.name, number);
    *field = static_cast<int>(number);
  }

  /// The 1 or 3 numbers of `key` (SI at `field`) must lie in its range (spec_limits.h).
  void requireWithinLimits(const NumberKey& key, const double* field) const {
    const int count = key.shape == Shape::One ? 1 : 3;
    for (int i = 0; i < count; ++i) requireWithinLimit(key.section, key.name, field[i] / key.toSi);
  }

  void requireWithinLimit(std::string_view section, std::string_view name, double value) const {
    const std::string key = section.empty() ? std::string(name) : std::string(section) + "." + std::string(name);
    const std::optional<SpecLimit> limit = specLimit(key);
    if (!limit || (limit->zeroAllowed && value == 0.0)) return;
    // The value came back from SI: allow for the rounding of that round trip.
    const double slack = 1e-12;
    if (value >= limit->low - slack * std::abs(limit->low) && value <= limit->high + slack * std::abs(limit->high))
      return;
    source_.fail(keyPath(section, name), "out of range: " + limits::between(limit->low, limit->high, "") +
                                             (limit->zeroAllowed ? ", or be 0" : ""));
  }

  void readTime(SensorSpec& spec) const {
    const QJsonValue value = valueAt(kLogSection, kTimeKey);
    if (value.isUndefined()) return;
    if (value != QJsonValue(qs(kTimeFromColumn)) && value != QJsonValue(qs(kTimeFromRows)))
      source_.fail(keyPath(kLogSection, kTimeKey),
                   "must be \"column\" (a time or sample counter column) or \"rows\" (no time column: the rows "
                   "come at sample_rate_hz)");
    spec.log.timeFromRows = value == QJsonValue(qs(kTimeFromRows));
  }

  /// log.header, read as a log's header is, with the rest of the spec (its raw scale,
  /// log.time and log.columns).
  void readLogHeader(SensorSpec& spec) const {
    const QJsonValue value = valueAt(kLogSection, kHeaderKey);
    if (value.isUndefined()) return;
    const auto path = keyPath(kLogSection, kHeaderKey);
    if (!value.isString())
      source_.fail(path, "must be the column names of a log without a header line, comma-separated, e.g. "
                         "\"ax_counts,ay_counts,az_counts,gx_counts,gy_counts,gz_counts\"");
    spec.log.header = value.toString().toStdString();
    if (spec.log.header.empty()) return;
    try {
      parseLogHeader(spec.log.header, spec, source_.file(), 0);
    } catch (const InputError& e) {
      source_.fail(path, (e.field().empty() ? "" : "column " + e.field() + ": ") + e.reason());
    }
  }

  void readColumns(SensorSpec& spec) const {
    const QJsonValue value = valueAt(kLogSection, kColumnsKey);
    if (value.isUndefined()) return;
    const auto path = keyPath(kLogSection, kColumnsKey);
    if (!value.isObject())
      source_.fail(path,
                   "must be an object mapping the log's column names to canonical "
                   "ones, e.g. {\"gyr_x\": \"gx_deg_s\"}");
    const QJsonObject columns = value.toObject();
    spec.log.columns.clear();
    for (auto it = columns.begin(); it != columns.end(); ++it) {
      const std::string theirs = it.key().toStdString();
      if (!it.value().isString())
        source_.fail({path[0], path[1], theirs},
                     "must be a canonical column name such as \"gx_deg_s\"");
      spec.log.columns.emplace_back(theirs, it.value().toString().toStdString());
    }
  }

  void requireValid(const SensorSpec& spec) const {
    const std::vector<SpecProblem> problems = validateSpec(spec);
    if (problems.empty()) return;
    const auto [section, name] = parentAndName(problems.front().key);
    source_.fail(keyPath(section, name), problems.front().reason);
  }

  const JsonSource& source_;
};

/// An SI value in a display unit, to 15 significant digits: the file shows 500 rather
/// than 499.99999999999994, and reads back to within 1e-15.
double displayValue(double si, double toSi) {
  std::array<char, 32> text{};
  const char* end = std::to_chars(text.data(), text.data() + text.size(), si / toSi,
                                  std::chars_format::general, 15)
                        .ptr;
  double rounded = 0.0;
  std::from_chars(text.data(), end, rounded);
  return rounded;
}

QJsonValue numbersToJson(const NumberKey& key, const double* field) {
  if (key.shape == Shape::One) return displayValue(field[0], key.toSi);
  return QJsonArray{displayValue(field[0], key.toSi), displayValue(field[1], key.toSi),
                    displayValue(field[2], key.toSi)};
}

}  // namespace

SensorSpec readSensorSpec(const std::string& path) {
  return SpecReader(JsonSource::fromFile(path)).read();
}

SensorSpec parseSensorSpec(const QByteArray& bytes, const std::string& displayName) {
  return SpecReader(JsonSource::fromBytes(bytes, displayName)).read();
}

QByteArray sensorSpecToJson(const SensorSpec& spec) {
  SensorSpec copy = spec;  // the table's accessors give non-const pointers
  QJsonObject root;
  std::map<std::string_view, QJsonObject> sections;
  for (const NumberKey& key : numberKeys()) {
    const QJsonValue value = numbersToJson(key, key.field(copy));
    if (key.section.empty())
      root.insert(qs(key.name), value);
    else
      sections[key.section].insert(qs(key.name), value);
  }
  root.insert(qs(kNameKey), QString::fromStdString(spec.name));
  for (const WholeNumberKey& key : wholeNumberKeys()) sections[key.section].insert(qs(key.name), *key.field(copy));
  for (const OptionKey& key : optionKeys()) {
    const double value = *key.field(copy);
    sections[key.section].insert(qs(key.name), *key.setting(copy) == OptionSetting::Auto ? QJsonValue(qs(kAuto))
                                               : value > 0.0 ? QJsonValue(displayValue(value, key.toSi))
                                                             : QJsonValue(qs(kOff)));
  }
  sections[kFilterSection].insert(qs(kNoiseKey), qs(spec.filter.noiseSetting == OptionSetting::Auto ? kAuto : kOff));
  sections[kHandSection].insert(qs(kFixedCentreKey), spec.handMotion.fixedCentre);
  QJsonObject columns;
  for (const auto& [theirs, canonical] : spec.log.columns)
    columns.insert(QString::fromStdString(theirs), QString::fromStdString(canonical));
  sections[kLogSection].insert(qs(kColumnsKey), columns);
  sections[kLogSection].insert(qs(kTimeKey), qs(spec.log.timeFromRows ? kTimeFromRows : kTimeFromColumn));
  sections[kLogSection].insert(qs(kHeaderKey), QString::fromStdString(spec.log.header));
  // Inner sections ("plan.target_sigma") sort after their parent: in reverse order
  // each is complete when it goes into its parent.
  for (auto it = sections.rbegin(); it != sections.rend(); ++it) {
    const auto [parent, name] = parentAndName(it->first);
    if (parent.empty())
      root.insert(qs(name), it->second);
    else
      sections[parent].insert(qs(name), it->second);
  }
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

void writeSensorSpec(const std::string& path, const SensorSpec& spec) {
  const QByteArray json = sensorSpecToJson(spec);
  writeFileAtomically(path,
                      std::string_view(json.constData(), static_cast<std::size_t>(json.size())));
}

}  // namespace imucal::io
