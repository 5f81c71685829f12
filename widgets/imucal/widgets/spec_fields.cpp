#include "imucal/widgets/spec_fields.h"

#include <QCoreApplication>
#include <QLocale>
#include <QtGlobal>
#include <algorithm>
#include <limits>
#include <utility>

#include "imucal/widgets/display_text.h"

// Labels are marked for translation in the panel's context (QT_TRANSLATE_NOOP, written
// out so that lupdate sees it); SpecPanel translates them.

namespace imucal::widgets {

namespace {

/// For keys whose range validateSpec() already checks.
constexpr double kNoLimit = std::numeric_limits<double>::infinity();

units::Unit unit(std::string_view key) { return *units::unitByKey(key); }

// Units of the spec file that the unit table (made for sensor data) does not hold.
const units::Unit kHertz{"hz", "Hz", "frequency", 1.0};
const units::Unit kMetrePerSecond{"m_s", "m/s", "speed", 1.0};
const units::Unit kPlainNumber{"", "", "number", 1.0};
/// The turn closure's: the attitude 1-sigma (deg) a motion leaves per sqrt(g s) of
/// specific force beyond gravity (filter.turn_closure_deg).
const units::Unit kClosureUnit{"deg_sqrt_g_s", "deg/sqrt(g s)", "turn closure", units::kDeg};

/// What 0 means for the keys where it is no value (SpecField::zeroMeans).
const char* zeroMeaningOf(std::string_view key) {
  static const std::pair<std::string_view, const char*> meanings[] = {
      {"gyro.bias_instability_deg_h", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"gyro.quantization_deg_s", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"gyro.range_deg_s", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "not given")},
      {"site.gravity_m_s2", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "normal gravity formula")},
      {"accel.bias_instability_ug", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"accel.quantization_mg", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"accel.range_g", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "not given")},
  };
  for (const auto& [k, meaning] : meanings)
    if (k == key) return meaning;
  return nullptr;
}

SpecField number(SpecGroup group, const char* label, std::string_view key, const units::Unit& u,
                 double plausibleMaximum, double* (*field)(SensorSpec&),
                 const char* note = nullptr, int component = -1) {
  return {group, label, key, component, u, plausibleMaximum, SpecFieldKind::Number, note, field, nullptr,
          zeroMeaningOf(key)};
}

SpecField wholeNumber(SpecGroup group, const char* label, std::string_view key, double plausibleMaximum,
                int* (*field)(SensorSpec&), const char* note = nullptr) {
  return {group, label, key, -1, kPlainNumber, plausibleMaximum, SpecFieldKind::Whole, note, nullptr, field};
}

/// A model option of DESIGN.md section 13: "auto", "off" or a number.
SpecField option(SpecGroup group, const char* label, std::string_view key, const units::Unit& u,
                 double plausibleMaximum, double* (*field)(SensorSpec&), OptionSetting* (*setting)(SensorSpec&),
                 const char* note) {
  SpecField f = number(group, label, key, u, plausibleMaximum, field, note);
  f.kind = SpecFieldKind::Option;
  f.setting = setting;
  return f;
}

// The words of the spec file (sensor_spec_json.h), which the panel also accepts typed.
const QString kAutoWord = QStringLiteral("auto");
const QString kOffWord = QStringLiteral("off");

QString plainNumberText(double value, const QLocale& locale) {
  return withoutGroupSeparator(locale).toString(value, 'f', QLocale::FloatingPointShortest);
}

}  // namespace

double SpecField::displayValue(const SensorSpec& spec) const {
  SensorSpec copy = spec;  // the accessors give non-const pointers
  if (kind == SpecFieldKind::Whole) return *count(copy);
  if (!number) return 0.0;
  return units::fromSi(number(copy)[component < 0 ? 0 : component], unit);
}

void SpecField::setDisplayValue(SensorSpec& spec, double value) const {
  if (kind == SpecFieldKind::Whole)
    *count(spec) = static_cast<int>(value);
  else if (number)
    number(spec)[component < 0 ? 0 : component] = units::toSi(value, unit);
}

OptionSetting SpecField::settingOf(const SensorSpec& spec) const {
  SensorSpec copy = spec;
  return setting ? *setting(copy) : OptionSetting::Value;
}

bool SpecField::flagOf(const SensorSpec& spec) const {
  SensorSpec copy = spec;
  return flag ? *flag(copy) : false;
}

QString autoText() { return QCoreApplication::translate("imucal::widgets::SpecPanel", "auto"); }
QString offText() { return QCoreApplication::translate("imucal::widgets::SpecPanel", "off"); }
bool isAutoText(const QString& text) {
  const QString t = text.trimmed();
  return t.compare(kAutoWord, Qt::CaseInsensitive) == 0 || t.compare(autoText(), Qt::CaseInsensitive) == 0;
}
bool isOffText(const QString& text) {
  const QString t = text.trimmed();
  return t.compare(kOffWord, Qt::CaseInsensitive) == 0 || t.compare(offText(), Qt::CaseInsensitive) == 0;
}

QString flagText(bool on) {
  return on ? QCoreApplication::translate("imucal::widgets::SpecPanel", "yes")
            : QCoreApplication::translate("imucal::widgets::SpecPanel", "no");
}

QString specValueText(const SpecField& field, const SensorSpec& spec, const QLocale& locale) {
  const char* context = "imucal::widgets::SpecPanel";
  switch (field.kind) {
    case SpecFieldKind::Check: return flagText(field.flagOf(spec));
    case SpecFieldKind::Choice: return field.settingOf(spec) == OptionSetting::Auto ? autoText() : offText();
    case SpecFieldKind::Option:
      if (field.settingOf(spec) == OptionSetting::Auto) return autoText();
      if (field.displayValue(spec) == 0.0) return offText();
      break;
    case SpecFieldKind::Number:
    case SpecFieldKind::Whole:
      if (field.zeroMeans && field.displayValue(spec) == 0.0)
        return QCoreApplication::translate(context, field.zeroMeans);
      break;
  }
  return QStringLiteral("%1 %2").arg(plainNumberText(field.displayValue(spec), locale), unitText(field.unit)).trimmed();
}

const std::vector<SpecField>& specFields() {
  using G = SpecGroup;
  static const std::vector<SpecField> fields = {
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias (1σ)"), "gyro.bias_deg_h", unit("deg_h"), 1e5,
             [](SensorSpec& s) { return &s.gyro.bias; }),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Scale factor (1σ)"), "gyro.scale_ppm", unit("ppm"), 1e5,
             [](SensorSpec& s) { return &s.gyro.scale; }),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Non-orthogonality (1σ)"), "gyro.nonorth_arcsec",
             unit("arcsec"), 1e5, [](SensorSpec& s) { return &s.gyro.nonorth; }),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Angle random walk"), "gyro.arw_deg_sqrt_h",
             unit("deg_sqrt_h"), 100, [](SensorSpec& s) { return &s.gyro.arw; }),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias instability"), "gyro.bias_instability_deg_h",
             unit("deg_h"), 1e5, [](SensorSpec& s) { return &s.gyro.biasInstability; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: none")),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias correlation time"), "gyro.bias_correlation_s",
             unit("s"), 1e6, [](SensorSpec& s) { return &s.gyro.biasCorrelationTime; }),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Quantization"), "gyro.quantization_deg_s", unit("deg_s"),
             10, [](SensorSpec& s) { return &s.gyro.quantization; }, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: none")),
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Full scale"), "gyro.range_deg_s", unit("deg_s"), 1e5,
             [](SensorSpec& s) { return &s.gyro.range; }, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: not known")),
      option(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "g-sensitivity (1σ)"), "gyro.g_sensitivity_deg_s_g",
             unit("deg_s_g"), 100, [](SensorSpec& s) { return &s.gyro.gSensitivity; },
             [](SensorSpec& s) { return &s.gyro.gSensitivitySetting; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Rate error per g of specific force, the prior 1σ of each of the "
                               "nine terms G.\nauto: on where the still poses' mean rates fit G f better than a bias "
                               "alone, held out and by an F-test at 1 %; the prior from that fit.\noff: no G (21 "
                               "terms, 30 filter states). A number: that prior.")),

      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias (1σ)"), "accel.bias_mg", unit("mg"), 1e3,
             [](SensorSpec& s) { return &s.accel.bias; }),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Scale factor (1σ)"), "accel.scale_ppm", unit("ppm"), 1e5,
             [](SensorSpec& s) { return &s.accel.scale; }),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Non-orthogonality (1σ)"), "accel.nonorth_arcsec",
             unit("arcsec"), 1e5, [](SensorSpec& s) { return &s.accel.nonorth; }),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Velocity random walk"), "accel.vrw_ug_sqrt_hz",
             unit("ug_sqrt_hz"), 1e5, [](SensorSpec& s) { return &s.accel.vrw; }),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias instability"), "accel.bias_instability_ug",
             unit("ug"), 1e6, [](SensorSpec& s) { return &s.accel.biasInstability; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: none")),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Bias correlation time"), "accel.bias_correlation_s",
             unit("s"), 1e6, [](SensorSpec& s) { return &s.accel.biasCorrelationTime; }),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Quantization"), "accel.quantization_mg", unit("mg"), 1e3,
             [](SensorSpec& s) { return &s.accel.quantization; }, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: none")),
      number(G::Accel, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Full scale"), "accel.range_g", unit("g"), 1e4,
             [](SensorSpec& s) { return &s.accel.range; }, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "0: not known")),

      {G::HandMotion, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Turned about a fixed centre (turntable, gimbal)"),
       "hand_motion.fixed_centre", -1, kPlainNumber, 0, SpecFieldKind::Check,
       QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "The unit turns about a fixed centre, as on a turntable or a "
                         "gimbal, and is not carried. Unchecked: it is turned by hand and carried up to “Carried "
                         "while turning” (0.3 m unless you say); a fixture that is lifted and set down is carried."),
       nullptr, nullptr, nullptr, nullptr, [](SensorSpec& s) { return &s.handMotion.fixedCentre; }},
      number(G::HandMotion, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Carried while turning"), "hand_motion.carry_m",
             unit("m"), 10, [](SensorSpec& s) { return &s.handMotion.carry; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "How far the unit may be moved during a turn: the position is held "
                               "only within each still period. 0: it turns in place")),
      option(G::HandMotion, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Rotation during holds"),
             "hand_motion.hold_rate_deg_s", unit("deg_s"), 100, [](SensorSpec& s) { return &s.handMotion.holdRate; },
             [](SensorSpec& s) { return &s.handMotion.holdRateSetting; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "The hand's rotation rate while it holds the unit still, RMS per "
                               "axis.\nauto: from the tilt the accelerometers see within the held poses beyond their "
                               "noise (chi-square at 1 %).\noff: the unit rests. A number: that rate.")),

      number(G::Sampling, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Sample rate"), "sample_rate_hz", kHertz, 1e5,
             [](SensorSpec& s) { return &s.sampleRate; }),
      number(G::Sampling, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Zero-motion updates"), "filter.update_rate_hz", kHertz,
             1e5, [](SensorSpec& s) { return &s.filter.updateRate; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Updates per second, at most the sample rate")),

      number(G::Site, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Latitude"), "site.latitude_deg", unit("deg"), kNoLimit,
             [](SensorSpec& s) { return &s.site.latitude; }, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "North positive")),
      number(G::Site, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Height"), "site.height_m", unit("m"), kNoLimit,
             [](SensorSpec& s) { return &s.site.height; }),
      number(G::Site, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Heading of body x"), "site.heading_deg", unit("deg"), 360,
             [](SensorSpec& s) { return &s.site.heading; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Azimuth of body x at the start, from north towards east, as far as "
                               "you know it. Its uncertainty is the initial attitude 1σ (Up); a "
                               "10° error misplaces the Earth rate by about 2 °/h.")),
      [] {
        SpecField gravity = number(
            G::Site, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Local gravity"), "site.gravity_m_s2", unit("m_s2"),
            kNoLimit, [](SensorSpec& s) { return &s.site.gravity; },
            QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "The site's gravity where you know it (a gravity survey). "
                              "Empty: the normal gravity formula at the latitude and height; the model check "
                              "allows for its error (about 0.5 mm/s², more in mountains)."));
        gravity.blankIsZero = true;
        return gravity;
      }(),

      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Initial attitude 1σ East"), "filter.attitude_sigma_arcmin",
             unit("arcmin"), 10800, [](SensorSpec& s) { return s.filter.attitudeSigma.data(); },
             nullptr, 0),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Initial attitude 1σ North"), "filter.attitude_sigma_arcmin",
             unit("arcmin"), 10800, [](SensorSpec& s) { return s.filter.attitudeSigma.data(); },
             nullptr, 1),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Initial attitude 1σ Up"), "filter.attitude_sigma_arcmin",
             unit("arcmin"), 10800, [](SensorSpec& s) { return s.filter.attitudeSigma.data(); },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "The uncertainty of the heading of body x"), 2),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Zero-velocity 1σ"), "filter.zupt_sigma_m_s",
             kMetrePerSecond, 10, [](SensorSpec& s) { return &s.filter.zuptSigma; }),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Zero-position 1σ"), "filter.position_sigma_m", unit("m"),
             10, [](SensorSpec& s) { return &s.filter.positionSigma; }),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Factor while turning"), "filter.turning_sigma_factor",
             kPlainNumber, 1e3, [](SensorSpec& s) { return &s.filter.turningSigmaFactor; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Measurement 1σ multiplier while the unit turns: 1 for a turntable, "
                               "more for hand rotation")),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Still time to start"), "filter.start_still_s", unit("s"),
             3600, [](SensorSpec& s) { return &s.filter.startStill; }),
      wholeNumber(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Filter passes at most"), "filter.max_passes", 20,
                  [](SensorSpec& s) { return &s.filter.maxPasses; },
                  QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Passes of the filter when re-linearizing to a fixed point")),
      option(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Turn closure"), "filter.turn_closure_deg",
             kClosureUnit, 90, [](SensorSpec& s) { return &s.filter.turnClosure; },
             [](SensorSpec& s) { return &s.filter.turnClosureSetting; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "The attitude 1σ a turn leaves per √(g·s) of specific force "
                               "beyond gravity: hand turns that do not close.\nauto: from how far the motions between "
                               "still poses miss the change of the gravity direction, on where a likelihood ratio "
                               "against none passes its 1 % bound.\noff: turns close. A number: that 1σ.")),
      {G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Noise from the log"), "filter.noise", -1, kPlainNumber,
       0, SpecFieldKind::Choice,
       QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "auto: the ARW and VRW of the first still period (Allan deviation "
                         "at 1 s) where they differ from the spec's beyond what its length can tell.\noff: the "
                         "spec's ARW and VRW as given."),
       nullptr, nullptr, nullptr, [](SensorSpec& s) { return &s.filter.noiseSetting; }},

      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Rotation rate"), "plan.rotation_rate_deg_s", unit("deg_s"),
             1e3, [](SensorSpec& s) { return &s.plan.rotationRate; }),
      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Rotation angle"), "plan.rotation_angle_deg", unit("deg"),
             360, [](SensorSpec& s) { return &s.plan.rotationAngle; }),
      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Still after each turn"), "plan.dwell_s", unit("s"), 3600,
             [](SensorSpec& s) { return &s.plan.dwell; }),
      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Initial still"), "plan.initial_still_s", unit("s"), 36000,
             [](SensorSpec& s) { return &s.plan.initialStill; }),
      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Final still"), "plan.final_still_s", unit("s"), 36000,
             [](SensorSpec& s) { return &s.plan.finalStill; }),
      number(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Target observability"), "plan.target_observability",
             kPlainNumber, 1e6, [](SensorSpec& s) { return &s.plan.targetObservability; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Planning stops when every term's degree reaches it")),
      wholeNumber(G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Maximum rotations"), "plan.max_rotations", 1e4,
                  [](SensorSpec& s) { return &s.plan.maxRotations; }),
  };
  return fields;
}

const char* specGroupTitle(SpecGroup group) {
  switch (group) {
    case SpecGroup::Gyro: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Gyroscope");
    case SpecGroup::Accel: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Accelerometer");
    case SpecGroup::HandMotion: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Hand motion");
    case SpecGroup::Sampling: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Sampling");
    case SpecGroup::Site: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Site");
    case SpecGroup::Filter: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Filter");
    case SpecGroup::Plan: break;
  }
  return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Plan");
}

const SpecField* specFieldOf(std::string_view key) {
  for (const SpecField& field : specFields())
    if (field.key == key) return &field;
  return nullptr;
}

QString specFieldName(std::string_view key) {
  const SpecField* field = specFieldOf(key);
  if (!field) return QString::fromUtf8(key.data(), static_cast<int>(key.size()));
  const char* context = "imucal::widgets::SpecPanel";
  return QCoreApplication::translate(context, "%1 › %2")
      .arg(QCoreApplication::translate(context, specGroupTitle(field->group)),
           QCoreApplication::translate(context, field->label));
}

namespace {

/// QString's index type: int in Qt 5, qsizetype in Qt 6.
using TextIndex = decltype(QString().size());

/// Where `key` stands in `text` as a whole key (not the start of a longer one), from
/// `from`; -1 when it does not.
TextIndex keyIndex(const QString& text, std::string_view key, TextIndex from) {
  const QString k = QString::fromUtf8(key.data(), static_cast<int>(key.size()));
  for (TextIndex at = text.indexOf(k, from); at >= 0; at = text.indexOf(k, at + 1)) {
    const TextIndex end = at + k.size();
    const bool whole = end == text.size() || !(text[end].isLetterOrNumber() || text[end] == QLatin1Char('_'));
    const bool starts = at == 0 || !(text[at - 1].isLetterOrNumber() || text[at - 1] == QLatin1Char('_') ||
                                     text[at - 1] == QLatin1Char('.'));
    if (whole && starts) return at;
  }
  return -1;
}

}  // namespace

std::vector<std::string_view> specKeysIn(const QString& text) {
  std::vector<std::pair<TextIndex, std::string_view>> found;
  for (const SpecField& field : specFields()) {
    if (field.component > 0) continue;  // one entry per key
    const TextIndex at = keyIndex(text, field.key, 0);
    if (at >= 0) found.emplace_back(at, field.key);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string_view> keys;
  for (const auto& entry : found) keys.push_back(entry.second);
  return keys;
}

QString withFieldNames(const QString& text) {
  QString result = text;
  for (const std::string_view key : specKeysIn(text)) {
    const QString name = QStringLiteral("\u201C%1\u201D").arg(specFieldName(key));
    for (TextIndex at = keyIndex(result, key, 0); at >= 0; at = keyIndex(result, key, at + name.size()))
      result.replace(at, static_cast<TextIndex>(key.size()), name);
  }
  return result;
}

}  // namespace imucal::widgets
