#pragma once
// The estimates of one group of terms (paper Figs. 5-8) in display units against time:
// each term's estimate, its +/- 1 sigma band, and the truth when known (simulation) as a
// thin dashed line. Colour and dash pattern by position in the group, the band's edges
// as the estimate, so that a grey print reads too.

#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/widgets/convergence_plot.h"
#include "imucal/widgets/term_groups.h"

class QwtPlotCurve;
class QwtPlotIntervalCurve;
class QwtPlotMarker;

namespace imucal::widgets {

class EstimatePlot : public ConvergencePlot {
  Q_OBJECT

 public:
  EstimatePlot(const SnapshotBuffer& buffer, TermGroup group, QWidget* parent = nullptr);

  TermGroup group() const { return group_; }

  /// The true terms (SI, state order), drawn for the terms of this group.
  void setTruth(const TermVector& truth);
  void clearTruth();
  bool hasTruth() const { return hasTruth_; }

  /// The items of the i-th term of the group.
  const QwtPlotCurve* estimateCurve(int i) const { return estimates_[i]; }
  const QwtPlotIntervalCurve* sigmaBand(int i) const { return bands_[i]; }
  const QwtPlotMarker* truthMarker(int i) const { return truths_[i]; }

 protected:
  void termVisibilityChanged(int term, bool visible) override;

 private:
  TermGroup group_;
  std::vector<int> terms_;
  std::vector<QwtPlotCurve*> estimates_;
  std::vector<QwtPlotIntervalCurve*> bands_;
  std::vector<QwtPlotMarker*> truths_;
  bool hasTruth_ = false;
};

}  // namespace imucal::widgets
