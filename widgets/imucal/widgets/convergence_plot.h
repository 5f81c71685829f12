#pragma once
// What the convergence plots share (DESIGN.md section 10): a QwtPlot over a
// SnapshotBuffer, curves per term that the legend shows and hides, vertical markers at
// the rotations, replots coalesced to at most one per tick of a 10 Hz timer, zoom, pan
// and a readout under the cursor (plot_interaction.h), and vector output for the
// report; without data (a new session) the axes of no earlier run. ObservabilityPlot and
// EstimatePlot add the curves.

#include <map>
#include <vector>

#include <QPoint>
#include <QRectF>
#include <QString>
#include <QTimer>
#include <qwt_plot.h>

#include "imucal/widgets/snapshot_buffer.h"
#include "imucal/widgets/snapshot_series.h"

class QwtLegendLabel;
class QwtPlotItem;
class QwtPlotMarker;

namespace imucal::widgets {

class PlotInteraction;

class ConvergencePlot : public QwtPlot {
  Q_OBJECT

 public:
  /// `buffer` must outlive the plot; each append to it requests a replot.
  explicit ConvergencePlot(const SnapshotBuffer& buffer, QWidget* parent = nullptr);

  /// Vertical markers where the rotations start (s, the buffer's time), numbered 1, 2, ...
  /// Where the numbers would run together, only every 2nd, 5th, 10th, 20th, ... is
  /// shown, as many as the canvas width holds (worked out again at each replot, resize
  /// and vector output); the markers all stay.
  void setRotationTimes(const std::vector<double>& times);
  std::size_t rotationMarkerCount() const { return rotationMarkers_.size(); }
  /// The numbers shown now (1-based), in order.
  std::vector<int> numberedRotations() const;

  /// The terms this plot draws, in state order.
  std::vector<int> terms() const;
  /// Shows or hides everything drawn for a term; its legend entry follows. A click on
  /// the entry does the same.
  void setTermVisible(int term, bool visible);
  bool isTermVisible(int term) const;

  /// Schedules a replot at the next tick (100 ms); requests until then add nothing.
  void requestReplot();
  bool isReplotPending() const { return replotTimer_.isActive(); }

  /// Zooms to `rect` (time in s, value in the plot's units), as a drag on the canvas
  /// does; while zoomed the axes stay, however the data grows.
  void zoomTo(const QRectF& rect);
  /// Back to the whole run (a double-click, a right click): the axes follow the data.
  void resetZoom();
  bool isZoomed() const;
  /// What the readout under the cursor says at `position` (canvas pixels): time, value
  /// and the name of the nearest curve's term, if one is near.
  QString readoutAt(const QPoint& position) const;

  /// Paints the plot (title, axes, legend, curves) as vector graphics into `rect`.
  void renderTo(QPainter* painter, const QRectF& rect);

  /// Sets the point budget, the items that follow the data and the rotation numbers
  /// from the canvas width, then replots.
  void replot() override;

 protected:
  void resizeEvent(QResizeEvent* event) override;
  /// Paints the canvas with whole polylines, so that the dash patterns show.
  void drawCanvas(QPainter* painter) override;
  const SnapshotBuffer& buffer() const { return buffer_; }
  const PointBudget& pointBudget() const { return pointBudget_; }
  /// Registers what is drawn for `term` (attached already); the first item is the one
  /// with the legend entry.
  void addTermItems(int term, const std::vector<QwtPlotItem*>& items);
  /// Called when a term is shown or hidden, for items drawn only sometimes.
  virtual void termVisibilityChanged(int term, bool visible);
  /// Called before the axes are worked out for a replot or vector output, for items
  /// that follow the data.
  virtual void updateItems();
  /// The unit of the values in the readout ("°/h"); none by default.
  void setReadoutUnit(const QString& unit) { readoutUnit_ = unit; }
  /// The value axis without data (a new session): not the last run's.
  void setEmptyRange(double min, double max) { emptyMin_ = min, emptyMax_ = max; }

 private:
  void onLegendChecked(const QVariant& itemInfo, bool on);
  /// The legend entry of a term's first item; null without a legend.
  QwtLegendLabel* legendLabel(QwtPlotItem* item) const;
  /// Numbers the rotation markers that fit side by side on a canvas `canvasWidth` wide
  /// (in the plot's own pixels), at the x axis as it stands.
  void numberRotations(double canvasWidth);

  const SnapshotBuffer& buffer_;
  PointBudget pointBudget_;
  QTimer replotTimer_;
  std::map<int, std::vector<QwtPlotItem*>> termItems_;
  std::vector<QwtPlotMarker*> rotationMarkers_;
  PlotInteraction* interaction_;
  QString readoutUnit_;
  double emptyMin_ = -1.0, emptyMax_ = 1.0;
};

}  // namespace imucal::widgets
