#include "workbench/result_table_model.h"

#include <cmath>

#include "imucal/io/terms_json.h"
#include "imucal/widgets/display_text.h"

namespace imucal::workbench {

ResultTableModel::ResultTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultTableModel::setResult(const CalibrationSnapshot& result, const std::optional<TermVector>& truth) {
  beginResetModel();
  result_ = result;
  truth_ = truth;
  endResetModel();
}

void ResultTableModel::clear() {
  beginResetModel();
  result_.reset();
  truth_.reset();
  endResetModel();
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !result_ ? 0 : termCountOf(result_->sigma);
}

int ResultTableModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return truth_ ? ColumnCount : TruthColumn;
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
  if (!result_ || !index.isValid()) return {};
  const int term = index.row();
  if (role == Qt::TextAlignmentRole)
    return index.column() <= UnitColumn ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                        : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  const units::Unit& unit = termDisplayUnit(term);
  const auto shown = [&](double si) { return widgets::significantText(units::fromSi(si, unit), 4); };
  switch (index.column()) {
    case TermColumn: return io::termKey(term);
    case UnitColumn: return widgets::unitText(unit);
    case EstimateColumn: return shown(result_->estimate(term));
    case SigmaColumn: return shown(result_->sigma(term));
    case ObservabilityColumn: return widgets::significantText(result_->observability(term), 3);
    case TruthColumn: return truth_ ? shown((*truth_)(term)) : QVariant();
    case ErrorColumn:
      if (!truth_) return {};
      return widgets::fixedText((result_->estimate(term) - (*truth_)(term)) / result_->sigma(term), 2);
    default: return {};
  }
}

QVariant ResultTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case TermColumn: return tr("Term");
    case UnitColumn: return tr("Unit");
    case EstimateColumn: return tr("Estimate");
    case SigmaColumn: return tr("1σ");
    case ObservabilityColumn: return tr("Observability");
    case TruthColumn: return tr("Truth");
    case ErrorColumn: return tr("Error / σ");
    default: return {};
  }
}

}  // namespace imucal::workbench
