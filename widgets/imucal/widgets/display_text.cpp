#include "imucal/widgets/display_text.h"

#include <QStringView>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "imucal/io/terms_json.h"

namespace imucal::widgets {

QString termName(int term) { return io::termKey(term); }

QString axisText(const SignedAxis& axis, bool unbreakable) {
  QString text = QString::fromStdString(axis.name());
  if (unbreakable) text.replace(QLatin1Char('-'), QChar(0x2011));
  return text;
}

QString unitText(const units::Unit& unit) {
  struct Typeset {
    std::string_view key;
    const char16_t* text;
  };
  static constexpr Typeset kTypeset[] = {
      {"deg_s", u"°/s"},       {"deg_h", u"°/h"},         {"deg", u"°"},
      {"ug", u"µg"},           {"m_s2", u"m/s²"},         {"deg_sqrt_h", u"°/√h"},
      {"ug_sqrt_hz", u"µg/√Hz"}, {"us", u"µs"},      {"deg_sqrt_g_s", u"°/√(g·s)"},
      {"deg_s_g", u"°/s/g"},   {"deg_h_g", u"°/h/g"},
  };
  for (const Typeset& t : kTypeset)
    if (t.key == unit.key) return QStringView(t.text).toString();
  return QString::fromUtf8(unit.symbol.data(), static_cast<int>(unit.symbol.size()));
}

QLocale withoutGroupSeparator(const QLocale& locale) {
  QLocale plain = locale;
  plain.setNumberOptions(plain.numberOptions() | QLocale::OmitGroupSeparator);
  return plain;
}

int decimalsFor(double value, int digits) {
  constexpr int kMaxDecimals = 6;
  if (!std::isfinite(value) || value == 0.0) return std::clamp(digits - 1, 0, kMaxDecimals);
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
  return std::clamp(digits - 1 - magnitude, 0, kMaxDecimals);
}

QString fixedText(double value, int decimals, const QLocale& locale) {
  if (std::isnan(value)) return {};
  return withoutGroupSeparator(locale).toString(value, 'f', decimals);
}

QString significantText(double value, int digits, const QLocale& locale) {
  return fixedText(value, decimalsFor(value, digits), locale);
}

QString countText(int n, const QString& one, const QString& many) { return (n == 1 ? one : many).arg(n); }

}  // namespace imucal::widgets
