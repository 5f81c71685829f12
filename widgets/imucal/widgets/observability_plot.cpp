#include "imucal/widgets/observability_plot.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include <QVector>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include "imucal/widgets/display_text.h"
#include "imucal/widgets/end_labels.h"
#include "imucal/widgets/plot_style.h"

namespace imucal::widgets {

namespace {

constexpr double kDefaultTarget = 10.0;  // sigma_max of the paper's scenarios

QwtPlotCurve* newCurve(const QString& title, double z) {
  auto* curve = new QwtPlotCurve(title);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
  curve->setZ(z);
  return curve;
}

/// The last point of a curve; false for an empty one.
bool lastPoint(const QwtPlotCurve* curve, QPointF& point) {
  if (curve->dataSize() == 0) return false;
  point = curve->data()->sample(curve->dataSize() - 1);
  return true;
}

}  // namespace

ObservabilityPlot::ObservabilityPlot(const SnapshotBuffer& buffer, QWidget* parent)
    : ConvergencePlot(buffer, parent),
      targetMarker_(new QwtPlotMarker),
      weakestMarker_(new QwtPlotMarker),
      endLabels_(new EndLabels) {
  setAxisTitle(QwtPlot::yLeft, QwtText(tr("Degree \u221A(P\u2080/P)")));
  setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
  setEmptyRange(1.0, kDefaultTarget);
  insertLegend(nullptr);  // 21 entries said less than the names at the curve ends

  for (int term = 0; term < kTermCount; ++term) {
    QwtPlotCurve* achieved = newCurve(termName(term), 20.0);
    achieved->setData(new TermCurveSeries(buffer, term, TermCurveSeries::Quantity::Observability, pointBudget()));
    achieved->attach(this);
    QwtPlotCurve* predicted = newCurve(termName(term), 15.0);
    predicted->attach(this);
    curves_.push_back(achieved);
    predicted_.push_back(predicted);
    addTermItems(term, {achieved, predicted});
  }

  targetMarker_->setLineStyle(QwtPlotMarker::HLine);
  targetMarker_->setLinePen(QColor(200, 0, 0), 1.5, Qt::DashLine);
  targetMarker_->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  targetMarker_->setItemAttribute(QwtPlotItem::AutoScale, true);  // the axis reaches the target
  targetMarker_->attach(this);

  weakestMarker_->setSymbol(
      new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::NoBrush), QPen(QColor(40, 40, 40), 1.5), QSize(12, 12)));
  weakestMarker_->setZ(35.0);
  weakestMarker_->setVisible(false);
  weakestMarker_->attach(this);

  endLabels_->attach(this);

  setTermCount(kBaseTermCount);
  setTarget(kDefaultTarget);
  updateItems();  // the title
}

void ObservabilityPlot::setTarget(double degree) {
  targetMarker_->setYValue(degree);
  QwtText label(tr("target %1").arg(degree));
  label.setColor(QColor(200, 0, 0));
  targetMarker_->setLabel(label);
  requestReplot();
}

void ObservabilityPlot::setTermCount(int count) {
  termCount_ = count;
  for (int term = kGSensitivityOffset; term < kTermCount; ++term) curves_[term]->setVisible(term < count);
  requestReplot();
}

double ObservabilityPlot::target() const { return targetMarker_->yValue(); }

void ObservabilityPlot::setTermTargets(const TermVector& degrees) {
  termTargets_ = degrees;
  requestReplot();
}

void ObservabilityPlot::setPrediction(const std::vector<double>& times, const std::vector<TermVector>& degrees) {
  const std::size_t count = std::min(times.size(), degrees.size());
  for (int term = 0; term < kTermCount; ++term) {
    QVector<QPointF> points;
    for (std::size_t i = 0; i < count; ++i) points.append(QPointF(times[i], degrees[i](term)));
    predicted_[term]->setSamples(points);
  }
  requestReplot();
}

void ObservabilityPlot::clearPrediction() { setPrediction({}, {}); }

const QwtPlotCurve* ObservabilityPlot::leadingCurve(int term) const {
  return buffer().size() > 0 ? curves_[term] : predicted_[term];
}

bool ObservabilityPlot::latestDegrees(TermVector& degrees) const {
  for (int term = 0; term < kTermCount; ++term) {
    QPointF point;
    if (!lastPoint(leadingCurve(term), point)) return false;
    degrees(term) = point.y();
  }
  return true;
}

void ObservabilityPlot::updateItems() {
  emphasised_.clear();
  weakest_ = -1;
  atTarget_ = 0;
  TermVector degrees;
  if (latestDegrees(degrees)) {
    std::vector<int> ranked(static_cast<std::size_t>(termCount_));
    std::iota(ranked.begin(), ranked.end(), 0);
    // Weakest: the lowest share of its required degree (with one target for all, the
    // lowest degree), as the results' banner ranks; a term that requires nothing last.
    const auto share = [&](int term) {
      const double required = termTargets_ ? (*termTargets_)(term) : target();
      return required > 0.0 ? degrees(term) / required : std::numeric_limits<double>::infinity();
    };
    std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
      const double sa = share(a), sb = share(b);
      return sa != sb ? sa < sb : degrees(a) < degrees(b);
    });
    weakest_ = ranked.front();
    ranked.resize(std::min<std::size_t>(kEmphasised, ranked.size()));
    std::sort(ranked.begin(), ranked.end());  // colours in state order: they change only as the five do
    emphasised_ = ranked;
    for (int term = 0; term < termCount_; ++term)
      if (share(term) >= 1.0) ++atTarget_;
  }
  restyle();

  // In the title, where nothing drawn on the canvas can hide it.
  summary_ = buffer().size() > 0 ? tr("%1 of %2 at target, weakest %3 %4")
                                       .arg(atTarget_)
                                       .arg(termCount_)
                                       .arg(termName(weakest_), significantText(degrees(weakest_), 3))
                                 : QString();
  const QString title = summary_.isEmpty() ? tr("Observability degree") : tr("Observability degree: %1").arg(summary_);
  if (title != this->title().text()) {
    QwtText text(title);
    text.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);  // a narrow plot wraps it, never clips it
    setTitle(text);
  }
}

void ObservabilityPlot::restyle() {
  std::vector<EndLabel> labels;
  for (int term = 0; term < kTermCount; ++term) {
    const auto found = std::find(emphasised_.begin(), emphasised_.end(), term);
    const bool emphasised = found != emphasised_.end();
    const QPen pen = emphasised ? emphasisedPen(static_cast<int>(found - emphasised_.begin())) : fadedPen();
    curves_[term]->setPen(pen);
    curves_[term]->setZ(emphasised ? 20.0 : 10.0);  // the faded behind
    predicted_[term]->setPen(predictedPen(pen));
    const bool shown = emphasised && curves_[term]->isVisible();
    predicted_[term]->setVisible(shown && predicted_[term]->dataSize() > 0);
    QPointF end;
    if (shown && lastPoint(leadingCurve(term), end)) labels.push_back({end, termName(term), pen.color()});
  }
  endLabels_->setLabels(std::move(labels));

  QPointF weakestEnd;
  weakestMarker_->setVisible(weakest_ >= 0 && curves_[weakest_]->isVisible() &&
                             lastPoint(leadingCurve(weakest_), weakestEnd));
  weakestMarker_->setValue(weakestEnd);
}

}  // namespace imucal::widgets
