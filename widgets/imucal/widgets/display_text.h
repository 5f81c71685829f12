#pragma once
// How numbers and units read on screen: unit symbols with their typographic signs
// ("°/h", "µg/√Hz") and numbers to a number of significant digits.

#include <QLocale>
#include <QString>

#include "imucal/model/units.h"
#include "imucal/sim/rotation_sequence.h"

namespace imucal::widgets {

/// Term i's name ("Bgx", ...), as the tables and legends show it.
QString termName(int term);

/// A body axis with its sign, "+x", "-z"; `unbreakable`: the sign held to its letter
/// (a non-breaking hyphen) where a narrow list wraps the line.
QString axisText(const SignedAxis& axis, bool unbreakable = false);

/// The symbol of a display unit as shown in the UI: "deg/h" -> "°/h", "ug" -> "µg",
/// "deg/sqrt(h)" -> "°/√h"; units without a nicer form keep their symbol.
QString unitText(const units::Unit& unit);

/// `locale` writing numbers without group separators ("1860", not "1,860").
QLocale withoutGroupSeparator(const QLocale& locale);

/// The decimals that show `value` with `digits` significant digits in fixed notation,
/// between 0 and 6.
int decimalsFor(double value, int digits);

/// `value` with `decimals` decimals, in `locale` without group separators ("1860.0");
/// empty for NaN.
QString fixedText(double value, int decimals, const QLocale& locale = QLocale());

/// `value` with `digits` significant digits in fixed notation ("20.03", "0.005200",
/// "2000"), as fixedText().
QString significantText(double value, int digits, const QLocale& locale = QLocale());

/// A count with its noun: `one` for 1, `many` otherwise, each a translated text with %1
/// for the number ("1 warning", "3 warnings"). English is the source language and has
/// no translation file to take plural forms from.
QString countText(int n, const QString& one, const QString& many);

}  // namespace imucal::widgets
