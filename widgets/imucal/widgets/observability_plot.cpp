#include "imucal/widgets/observability_plot.h"

#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>

#include "imucal/model/error_model.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/plot_style.h"
#include "imucal/widgets/term_groups.h"

namespace imucal::widgets {

namespace {
constexpr double kDefaultTarget = 10.0;  // sigma_max of the paper's scenarios
}

ObservabilityPlot::ObservabilityPlot(const SnapshotBuffer& buffer, QWidget* parent)
    : ConvergencePlot(buffer, parent), targetMarker_(new QwtPlotMarker) {
  setTitle(QwtText(tr("Observability degree")));
  setAxisTitle(QwtPlot::yLeft, QwtText(tr("Degree \u221A(P\u2080/P)")));
  setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);

  for (int term = 0; term < kTermCount; ++term) {
    auto* curve = new QwtPlotCurve(termName(term));
    curve->setPen(seriesPen(static_cast<int>(termGroup(term)), positionInGroup(term)));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendIconSize(QSize(28, 10));
    curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    curve->setData(new TermCurveSeries(buffer, term, TermCurveSeries::Quantity::Observability, pointBudget()));
    curve->attach(this);
    curves_.push_back(curve);
    addTermItems(term, {curve});
  }

  setTermCount(kBaseTermCount);

  targetMarker_->setLineStyle(QwtPlotMarker::HLine);
  targetMarker_->setLinePen(QColor(200, 0, 0), 1.5, Qt::DashLine);
  targetMarker_->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  targetMarker_->setItemAttribute(QwtPlotItem::AutoScale, true);  // the axis reaches the target
  targetMarker_->attach(this);
  setTarget(kDefaultTarget);
}

void ObservabilityPlot::setTarget(double degree) {
  targetMarker_->setYValue(degree);
  QwtText label(tr("target %1").arg(degree));
  label.setColor(QColor(200, 0, 0));
  targetMarker_->setLabel(label);
  requestReplot();
}

void ObservabilityPlot::setTermCount(int count) {
  for (int term = kGSensitivityOffset; term < kTermCount; ++term) {
    curves_[term]->setVisible(term < count);
    curves_[term]->setItemAttribute(QwtPlotItem::Legend, term < count);
  }
  requestReplot();
}

double ObservabilityPlot::target() const { return targetMarker_->yValue(); }

}  // namespace imucal::widgets
