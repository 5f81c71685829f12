#pragma once
// The calibration as a table, live while the filter runs and final at the end: per term
// its display unit, the estimate, its 1-sigma, the plan's predicted 1-sigma, the target
// 1-sigma (plan_target.h: from either kind of target; "none" where nothing is required), the
// observability degree and the status against the spec's target (report_verdict.h: a
// final result's degree and status count its sigma inflation; while the filter runs, a
// term not yet reached is "not yet observable", not a failure),
// and, when the truth is known (simulation), the truth and the error in sigmas. A term
// whose error exceeds kTruthSigmaLimit sigmas reads "beyond 3σ of truth" instead.

#include <QAbstractTableModel>
#include <optional>

#include "imucal/filter/calibration_filter.h"
#include "imucal/plan/path_planner.h"
#include "report/report_verdict.h"

namespace imucal::workbench {

/// An error beyond this many sigmas of the truth says the sigma is not honest.
inline constexpr double kTruthSigmaLimit = 3.0;

class ResultTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { TermColumn, UnitColumn, EstimateColumn, SigmaColumn, PredictedColumn, TargetColumn, ObservabilityColumn,
                StatusColumn, TruthColumn, ErrorColumn, ColumnCount };

  explicit ResultTableModel(QObject* parent = nullptr);

  /// The plan made for `spec`: its predicted sigmas and the spec's target. Kept until
  /// the next plan; without one nothing is predicted and no term has a target.
  void setPlan(const Plan& plan, const SensorSpec& spec);
  /// The filter's estimates now, while it runs.
  void setLive(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth);
  /// The final result, its sigmas inflated by `inflation` (model_check.h; 1: the model
  /// fits), which the degree and the status count (report_verdict.h, resultStatus).
  void setResult(const CalibrationSnapshot& result, const std::optional<TermVector>& truth, double inflation = 1.0);
  /// No estimates (the plan stays).
  void clear();
  /// What is shown is the live filter's (setLive), not the final result.
  bool isLive() const { return live_; }
  /// The report's verdict on the estimates shown (empty without estimates).
  report::Verdict verdict() const;
  /// Term i's share of its target degree, o / required; infinite without a target.
  double targetShare(int term) const;
  /// The terms further than kTruthSigmaLimit sigmas from the truth (none without truth).
  std::vector<int> beyondTruth() const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  void show(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth, bool live, double inflation);
  /// The degree term i stands at: the filter's over the inflation.
  double degree(int term) const;
  bool isBeyondTruth(int term) const;
  /// Term i against its target (nothing required without a plan).
  report::TermStatus targetStatus(int term) const;

  std::optional<PlanTarget> target_;
  TermVector predicted_ = TermVector::Zero();  ///< the plan's final sigma (SI), 0: none
  std::optional<CalibrationSnapshot> snapshot_;
  std::optional<TermVector> truth_;
  TermVector errorInSigmas_ = TermVector::Zero();
  bool live_ = false;
  double inflation_ = 1.0;
};

}  // namespace imucal::workbench
