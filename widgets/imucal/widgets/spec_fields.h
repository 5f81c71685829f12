#pragma once
// The values of a sensor spec that the spec panel edits, one entry per editor: where
// it stands in the JSON (the key path validateSpec() names in a SpecProblem), its group
// and label, its display unit and the largest value that is plausible when typed. Most
// are numbers; the model options of DESIGN.md section 13 are "auto", "off" or a number
// (Option), "auto" or "off" (Choice), and the fixed centre is a flag (Check).
//
// Raw counts, the simulated hand, the simulation section and log columns are not
// listed: the panel keeps them as they come.

#include <QLocale>
#include <QString>
#include <string_view>
#include <vector>

#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal::widgets {

/// The panel's groups, in the order they are laid out.
enum class SpecGroup { Gyro, Accel, HandMotion, Sampling, Site, Filter, Plan };

/// What an editor holds.
enum class SpecFieldKind {
  Number,  ///< a number in the display unit
  Whole,   ///< a whole number (max_rotations)
  Option,  ///< "auto", "off" or a number: a setting and its value (OptionSetting)
  Choice,  ///< "auto" or "off": a setting only (filter.noise)
  Check    ///< a flag (hand_motion.fixed_centre)
};

struct SpecField {
  SpecGroup group;
  const char* label;     ///< English, translated in the context "imucal::widgets::SpecPanel"
  std::string_view key;  ///< JSON key path, "gyro.arw_deg_sqrt_h"
  int component;         ///< 0, 1, 2 of a three-number key; -1 for a single number
  units::Unit unit;      ///< display unit (factor 1 for Hz, m/s, plain numbers, ...)
  /// Largest |value| (display unit) accepted from the keyboard: a bigger one is most
  /// likely typed in the wrong unit.
  double plausibleMaximum;
  SpecFieldKind kind;
  const char* note;      ///< tooltip beyond the key and unit, translated like `label`; may be null
  double* (*number)(SensorSpec&);  ///< the SI double: Number, Option
  int* (*count)(SensorSpec&);      ///< Whole
  /// What 0 means where it is no value ("none", "not given", "off"), translated like
  /// `label`; null where 0 is a value. The report writes it instead of the 0.
  const char* zeroMeans = nullptr;
  OptionSetting* (*setting)(SensorSpec&) = nullptr;  ///< Option, Choice
  bool* (*flag)(SensorSpec&) = nullptr;              ///< Check
  /// A Number whose editor shows 0 as empty and takes an empty one as 0 (site gravity:
  /// empty is the normal gravity formula, `zeroMeans`).
  bool blankIsZero = false;

  /// The value in the display unit, exactly as it was typed if it was (units::fromSi);
  /// for an Option, its value in force (0 for off, or auto before a log decided it).
  double displayValue(const SensorSpec& spec) const;
  /// Sets the spec's value from a display value (Number, Whole, Option's value).
  void setDisplayValue(SensorSpec& spec, double value) const;
  /// The setting of an Option or Choice; Value for the other kinds.
  OptionSetting settingOf(const SensorSpec& spec) const;
  /// The flag of a Check; false for the other kinds.
  bool flagOf(const SensorSpec& spec) const;
};

/// "auto" and "off" as the panel shows them (translated), and whether `text` is one of
/// them, in the user's language or as the spec file writes it.
QString autoText();
QString offText();
bool isAutoText(const QString& text);
bool isOffText(const QString& text);
/// A flag's value as the panel's check box means it: "yes" or "no", translated.
QString flagText(bool on);

/// A field's value as the report shows it: a number with its display unit ("0.25 °/√h"),
/// "auto" or "off" for an option, "yes" or "no" for a flag, the zero's meaning where 0 is
/// none (`zeroMeans`), all in `locale`.
QString specValueText(const SpecField& field, const SensorSpec& spec, const QLocale& locale);

/// All edited fields, grouped, in layout order.
const std::vector<SpecField>& specFields();

/// The English name of a group, translated in the context "imucal::widgets::SpecPanel".
const char* specGroupTitle(SpecGroup group);

/// The field of a JSON key (the first of a three-number key's); null where the panel has
/// none.
const SpecField* specFieldOf(std::string_view key);
/// A field as the user sees it, "Gyroscope › g-sensitivity (1σ)", translated; the key
/// itself where the panel has no field.
QString specFieldName(std::string_view key);
/// The keys of panel fields that `text` (a message of the core's) names, in order.
std::vector<std::string_view> specKeysIn(const QString& text);
/// `text` with each key of a panel field in it replaced by the field's name in quotes:
/// "plan.dwell_s: ..." -> "“Plan › Still after each turn”: ..." (DESIGN.md section 13:
/// findings in the user's words).
QString withFieldNames(const QString& text);

}  // namespace imucal::widgets
