#include "imucal/widgets/estimate_plot.h"

#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include "imucal/widgets/display_text.h"
#include "imucal/widgets/plot_style.h"

namespace imucal::widgets {

EstimatePlot::EstimatePlot(const SnapshotBuffer& buffer, TermGroup group, QWidget* parent)
    : ConvergencePlot(buffer, parent), group_(group), terms_(termsOf(group)) {
  // A narrow plot wraps its title rather than clipping it; the value axis names only the
  // unit (the title says what), which fits a short plot.
  QwtText title(termGroupTitle(group));
  title.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
  setTitle(title);
  const QString unit = unitText(termDisplayUnit(terms_.front()));
  setAxisTitle(QwtPlot::yLeft, QwtText(unit));
  setReadoutUnit(unit);

  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const int term = terms_[i];
    // Colour and dash both by position, so that the terms read apart in grey too.
    const int style = static_cast<int>(i);

    auto* band = new QwtPlotIntervalCurve;
    QColor fill = seriesColour(style);
    fill.setAlpha(45);
    // The band is a fill without edges: the estimate's dash tells the terms apart, and
    // the dashed, translucent edges were two thirds of the PDF report's vertices (each
    // dash a path of its own; bench_report: 2.49 MB and 0.96 s before, 0.50 MB and
    // 0.21 s after, with the vector point budget of convergence_plot.cpp).
    band->setPen(QPen(Qt::NoPen));
    band->setBrush(fill);
    band->setItemAttribute(QwtPlotItem::Legend, false);
    band->setData(new TermBandSeries(buffer, term, pointBudget()));
    band->setZ(10.0);

    auto* estimate = new QwtPlotCurve(termName(term));
    estimate->setPen(seriesPen(style, style, 1.6));
    estimate->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    estimate->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    estimate->setLegendIconSize(QSize(36, 10));  // a whole dash pattern
    estimate->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    estimate->setData(new TermCurveSeries(buffer, term, TermCurveSeries::Quantity::Estimate, pointBudget()));
    estimate->setZ(20.0);

    auto* truth = new QwtPlotMarker;
    truth->setLineStyle(QwtPlotMarker::HLine);
    truth->setLinePen(seriesPen(style, 1, 1.0));  // every truth thin and dashed, as the report's caption says
    truth->setZ(15.0);
    truth->setItemAttribute(QwtPlotItem::AutoScale, true);  // only while visible
    truth->setVisible(false);

    estimate->attach(this);  // first: its legend entry leads
    band->attach(this);
    truth->attach(this);
    estimates_.push_back(estimate);
    bands_.push_back(band);
    truths_.push_back(truth);
    addTermItems(term, {estimate, band});
  }
}

void EstimatePlot::setTruth(const TermVector& truth) {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    truths_[i]->setYValue(truth(terms_[i]) / termDisplayUnit(terms_[i]).toSi);
    truths_[i]->setVisible(isTermVisible(terms_[i]));
  }
  hasTruth_ = true;
  requestReplot();
}

void EstimatePlot::clearTruth() {
  for (QwtPlotMarker* marker : truths_) marker->setVisible(false);
  hasTruth_ = false;
  requestReplot();
}

void EstimatePlot::termVisibilityChanged(int term, bool visible) {
  for (std::size_t i = 0; i < terms_.size(); ++i)
    if (terms_[i] == term) truths_[i]->setVisible(visible && hasTruth_);
}

}  // namespace imucal::widgets
