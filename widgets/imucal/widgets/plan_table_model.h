#pragma once
// The plan as a table (DESIGN.md section 10): a row per step with its rotation, start
// time, duration, the face down after it and the smallest predicted observability
// degree with its term; then the final still; then, if one is given, a baseline path's
// result for comparison (e.g. the classic 19-position path).

#include <QAbstractTableModel>
#include <QString>
#include <optional>

#include "imucal/filter/covariance_analysis.h"
#include "imucal/plan/path_planner.h"

namespace imucal::widgets {

class PlanTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { StepColumn, RotationColumn, StartColumn, DurationColumn, DownColumn,
                DegreeColumn, WeakestTermColumn, ColumnCount };
  /// The number behind a numeric cell (s, degree) as a double.
  static constexpr int ValueRole = Qt::UserRole;

  explicit PlanTableModel(QObject* parent = nullptr);

  void setPlan(const Plan& plan);
  /// A path to compare with, shown as one more row: its name, total time and smallest
  /// degree at its end.
  void setBaseline(const QString& name, const PathAnalysis& analysis);
  void clearBaseline();
  void clear();  ///< no plan, no baseline

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  /// What one row says; texts empty and numbers NaN where a column does not apply.
  struct Row {
    QString step, rotation, down;
    double start, duration;
    TermVector observability;
  };
  Row rowAt(int row) const;
  int stepRows() const;  ///< steps and the final still; 0 without a plan

  std::optional<Plan> plan_;
  std::optional<std::pair<QString, PathAnalysis>> baseline_;
};

}  // namespace imucal::widgets
