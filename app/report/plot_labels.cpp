#include "report/plot_labels.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>

#include "imucal/model/units.h"
#include "report/report_text.h"

namespace imucal::report {

namespace {

/// A label's height as a share of the y axis (8 pt on a plot about 10 cm tall, spaced).
constexpr double kLabelShare = 0.05;

}  // namespace

void labelCurveEnds(widgets::EstimatePlot& plot, const CalibrationRun& run) {
  if (run.history.empty()) return;
  const CalibrationSnapshot& last = run.history.back();
  const std::vector<int> terms = plot.terms();
  std::vector<double> y;
  for (const int term : terms) y.push_back(units::fromSi(last.estimate(term), termDisplayUnit(term)));

  // Spread the labels to at least one label height apart, in order, then move them
  // back by their mean shift so that they stay centred on the curve ends.
  plot.updateAxes();
  const QwtScaleDiv& scale = plot.axisScaleDiv(QwtPlot::yLeft);
  const double gap = kLabelShare * std::abs(scale.upperBound() - scale.lowerBound());
  std::vector<std::size_t> order(terms.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&y](std::size_t a, std::size_t b) { return y[a] < y[b]; });
  std::vector<double> placed = y;
  for (std::size_t k = 1; k < order.size(); ++k)
    placed[order[k]] = std::max(placed[order[k]], placed[order[k - 1]] + gap);
  double shift = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) shift += (placed[k] - y[k]) / double(y.size());

  for (std::size_t k = 0; k < terms.size(); ++k) {
    auto* marker = new QwtPlotMarker;
    marker->setValue(last.t, placed[k] - shift);
    QwtText label(termName(terms[k]));
    QFont font = label.font();
    font.setBold(true);
    label.setFont(font);
    marker->setLabel(label);
    marker->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
    marker->attach(&plot);  // the plot owns it
  }
}

}  // namespace imucal::report
