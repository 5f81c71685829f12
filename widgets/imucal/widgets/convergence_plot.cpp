#include "imucal/widgets/convergence_plot.h"

#include <algorithm>
#include <cmath>

#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

namespace imucal::widgets {

namespace {

constexpr int kReplotIntervalMs = 100;  // 10 Hz
/// Points per curve in vector output: 2000 across a printed page is finer than print.
constexpr std::size_t kVectorPointBudget = 2000;
/// Points per curve on screen at least, however narrow (or not yet laid out) the canvas.
constexpr double kMinimumScreenBudget = 1000.0;

}  // namespace

ConvergencePlot::ConvergencePlot(const SnapshotBuffer& buffer, QWidget* parent)
    : QwtPlot(parent), buffer_(buffer), legend_(new QwtLegend) {
  setAutoReplot(false);
  setCanvasBackground(Qt::white);
  replotTimer_.setSingleShot(true);
  replotTimer_.setInterval(kReplotIntervalMs);
  connect(&replotTimer_, &QTimer::timeout, this, &ConvergencePlot::replot);
  connect(&buffer_, &SnapshotBuffer::appended, this, &ConvergencePlot::requestReplot);

  legend_->setDefaultItemMode(QwtLegendData::Checkable);
  insertLegend(legend_, QwtPlot::BottomLegend);
  connect(legend_, &QwtLegend::checked, this,
          [this](const QVariant& itemInfo, bool on, int) { onLegendChecked(itemInfo, on); });
  setAxisTitle(QwtPlot::xBottom, QwtText(tr("Time (s)")));
}

void ConvergencePlot::setRotationTimes(const std::vector<double>& times) {
  for (QwtPlotMarker* marker : rotationMarkers_) delete marker;
  rotationMarkers_.clear();
  for (std::size_t i = 0; i < times.size(); ++i) {
    auto* marker = new QwtPlotMarker;
    marker->setLineStyle(QwtPlotMarker::VLine);
    marker->setLinePen(QColor(120, 120, 120), 1.0, Qt::DotLine);
    marker->setXValue(times[i]);
    QwtText label(QString::number(i + 1));
    label.setColor(QColor(90, 90, 90));
    marker->setLabel(label);
    marker->setLabelAlignment(Qt::AlignTop | Qt::AlignRight);
    marker->setZ(-1.0);  // behind the curves
    marker->attach(this);
    rotationMarkers_.push_back(marker);
  }
  requestReplot();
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
  if (auto* label = qobject_cast<QwtLegendLabel*>(legend_->legendWidget(itemToInfo(found->second.front()))))
    label->setChecked(visible);
  termVisibilityChanged(term, visible);
  requestReplot();
}

void ConvergencePlot::termVisibilityChanged(int, bool) {}

bool ConvergencePlot::isTermVisible(int term) const {
  const auto found = termItems_.find(term);
  return found != termItems_.end() && found->second.front()->isVisible();
}

void ConvergencePlot::requestReplot() {
  if (!replotTimer_.isActive()) replotTimer_.start();
}

void ConvergencePlot::replot() {
  replotTimer_.stop();  // a direct replot serves a pending request too
  // Two points per device pixel of the canvas keep a thinned curve's look.
  const double pixels = canvas()->width() * canvas()->devicePixelRatioF();
  pointBudget_.points = static_cast<std::size_t>(std::lround(std::max(2.0 * pixels, kMinimumScreenBudget)));
  QwtPlot::replot();
}

void ConvergencePlot::renderTo(QPainter* painter, const QRectF& rect) {
  const std::size_t screenBudget = pointBudget_.points;
  pointBudget_.points = kVectorPointBudget;
  updateAxes();  // the data may have grown since the last replot
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground);
  renderer.render(this, painter, rect);
  pointBudget_.points = screenBudget;
}

void ConvergencePlot::addTermItems(int term, const std::vector<QwtPlotItem*>& items) {
  termItems_[term] = items;
  if (auto* label = qobject_cast<QwtLegendLabel*>(legend_->legendWidget(itemToInfo(items.front()))))
    label->setChecked(true);
}

void ConvergencePlot::onLegendChecked(const QVariant& itemInfo, bool on) {
  const QwtPlotItem* item = infoToItem(itemInfo);
  for (const auto& entry : termItems_)
    if (entry.second.front() == item) setTermVisible(entry.first, on);
}

}  // namespace imucal::widgets
