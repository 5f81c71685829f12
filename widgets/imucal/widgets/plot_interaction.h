#pragma once
// Zoom, pan and a readout under the cursor on a plot's canvas:
//   drag                 zoom into the rectangle (QwtPlotZoomer; the middle button steps back)
//   Shift + drag         pan (QwtPlotPanner)
//   Ctrl + wheel, +/-    zoom about the centre (QwtPlotMagnifier; a plain wheel scrolls
//                        the page the plot is on)
//   double-click, right click   back to the whole run
// While zoomed or panned the axes stay where the user put them, however the data grows;
// back at the whole run they follow the data again (autoscale).

#include <functional>

#include <QObject>
#include <QRectF>
#include <QString>

class QPoint;
class QwtPlot;

namespace imucal::widgets {

class ReadoutZoomer;

class PlotInteraction : public QObject {
  Q_OBJECT

 public:
  /// The readout gives the text for a canvas position (pixels).
  PlotInteraction(QwtPlot* plot, std::function<QString(const QPoint&)> readout);

  /// Zooms to `rect` (plot coordinates, x bottom and y left), as a drag does.
  void zoomTo(const QRectF& rect);
  /// Back to the whole run: the axes follow the data.
  void reset();
  /// Whether the axes stay where the user put them (zoomed, panned or magnified).
  bool isZoomed() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void followData();

  QwtPlot* plot_;
  ReadoutZoomer* zoomer_;
};

}  // namespace imucal::widgets
