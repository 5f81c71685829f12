// The noise page: the Allan deviation of a still recording (the log's first still
// period, or a file of `imucal noise`), a table of each axis's figures beside the
// spec's, and the log-log plots with the lines the figures were read from.
#include <algorithm>

#include <QPainter>

#include "imucal/io/noise_json.h"
#include "imucal/widgets/allan_plot.h"
#include "imucal/widgets/plot_render.h"
#include "report/report_sections.h"
#include "report/report_text.h"

namespace imucal::report {

namespace {

constexpr double kPlotGapMm = 4.0;
/// The plots' height at most, and the least that is worth drawing below the tables.
constexpr double kPlotHeightMm = 95.0, kLeastPlotHeightMm = 60.0;
constexpr int kDigits = 3;  ///< significant digits of a figure

QString unitText(int sensor, int figure) {
  static const char* const kUnits[2][3] = {{"°/√h", "°/h", "°/h/√h"}, {"µg/√Hz", "µg", "µg/√s"}};
  return QString::fromUtf8(kUnits[sensor][figure]);
}

QString number(double value, const QLocale& locale) { return locale.toString(value, 'g', kDigits); }

/// "0.347 [0.250, 0.572]", "< 4.5" for a bound, "–" where the curve does not reach.
QString figureText(const NoiseFigure& f, double unit, const QLocale& locale) {
  switch (f.status) {
    case NoiseFigure::Status::Measured:
      return Report::tr("%1 [%2, %3]").arg(number(f.value / unit, locale), number(f.lower / unit, locale),
                                           number(f.upper / unit, locale));
    case NoiseFigure::Status::UpperBound: return Report::tr("< %1").arg(number(f.value / unit, locale));
    case NoiseFigure::Status::NotAvailable: break;
  }
  return QStringLiteral("–");
}

/// The spec's white density and its Gauss-Markov bias as the bias instability its Allan
/// deviation shows (its peak over 0.664), in SI.
std::pair<double, double> specFigures(const SensorSpec& spec, int sensor) {
  const double white = sensor == 0 ? spec.gyro.arw : spec.accel.vrw;
  const GaussMarkov bias = sensor == 0 ? GaussMarkov{spec.gyro.biasInstability, spec.gyro.biasCorrelationTime}
                                       : GaussMarkov{spec.accel.biasInstability, spec.accel.biasCorrelationTime};
  return {white, gaussMarkovPeakAdev(bias) / kFlickerFloor};
}

std::vector<TableColumn> noiseColumns(int sensor) {
  const Qt::Alignment right = Qt::AlignRight, left = Qt::AlignLeft;
  const QString white = sensor == 0 ? Report::tr("ARW (%1)") : Report::tr("VRW (%1)");
  return {{sensor == 0 ? Report::tr("Gyro") : Report::tr("Accel."), 14, left},
          {white.arg(unitText(sensor, 0)), 36, right},
          {Report::tr("Bias instability (%1)").arg(unitText(sensor, 1)), 36, right},
          {Report::tr("Floor τ (s)"), 18, right},
          {Report::tr("Rate RW (%1)").arg(unitText(sensor, 2)), 28, right}};
}

std::vector<TableRow> noiseRows(const ReportInput& input, int sensor) {
  const NoiseReport& report = *input.noise;
  const io::NoiseDisplayUnits& u = io::noiseDisplayUnits(sensor);
  const QLocale& locale = input.locale;
  const auto [specWhite, specInstability] = specFigures(input.spec, sensor);
  std::vector<TableRow> rows;
  for (int axis = 0; axis < 3; ++axis) {
    const ChannelNoise& c = report.channels[std::size_t(3 * sensor + axis)];
    TableRow row;
    row.cells = {QStringLiteral("xyz").mid(axis, 1), figureText(c.white, u.white, locale),
                 figureText(c.instability, u.instability, locale),
                 c.floorTau > 0.0 ? number(c.floorTau, locale) : QStringLiteral("–"),
                 figureText(c.randomWalk, u.walk, locale)};
    // Noisier than the spec beyond the interval: the filter's noise model is too low.
    row.emphasised = c.white.measured() && specWhite > 0.0 && c.white.lower > specWhite;
    rows.push_back(row);
  }
  TableRow spec;
  spec.cells = {Report::tr("spec"), specWhite > 0.0 ? number(specWhite / u.white, locale) : QStringLiteral("–"),
                specInstability > 0.0 ? number(specInstability / u.instability, locale) : QStringLiteral("–"),
                QString(), QString()};
  rows.push_back(spec);
  return rows;
}

QString periodText(const ReportInput& input) {
  const NoiseReport& report = *input.noise;
  const QLocale& locale = input.locale;
  const QString counted = Report::tr("%1 samples, %2 at %3 Hz")
                              .arg(locale.toString(qulonglong(report.samples)), secondsText(report.duration, locale),
                                   number(report.sampleRate, locale));
  if (input.noiseOf.stillPeriod)
    return Report::tr("the log's first still period, %1 to %2 (%3), where the filter starts and the model check "
                      "reads the noise")
        .arg(secondsText(input.noiseOf.stillPeriod->first, locale),
             secondsText(input.noiseOf.stillPeriod->second, locale), counted);
  return Report::tr("the whole still recording (%1)").arg(counted);
}

void paintPlots(ReportCanvas& canvas, const NoiseReport& report, double height) {
  canvas.block(height, [&](QPainter& painter, const QRectF& rect) {
    const double gap = canvas.mm(kPlotGapMm), width = (rect.width() - gap) / 2.0;
    for (int sensor = 0; sensor < 2; ++sensor) {
      widgets::AllanPlot plot(sensor);
      plot.setReport(report);
      widgets::renderPlot(plot, &painter, QRectF(rect.left() + sensor * (width + gap), rect.top(), width, height));
    }
  });
}

}  // namespace

void paintNoisePage(ReportCanvas& canvas, const ReportInput& input) {
  if (!input.noise) return;
  const NoiseReport& report = *input.noise;
  canvas.newPage();
  canvas.heading(Report::tr("Noise"));
  QString text = Report::tr("The overlapping Allan deviation of %1, each axis with its 95 % interval, and the figures "
                            "read off it by the slope method of IEEE Std 952: white noise at 1 s, the bias "
                            "instability at the flat floor (over 0.664), the rate random walk (RW) at 3 s. \"< x\": the "
                            "curve does not show the term, x is an upper bound. The spec's row gives its white noise "
                            "and its Gauss-Markov bias as the floor its Allan deviation reaches. Bold on grey: white "
                            "noise above the spec's beyond its interval, so that the filter's noise model is too "
                            "low.")
                     .arg(periodText(input));
  if (report.gaps > 0)
    text += QLatin1Char(' ') + Report::tr("%n step(s) longer than 1.5 sample intervals: the curve takes the samples as "
                                          "evenly spaced.",
                                          nullptr, int(report.gaps));
  canvas.paragraph(text, TextStyle::Small);
  for (int sensor = 0; sensor < 2; ++sensor) {
    canvas.skip(2.0);
    canvas.table(noiseColumns(sensor), noiseRows(input, sensor));
  }
  canvas.skip(kPlotGapMm);
  const double room = canvas.remaining();
  paintPlots(canvas, report, room < canvas.mm(kLeastPlotHeightMm) ? canvas.mm(kPlotHeightMm)
                                                                 : std::min(room, canvas.mm(kPlotHeightMm)));
}

}  // namespace imucal::report
