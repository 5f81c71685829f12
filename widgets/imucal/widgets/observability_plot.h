#pragma once
// The observability degree sqrt(P0 / P) of the 21 terms against time on a log axis
// (paper eq. 3, Fig. 3), with the target line (spec plan.target_observability).
// Colour by group (term_groups.h), dash by position in the group.

#include <vector>

#include "imucal/widgets/convergence_plot.h"

class QwtPlotCurve;
class QwtPlotMarker;

namespace imucal::widgets {

class ObservabilityPlot : public ConvergencePlot {
  Q_OBJECT

 public:
  explicit ObservabilityPlot(const SnapshotBuffer& buffer, QWidget* parent = nullptr);

  /// The degree every term should reach (default 10).
  void setTarget(double degree);
  /// The model's terms (21, or 30 with g-sensitivity): the G curves show only with 30.
  void setTermCount(int count);
  double target() const;

  const QwtPlotCurve* curve(int term) const { return curves_[term]; }
  const QwtPlotMarker* targetMarker() const { return targetMarker_; }

 private:
  std::vector<QwtPlotCurve*> curves_;
  QwtPlotMarker* targetMarker_;
};

}  // namespace imucal::widgets
