#pragma once
// What the convergence plots share (DESIGN.md section 10): a QwtPlot over a
// SnapshotBuffer, curves per term that the legend shows and hides, vertical markers at
// the rotations, replots coalesced to at most one per tick of a 10 Hz timer, and
// vector output for the report. ObservabilityPlot and EstimatePlot add the curves.

#include <map>
#include <vector>

#include <QTimer>
#include <qwt_plot.h>

#include "imucal/widgets/snapshot_buffer.h"
#include "imucal/widgets/snapshot_series.h"

class QwtLegend;
class QwtPlotItem;
class QwtPlotMarker;

namespace imucal::widgets {

class ConvergencePlot : public QwtPlot {
  Q_OBJECT

 public:
  /// `buffer` must outlive the plot; each append to it requests a replot.
  explicit ConvergencePlot(const SnapshotBuffer& buffer, QWidget* parent = nullptr);

  /// Vertical markers where the rotations start (s, the buffer's time), numbered 1, 2, ...
  void setRotationTimes(const std::vector<double>& times);
  std::size_t rotationMarkerCount() const { return rotationMarkers_.size(); }

  /// The terms this plot draws, in state order.
  std::vector<int> terms() const;
  /// Shows or hides everything drawn for a term; its legend entry follows. A click on
  /// the entry does the same.
  void setTermVisible(int term, bool visible);
  bool isTermVisible(int term) const;

  /// Schedules a replot at the next tick (100 ms); requests until then add nothing.
  void requestReplot();
  bool isReplotPending() const { return replotTimer_.isActive(); }

  /// Paints the plot (title, axes, legend, curves) as vector graphics into `rect`.
  void renderTo(QPainter* painter, const QRectF& rect);

  /// Sets the point budget from the canvas width, then replots.
  void replot() override;

 protected:
  const SnapshotBuffer& buffer() const { return buffer_; }
  const PointBudget& pointBudget() const { return pointBudget_; }
  /// Registers what is drawn for `term` (attached already); the first item is the one
  /// with the legend entry.
  void addTermItems(int term, const std::vector<QwtPlotItem*>& items);
  /// Called when a term is shown or hidden, for items drawn only sometimes.
  virtual void termVisibilityChanged(int term, bool visible);

 private:
  void onLegendChecked(const QVariant& itemInfo, bool on);

  const SnapshotBuffer& buffer_;
  PointBudget pointBudget_;
  QTimer replotTimer_;
  QwtLegend* legend_;
  std::map<int, std::vector<QwtPlotItem*>> termItems_;
  std::vector<QwtPlotMarker*> rotationMarkers_;
};

}  // namespace imucal::widgets
