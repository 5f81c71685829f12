#pragma once
// The calibration result as a table: per term its display unit, the estimate, its
// 1-sigma and observability degree, and, when the truth is known (simulation), the
// truth and the error in sigmas.

#include <QAbstractTableModel>
#include <optional>

#include "imucal/filter/calibration_filter.h"

namespace imucal::workbench {

class ResultTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { TermColumn, UnitColumn, EstimateColumn, SigmaColumn, ObservabilityColumn, TruthColumn,
                ErrorColumn, ColumnCount };

  explicit ResultTableModel(QObject* parent = nullptr);

  void setResult(const CalibrationSnapshot& result, const std::optional<TermVector>& truth);
  void clear();

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::optional<CalibrationSnapshot> result_;
  std::optional<TermVector> truth_;
};

}  // namespace imucal::workbench
