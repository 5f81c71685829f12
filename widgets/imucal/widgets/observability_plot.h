#pragma once
// The observability degree sqrt(P0 / P) of the 21 terms against time on a log axis
// (paper eq. 3, Fig. 3), with the target line (spec plan.target_observability). The
// five weakest terms (lowest degree now) in colour and named at their curve's end, the
// rest faded; the weakest ringed; "n of 21 at target" and the weakest term in the
// title; a plan's predicted degree dashed beside the achieved one. No legend: the
// end labels and the readout under the cursor name the curves.

#include <optional>
#include <vector>

#include <QString>

#include "imucal/model/error_model.h"
#include "imucal/widgets/convergence_plot.h"

class QwtPlotCurve;
class QwtPlotMarker;

namespace imucal::widgets {

class EndLabels;

class ObservabilityPlot : public ConvergencePlot {
  Q_OBJECT

 public:
  /// How many of the weakest terms are drawn in colour.
  static constexpr int kEmphasised = 5;

  explicit ObservabilityPlot(const SnapshotBuffer& buffer, QWidget* parent = nullptr);

  /// The degree every term should reach (default 10): the line drawn.
  void setTarget(double degree);
  /// Each term's own required degree (plan_target.h; 0: nothing required), which a
  /// target in sigma makes differ between terms: what "at target" counts. Until set,
  /// every term's is the line's.
  void setTermTargets(const TermVector& degrees);
  /// The model's terms (21, or 30 with g-sensitivity): the G curves show only with 30.
  void setTermCount(int count);
  double target() const;

  /// The planner's predicted degree over the path: degrees[i] at times[i] (s, the
  /// buffer's time), as many of each. Before the run's first snapshot the weakest terms
  /// are those of the prediction's end.
  void setPrediction(const std::vector<double>& times, const std::vector<TermVector>& degrees);
  void clearPrediction();

  /// As of the last replot or vector output: the emphasised terms (state order), the
  /// weakest (-1 without data), how many reach the target, and what the title says of
  /// them ("19 of 21 at target, weakest Kgzy 4.21"; empty without snapshots).
  const std::vector<int>& emphasisedTerms() const { return emphasised_; }
  int weakestTerm() const { return weakest_; }
  int termsAtTarget() const { return atTarget_; }
  const QString& summaryText() const { return summary_; }

  const QwtPlotCurve* curve(int term) const { return curves_[term]; }
  const QwtPlotCurve* predictedCurve(int term) const { return predicted_[term]; }
  const QwtPlotMarker* targetMarker() const { return targetMarker_; }
  const QwtPlotMarker* weakestMarker() const { return weakestMarker_; }
  const EndLabels* endLabels() const { return endLabels_; }

 protected:
  void updateItems() override;

 private:
  /// The curve whose end counts: the run's, or before its first snapshot the prediction's.
  const QwtPlotCurve* leadingCurve(int term) const;
  /// Each term's degree at the end of the leading curves; false when they are empty.
  bool latestDegrees(TermVector& degrees) const;
  /// The pens, the predicted curves shown, the end labels and the ring for emphasised_
  /// and weakest_.
  void restyle();

  std::vector<QwtPlotCurve*> curves_;
  std::vector<QwtPlotCurve*> predicted_;
  QwtPlotMarker* targetMarker_;
  QwtPlotMarker* weakestMarker_;
  EndLabels* endLabels_;
  int termCount_ = kBaseTermCount;
  std::optional<TermVector> termTargets_;
  std::vector<int> emphasised_;
  int weakest_ = -1;
  int atTarget_ = 0;
  QString summary_;
};

}  // namespace imucal::widgets
