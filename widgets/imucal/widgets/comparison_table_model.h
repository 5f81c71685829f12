#pragma once
// The comparison of a system-level and a discrete calibration in the layout of the
// paper's Table 5 (DESIGN.md sections 8, 10): per term its display unit, the discrete
// and the system-level value, their difference, each with its 1-sigma, and the truth
// when it is known. Rows whose difference is beyond 3 sigma are set apart by a
// background, a dark foreground and a bold font, so that they stay visible in grey print.

#include <QAbstractTableModel>
#include <vector>

#include "imucal/discrete/comparison.h"

namespace imucal::widgets {

class ComparisonTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  /// The truth column is there only when a row has a truth.
  enum Column { TermColumn, UnitColumn, DiscreteColumn, DiscreteSigmaColumn, SystemColumn,
                SystemSigmaColumn, DifferenceColumn, DifferenceSigmaColumn, TruthColumn };
  /// The number behind a numeric cell, in the term's display unit (NaN when unknown).
  static constexpr int ValueRole = Qt::UserRole;

  explicit ComparisonTableModel(QObject* parent = nullptr);

  void setRows(std::vector<ComparisonRow> rows);
  void clear();
  bool hasTruth() const;

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  /// The SI value of a numeric cell; NaN when unknown.
  static double siValue(const ComparisonRow& row, int column);
  QVariant highlight(const ComparisonRow& row, int role) const;

  std::vector<ComparisonRow> rows_;
};

}  // namespace imucal::widgets
