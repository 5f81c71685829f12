#pragma once
// The report's words and numbers: its translation context, and how a term's value and
// observability degree are printed (the test reads them back from the PDF's text).

#include <QCoreApplication>
#include <QLocale>
#include <QString>

namespace imucal::report {

/// The translation context of every sentence in the report.
class Report {
  Q_DECLARE_TR_FUNCTIONS(imucal::report::Report)
};

/// Decimals of a term's value and sigma in its display unit (termDisplayUnit).
inline constexpr int kValueDecimals = 3;
/// Decimals of an observability degree.
inline constexpr int kObservabilityDecimals = 1;

/// "Bgx", ...
QString termName(int term);
/// The display unit of a term as printed: "°/h", "µg", "ppm", "arcsec".
QString termUnitText(int term);
/// A term's SI value (or sigma) in its display unit with kValueDecimals decimals.
QString termValueText(int term, double si, const QLocale& locale);
/// An observability degree with kObservabilityDecimals decimals.
QString observabilityText(double degree, const QLocale& locale);
/// A number as it was typed into a spec: the shortest form that reads back exactly.
QString specNumberText(double value, const QLocale& locale);
/// A time in seconds, whole or with one decimal: "60 s", "12.5 s".
QString secondsText(double seconds, const QLocale& locale);

}  // namespace imucal::report
