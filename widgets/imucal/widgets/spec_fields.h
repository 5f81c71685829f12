#pragma once
// The numbers of a sensor spec that the spec panel edits, one entry per editor: where
// it stands in the JSON (the key path validateSpec() names in a SpecProblem), its group
// and label, its display unit and the largest value that is plausible when typed.
//
// Raw counts, hand motion and log columns are not listed: the panel keeps them as they
// come.

#include <QString>
#include <string_view>
#include <vector>

#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

namespace imucal::widgets {

/// The panel's groups, in the order they are laid out.
enum class SpecGroup { Gyro, Accel, Sampling, Site, Filter, Plan };

struct SpecField {
  SpecGroup group;
  const char* label;     ///< English, translated in the context "imucal::widgets::SpecPanel"
  std::string_view key;  ///< JSON key path, "gyro.arw_deg_sqrt_h"
  int component;         ///< 0, 1, 2 of a three-number key; -1 for a single number
  units::Unit unit;      ///< display unit (factor 1 for Hz, m/s, plain numbers, ...)
  /// Largest |value| (display unit) accepted from the keyboard: a bigger one is most
  /// likely typed in the wrong unit.
  double plausibleMaximum;
  bool whole;            ///< a whole number (max_rotations)
  const char* note;      ///< tooltip beyond the key and unit, translated like `label`; may be null
  double* (*number)(SensorSpec&);  ///< the SI double, unless `whole`
  int* (*count)(SensorSpec&);      ///< the whole number, if `whole`
  /// What 0 means where it is no value ("none", "not given", "off"), translated like
  /// `label`; null where 0 is a value. The report writes it instead of the 0.
  const char* zeroMeans = nullptr;

  /// The value in the display unit, exactly as it was typed if it was (units::fromSi).
  double displayValue(const SensorSpec& spec) const;
  /// Sets the spec's value from a display value.
  void setDisplayValue(SensorSpec& spec, double value) const;
};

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
