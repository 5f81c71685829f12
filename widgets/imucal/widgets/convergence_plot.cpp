#include "imucal/widgets/convergence_plot.h"

#include <algorithm>
#include <cmath>

#include <QFontMetricsF>
#include <QPainter>
#include <QPaintDevice>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_painter.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>

#include "imucal/widgets/display_text.h"
#include "imucal/widgets/plot_interaction.h"
#include "imucal/widgets/plot_render.h"

namespace imucal::widgets {

namespace {

constexpr int kReplotIntervalMs = 100;  // 10 Hz
/// Points per curve in vector output: 800 across a 17 cm plot, about five per mm, keeps
/// a convergence curve's look and the report small (bench_report).
constexpr std::size_t kVectorPointBudget = 800;
/// Points per curve on screen at least, however narrow (or not yet laid out) the canvas.
constexpr double kMinimumScreenBudget = 1000.0;
/// The time axis without data (s).
constexpr double kEmptyTimeSpan = 60.0;
/// How near (canvas pixels) a curve must be for the readout to name its term.
constexpr double kNearCurvePixels = 24.0;

QwtText rotationLabel(int number) {
  QwtText label(QString::number(number));
  label.setColor(QColor(90, 90, 90));
  return label;
}

/// Turns Qwt's polyline splitting off while it lives. On raster devices Qwt draws a
/// curve in pieces of six points, each starting its dash pattern again: dashes would
/// look solid on screen and in pictures.
class WholePolylines {
 public:
  WholePolylines() : splitting_(QwtPainter::polylineSplitting()) { QwtPainter::setPolylineSplitting(false); }
  ~WholePolylines() { QwtPainter::setPolylineSplitting(splitting_); }
  WholePolylines(const WholePolylines&) = delete;
  WholePolylines& operator=(const WholePolylines&) = delete;

 private:
  bool splitting_;
};

/// The step after `step` in 1, 2, 5, 10, 20, 50, ...: the numbers a reader counts in.
int nextNumberStep(int step) {
  int decade = 1;
  while (decade * 10 <= step) decade *= 10;
  return step == 2 * decade ? 5 * decade : 2 * step;
}

}  // namespace

ConvergencePlot::ConvergencePlot(const SnapshotBuffer& buffer, QWidget* parent)
    : QwtPlot(parent),
      buffer_(buffer),
      interaction_(new PlotInteraction(this, [this](const QPoint& position) { return readoutAt(position); })) {
  setAutoReplot(false);
  setCanvasBackground(Qt::white);
  replotTimer_.setSingleShot(true);
  replotTimer_.setInterval(kReplotIntervalMs);
  connect(&replotTimer_, &QTimer::timeout, this, &ConvergencePlot::replot);
  connect(&buffer_, &SnapshotBuffer::appended, this, &ConvergencePlot::requestReplot);

  auto* legend = new QwtLegend;
  legend->setDefaultItemMode(QwtLegendData::Checkable);
  insertLegend(legend, QwtPlot::BottomLegend);
  connect(legend, &QwtLegend::checked, this,
          [this](const QVariant& itemInfo, bool on, int) { onLegendChecked(itemInfo, on); });
  setAxisTitle(QwtPlot::xBottom, QwtText(tr("Time (s)")));
  canvas()->setToolTip(
      tr("Drag to zoom in, Shift+drag to pan, Ctrl+wheel to zoom; double-click or right click for the whole run"));
}

void ConvergencePlot::setRotationTimes(const std::vector<double>& times) {
  for (QwtPlotMarker* marker : rotationMarkers_) delete marker;
  rotationMarkers_.clear();
  for (std::size_t i = 0; i < times.size(); ++i) {
    auto* marker = new QwtPlotMarker;
    marker->setLineStyle(QwtPlotMarker::VLine);
    marker->setLinePen(QColor(120, 120, 120), 1.0, Qt::DotLine);
    marker->setXValue(times[i]);
    marker->setLabel(rotationLabel(static_cast<int>(i) + 1));
    marker->setLabelAlignment(Qt::AlignTop | Qt::AlignRight);
    marker->setZ(-1.0);  // behind the curves
    marker->attach(this);
    rotationMarkers_.push_back(marker);
  }
  requestReplot();
}

std::vector<int> ConvergencePlot::numberedRotations() const {
  std::vector<int> numbers;
  for (std::size_t i = 0; i < rotationMarkers_.size(); ++i)
    if (!rotationMarkers_[i]->label().isEmpty()) numbers.push_back(static_cast<int>(i) + 1);
  return numbers;
}

void ConvergencePlot::numberRotations(double canvasWidth) {
  const std::size_t count = rotationMarkers_.size();
  if (count == 0) return;
  const QwtScaleDiv& axis = axisScaleDiv(QwtPlot::xBottom);
  const double span = axis.upperBound() - axis.lowerBound();
  std::vector<double> x;  // canvas pixels
  for (const QwtPlotMarker* marker : rotationMarkers_)
    x.push_back(span > 0.0 ? (marker->xValue() - axis.lowerBound()) / span * canvasWidth : 0.0);
  // A number starts `spacing` right of its line; the next one must start clear of it.
  const QFontMetricsF metrics(rotationLabel(1).font());
  const double clearance = 2.0 * rotationMarkers_.front()->spacing() + metrics.horizontalAdvance(QLatin1Char('0'));
  const auto fits = [&](int step) {
    std::size_t previous = count;  // none yet
    for (std::size_t i = static_cast<std::size_t>(step) - 1; i < count; i += static_cast<std::size_t>(step)) {
      if (previous < count &&
          x[i] - x[previous] < metrics.horizontalAdvance(QString::number(previous + 1)) + clearance)
        return false;
      previous = i;
    }
    return true;
  };
  int step = 1;
  while (!fits(step)) step = nextNumberStep(step);  // ends: a step beyond the count shows none
  for (std::size_t i = 0; i < count; ++i) {
    const int number = static_cast<int>(i) + 1;
    rotationMarkers_[i]->setLabel(number % step == 0 ? rotationLabel(number) : QwtText());
  }
}

std::vector<int> ConvergencePlot::terms() const {
  std::vector<int> result;
  for (const auto& entry : termItems_) result.push_back(entry.first);
  return result;
}

void ConvergencePlot::setTermVisible(int term, bool visible) {
  const auto found = termItems_.find(term);
  if (found == termItems_.end()) return;
  for (QwtPlotItem* item : found->second) item->setVisible(visible);
  if (QwtLegendLabel* label = legendLabel(found->second.front())) label->setChecked(visible);
  termVisibilityChanged(term, visible);
  requestReplot();
}

void ConvergencePlot::termVisibilityChanged(int, bool) {}

void ConvergencePlot::updateItems() {}

bool ConvergencePlot::isTermVisible(int term) const {
  const auto found = termItems_.find(term);
  return found != termItems_.end() && found->second.front()->isVisible();
}

void ConvergencePlot::requestReplot() {
  if (!replotTimer_.isActive()) replotTimer_.start();
}

void ConvergencePlot::zoomTo(const QRectF& rect) { interaction_->zoomTo(rect); }

void ConvergencePlot::resetZoom() { interaction_->reset(); }

bool ConvergencePlot::isZoomed() const { return interaction_->isZoomed(); }

QString ConvergencePlot::readoutAt(const QPoint& position) const {
  const double time = invTransform(QwtPlot::xBottom, position.x());
  QString value = significantText(invTransform(QwtPlot::yLeft, position.y()), 3);
  if (!readoutUnit_.isEmpty()) value = tr("%1 %2").arg(value, readoutUnit_);
  const QString text = tr("%1 s, %2").arg(fixedText(time, 1), value);
  int nearest = -1;
  double nearestDistance = kNearCurvePixels;
  for (const auto& entry : termItems_)
    for (const QwtPlotItem* item : entry.second) {
      const auto* curve = dynamic_cast<const QwtPlotCurve*>(item);
      double distance = 0.0;
      if (curve && curve->isVisible() && curve->closestPoint(position, &distance) >= 0 && distance < nearestDistance) {
        nearest = entry.first;
        nearestDistance = distance;
      }
    }
  return nearest < 0 ? text : tr("%1: %2").arg(termName(nearest), text);
}

void ConvergencePlot::replot() {
  replotTimer_.stop();  // a direct replot serves a pending request too
  // A new session (the buffer emptied): the last one's zoom means nothing any more.
  if (buffer_.size() == 0 && isZoomed()) {
    resetZoom();  // replots
    return;
  }
  if (buffer_.size() == 0) {
    // Autoscaling keeps the last scale where nothing has data: start from a plain one.
    setAxisScale(QwtPlot::xBottom, 0.0, kEmptyTimeSpan);
    setAxisScale(QwtPlot::yLeft, emptyMin_, emptyMax_);
    setAxisAutoScale(QwtPlot::xBottom, true);
    setAxisAutoScale(QwtPlot::yLeft, true);
  }
  // Two points per device pixel of the canvas keep a thinned curve's look.
  const double pixels = canvas()->width() * canvas()->devicePixelRatioF();
  pointBudget_.points = static_cast<std::size_t>(std::lround(std::max(2.0 * pixels, kMinimumScreenBudget)));
  updateItems();
  updateAxes();  // the rotation numbers need the x axis as the new data makes it
  numberRotations(canvas()->contentsRect().width());
  QwtPlot::replot();
}

void ConvergencePlot::resizeEvent(QResizeEvent* event) {
  QwtPlot::resizeEvent(event);
  numberRotations(canvas()->contentsRect().width());
}

void ConvergencePlot::drawCanvas(QPainter* painter) {
  const WholePolylines whole;
  QwtPlot::drawCanvas(painter);
}

void ConvergencePlot::renderTo(QPainter* painter, const QRectF& rect) {
  const std::size_t screenBudget = pointBudget_.points;
  pointBudget_.points = kVectorPointBudget;
  updateItems();  // the data may have grown since the last replot
  updateAxes();
  // The renderer lays the plot out in the plot's own pixels, scaled to the device, with
  // the axes as wide as on screen: the canvas is what they leave of the rect.
  updateLayout();  // a plot never shown (the report's) has no layout yet
  const double toPlotPixels = static_cast<double>(logicalDpiX()) / painter->device()->logicalDpiX();
  numberRotations(rect.width() * toPlotPixels - (width() - canvas()->contentsRect().width()));
  {
    const WholePolylines whole;  // into a picture too (the screenshots)
    renderPlot(*this, painter, rect);
  }
  pointBudget_.points = screenBudget;
  numberRotations(canvas()->contentsRect().width());
}

void ConvergencePlot::addTermItems(int term, const std::vector<QwtPlotItem*>& items) {
  termItems_[term] = items;
  if (QwtLegendLabel* label = legendLabel(items.front())) label->setChecked(true);
}

QwtLegendLabel* ConvergencePlot::legendLabel(QwtPlotItem* item) const {
  const auto* legend = qobject_cast<const QwtLegend*>(this->legend());
  return legend ? qobject_cast<QwtLegendLabel*>(legend->legendWidget(itemToInfo(item))) : nullptr;
}

void ConvergencePlot::onLegendChecked(const QVariant& itemInfo, bool on) {
  const QwtPlotItem* item = infoToItem(itemInfo);
  for (const auto& entry : termItems_)
    if (entry.second.front() == item) setTermVisible(entry.first, on);
}

}  // namespace imucal::widgets
