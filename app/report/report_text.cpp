#include "report/report_text.h"

#include <cmath>

#include "imucal/model/error_model.h"
#include "imucal/io/terms_json.h"
#include "imucal/widgets/display_text.h"

namespace imucal::report {

QString termName(int term) { return io::termKey(term); }

QString termUnitText(int term) { return widgets::unitText(termDisplayUnit(term)); }

QString termValueText(int term, double si, const QLocale& locale) {
  return widgets::fixedText(units::fromSi(si, termDisplayUnit(term)), kValueDecimals, locale);
}

QString observabilityText(double degree, const QLocale& locale) {
  return widgets::fixedText(degree, kObservabilityDecimals, locale);
}

QString specNumberText(double value, const QLocale& locale) {
  return widgets::withoutGroupSeparator(locale).toString(value, 'f', QLocale::FloatingPointShortest);
}

QString secondsText(double seconds, const QLocale& locale) {
  const bool whole = std::abs(seconds - std::round(seconds)) < 0.05;
  return Report::tr("%1 s").arg(widgets::fixedText(seconds, whole ? 0 : 1, locale));
}

}  // namespace imucal::report
