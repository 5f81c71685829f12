#include "imucal/widgets/spec_fields.h"

#include <QCoreApplication>
#include <QtGlobal>
#include <algorithm>
#include <limits>
#include <utility>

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

/// What 0 means for the keys where it is no value (SpecField::zeroMeans).
const char* zeroMeaningOf(std::string_view key) {
  static const std::pair<std::string_view, const char*> meanings[] = {
      {"gyro.bias_instability_deg_h", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"gyro.quantization_deg_s", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "none")},
      {"gyro.range_deg_s", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "not given")},
      {"gyro.g_sensitivity_deg_s_g", QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "off")},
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
  return {group, label, key, component, u, plausibleMaximum, false, note, field, nullptr, zeroMeaningOf(key)};
}

}  // namespace

double SpecField::displayValue(const SensorSpec& spec) const {
  SensorSpec copy = spec;  // the accessors give non-const pointers
  if (whole) return *count(copy);
  return units::fromSi(number(copy)[component < 0 ? 0 : component], unit);
}

void SpecField::setDisplayValue(SensorSpec& spec, double value) const {
  if (whole)
    *count(spec) = static_cast<int>(value);
  else
    number(spec)[component < 0 ? 0 : component] = units::toSi(value, unit);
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
      number(G::Gyro, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "g-sensitivity (1σ)"), "gyro.g_sensitivity_deg_s_g",
             unit("deg_s_g"), 100, [](SensorSpec& s) { return &s.gyro.gSensitivity; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Rate error per g of specific force, each of the nine terms G: "
                               "0 leaves them out (21 terms, 30 filter states)")),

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
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Carried while turning"), "hand_motion.carry_m", unit("m"),
             10, [](SensorSpec& s) { return &s.handMotion.carry; },
             QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "How far the unit may be moved during a turn: the position is held "
                               "only within each still period. 0: it turns in place")),
      number(G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Still time to start"), "filter.start_still_s", unit("s"),
             3600, [](SensorSpec& s) { return &s.filter.startStill; }),
      {G::Filter, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Filter passes at most"), "filter.max_passes", -1,
       kPlainNumber, 20, true,
       QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Passes of the filter when re-linearizing to a fixed point"),
       nullptr, [](SensorSpec& s) { return &s.filter.maxPasses; }},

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
      {G::Plan, QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Maximum rotations"), "plan.max_rotations", -1, kPlainNumber, 1e4,
       true, nullptr, nullptr, [](SensorSpec& s) { return &s.plan.maxRotations; }},
  };
  return fields;
}

const char* specGroupTitle(SpecGroup group) {
  switch (group) {
    case SpecGroup::Gyro: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Gyroscope");
    case SpecGroup::Accel: return QT_TRANSLATE_NOOP("imucal::widgets::SpecPanel", "Accelerometer");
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

/// Where `key` stands in `text` as a whole key (not the start of a longer one), from
/// `from`; -1 when it does not.
int keyIndex(const QString& text, std::string_view key, int from) {
  const QString k = QString::fromUtf8(key.data(), static_cast<int>(key.size()));
  for (int at = text.indexOf(k, from); at >= 0; at = text.indexOf(k, at + 1)) {
    const int end = at + k.size();
    const bool whole = end == text.size() || !(text[end].isLetterOrNumber() || text[end] == QLatin1Char('_'));
    const bool starts = at == 0 || !(text[at - 1].isLetterOrNumber() || text[at - 1] == QLatin1Char('_') ||
                                     text[at - 1] == QLatin1Char('.'));
    if (whole && starts) return at;
  }
  return -1;
}

}  // namespace

std::vector<std::string_view> specKeysIn(const QString& text) {
  std::vector<std::pair<int, std::string_view>> found;
  for (const SpecField& field : specFields()) {
    if (field.component > 0) continue;  // one entry per key
    const int at = keyIndex(text, field.key, 0);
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
    for (int at = keyIndex(result, key, 0); at >= 0; at = keyIndex(result, key, at + name.size()))
      result.replace(at, static_cast<int>(key.size()), name);
  }
  return result;
}

}  // namespace imucal::widgets
