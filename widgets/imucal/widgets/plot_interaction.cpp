#include "imucal/widgets/plot_interaction.h"

#include <utility>

#include <QEvent>
#include <QMouseEvent>
#include <QPen>
#include <qwt_plot.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>
#include <qwt_text.h>

namespace imucal::widgets {

/// A zoomer whose tracker shows the plot's readout.
class ReadoutZoomer : public QwtPlotZoomer {
 public:
  ReadoutZoomer(QWidget* canvas, std::function<QString(const QPoint&)> readout)
      : QwtPlotZoomer(canvas, false), readout_(std::move(readout)) {}

  /// Zooming in from the whole run: the axes as they are now are the base to return
  /// to (the data grew since the last zoom, and a plot has no axes at all before its
  /// first replot, which keeps a zoomer from starting).
  void takeBase() {
    if (zoomRectIndex() == 0) setZoomBase(false);
  }

 protected:
  void begin() override {
    takeBase();
    QwtPlotZoomer::begin();
  }

  QwtText trackerText(const QPoint& position) const override {
    QwtText text(readout_(position));
    text.setBackgroundBrush(QColor(255, 255, 255, 220));
    return text;
  }

 private:
  std::function<QString(const QPoint&)> readout_;
};

PlotInteraction::PlotInteraction(QwtPlot* plot, std::function<QString(const QPoint&)> readout)
    : QObject(plot), plot_(plot), zoomer_(new ReadoutZoomer(plot->canvas(), std::move(readout))) {
  zoomer_->setTrackerMode(QwtPicker::AlwaysOn);
  zoomer_->setTrackerPen(QColor(40, 40, 40));
  zoomer_->setRubberBandPen(QPen(QColor(0, 114, 178), 1.0, Qt::DashLine));
  zoomer_->setMousePattern(QwtEventPattern::MouseSelect2, Qt::NoButton);  // the right click is reset()'s
  // Back at the bottom of the zoom stack (the middle button, the Home key): the whole run.
  connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this]() {
    if (zoomer_->zoomRectIndex() == 0) followData();
  });

  auto* panner = new QwtPlotPanner(plot->canvas());
  panner->setMouseButton(Qt::LeftButton, Qt::ShiftModifier);

  auto* magnifier = new QwtPlotMagnifier(plot->canvas());
  magnifier->setMouseButton(Qt::NoButton);  // its default, the right button, resets here
  magnifier->setWheelModifiers(Qt::ControlModifier);

  plot->canvas()->installEventFilter(this);  // after the zoomer's: this one sees events first
}

void PlotInteraction::zoomTo(const QRectF& rect) {
  zoomer_->takeBase();
  zoomer_->zoom(rect);
}

void PlotInteraction::reset() {
  if (zoomer_->zoomRectIndex() > 0)
    zoomer_->zoom(0);  // emits zoomed(): followData()
  else
    followData();  // panned or magnified only
}

bool PlotInteraction::isZoomed() const {
  return !plot_->axisAutoScale(QwtPlot::xBottom) || !plot_->axisAutoScale(QwtPlot::yLeft);
}

void PlotInteraction::followData() {
  plot_->setAxisAutoScale(QwtPlot::xBottom, true);
  plot_->setAxisAutoScale(QwtPlot::yLeft, true);
  plot_->replot();
}

bool PlotInteraction::eventFilter(QObject* watched, QEvent* event) {
  const bool reset = event->type() == QEvent::MouseButtonDblClick ||
                     (event->type() == QEvent::MouseButtonRelease &&
                      static_cast<QMouseEvent*>(event)->button() == Qt::RightButton);
  if (reset) this->reset();
  return QObject::eventFilter(watched, event);
}

}  // namespace imucal::widgets
