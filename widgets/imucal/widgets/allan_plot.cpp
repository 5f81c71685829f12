#include "imucal/widgets/allan_plot.h"

#include <cmath>

#include <QPen>
#include <QVector>
#include <qwt_interval.h>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_engine.h>
#include <qwt_text.h>

#include "imucal/io/noise_json.h"
#include "imucal/widgets/plot_style.h"

namespace imucal::widgets {

namespace {

/// The Allan deviation of a figure's line at tau (SI): N / sqrt(tau), 0.664 B, K sqrt(tau / 3).
double lineValue(int figure, double value, double tau) {
  switch (figure) {
    case 0: return value / std::sqrt(tau);
    case 1: return kFlickerFloor * value;
    default: return value * std::sqrt(tau / 3.0);
  }
}

const NoiseFigure& figureOf(const ChannelNoise& c, int figure) {
  return figure == 0 ? c.white : figure == 1 ? c.instability : c.randomWalk;
}

}  // namespace

AllanPlot::AllanPlot(int sensor, QWidget* parent) : QwtPlot(parent), sensor_(sensor) {
  setTitle(QwtText(sensor == 0 ? tr("Gyro") : tr("Accelerometer")));
  setAxisTitle(QwtPlot::xBottom, QwtText(tr("Cluster time \u03C4 (s)")));
  setAxisTitle(QwtPlot::yLeft, QwtText(sensor == 0 ? tr("Allan deviation (deg/h)") : tr("Allan deviation (\u00B5g)")));
  setAxisScaleEngine(QwtPlot::xBottom, new QwtLogScaleEngine);
  setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
  setCanvasBackground(Qt::white);
  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::SolidLine);
  grid->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  for (int axis = 0; axis < 3; ++axis) {
    const QColor colour = seriesColour(axis);
    intervals_[axis] = new QwtPlotIntervalCurve;
    intervals_[axis]->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto* bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);  // a bar from lower to upper, no caps
    bar->setWidth(1);
    bar->setPen(QPen(colour.lighter(150), 1.0));
    intervals_[axis]->setSymbol(bar);
    intervals_[axis]->setPen(QPen(colour.lighter(150), 1.0));
    intervals_[axis]->setItemAttribute(QwtPlotItem::Legend, false);
    intervals_[axis]->attach(this);
    curves_[axis] = new QwtPlotCurve(QStringLiteral("xyz").mid(axis, 1));
    curves_[axis]->setPen(QPen(colour, 1.6));
    curves_[axis]->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curves_[axis]->attach(this);
    for (int figure = 0; figure < 3; ++figure) {
      lines_[axis][figure] = new QwtPlotCurve;
      lines_[axis][figure]->setItemAttribute(QwtPlotItem::Legend, false);
      lines_[axis][figure]->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      lines_[axis][figure]->attach(this);
    }
  }
}

void AllanPlot::setReport(const NoiseReport& report) {
  const io::NoiseDisplayUnits& u = io::noiseDisplayUnits(sensor_);
  for (int axis = 0; axis < 3; ++axis) {
    const ChannelNoise& c = report.channels[std::size_t(3 * sensor_ + axis)];
    QVector<QPointF> points;
    QVector<QwtIntervalSample> bars;
    for (const AllanPoint& p : c.curve.points) {
      if (!(p.adev > 0.0)) continue;  // nothing to draw on a log scale
      points.append(QPointF(p.tau, p.adev / u.adev));
      if (std::isfinite(p.upper) && p.lower > 0.0)
        bars.append(QwtIntervalSample(p.tau, p.lower / u.adev, p.upper / u.adev));
    }
    curves_[axis]->setSamples(points);
    intervals_[axis]->setSamples(bars);
    for (int figure = 0; figure < 3; ++figure) {
      const NoiseFigure& f = figureOf(c, figure);
      QVector<QPointF> line;
      if (f.status != NoiseFigure::Status::NotAvailable && f.value > 0.0 && !points.isEmpty()) {
        const double from = points.front().x(), to = points.back().x();
        for (const double tau : {from, std::sqrt(from * to), to})
          line.append(QPointF(tau, lineValue(figure, f.value, tau) / u.adev));
      }
      lines_[axis][figure]->setSamples(line);
      lines_[axis][figure]->setPen(QPen(seriesColour(axis), 1.0, f.measured() ? Qt::DashLine : Qt::DotLine));
    }
  }
  replot();
}

QPolygonF AllanPlot::curve(int axis) const {
  QPolygonF out;
  const QwtPlotCurve* c = curves_[std::size_t(axis)];
  for (std::size_t i = 0; i < c->dataSize(); ++i) out << c->sample(int(i));
  return out;
}

QPolygonF AllanPlot::line(int axis, int figure) const {
  QPolygonF out;
  const QwtPlotCurve* c = lines_[std::size_t(axis)][std::size_t(figure)];
  for (std::size_t i = 0; i < c->dataSize(); ++i) out << c->sample(int(i));
  return out;
}

bool AllanPlot::lineIsBound(int axis, int figure) const {
  return lines_[std::size_t(axis)][std::size_t(figure)]->pen().style() == Qt::DotLine;
}

}  // namespace imucal::widgets
