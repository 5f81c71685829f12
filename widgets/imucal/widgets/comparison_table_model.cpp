#include "imucal/widgets/comparison_table_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "imucal/model/error_model.h"
#include "imucal/widgets/display_text.h"

namespace imucal::widgets {

namespace {

constexpr int kSigmaDigits = 2;   // a 1-sigma to two significant digits
constexpr int kValueDigits = 4;   // a value without a sigma

// Beyond-3-sigma rows: a light orange behind dark red, bold; in grey print a mid grey
// behind near-black bold text.
const QColor kBeyondBackground(0xf4, 0xb6, 0x8a);
const QColor kBeyondForeground(0x80, 0x00, 0x00);

bool isSigma(int column) {
  return column == ComparisonTableModel::DiscreteSigmaColumn ||
         column == ComparisonTableModel::SystemSigmaColumn ||
         column == ComparisonTableModel::DifferenceSigmaColumn;
}

}  // namespace

ComparisonTableModel::ComparisonTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ComparisonTableModel::setRows(std::vector<ComparisonRow> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

void ComparisonTableModel::clear() { setRows({}); }

bool ComparisonTableModel::hasTruth() const {
  return std::any_of(rows_.begin(), rows_.end(),
                     [](const ComparisonRow& r) { return r.truth.has_value(); });
}

int ComparisonTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int ComparisonTableModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return hasTruth() ? TruthColumn + 1 : TruthColumn;
}

double ComparisonTableModel::siValue(const ComparisonRow& row, int column) {
  switch (column) {
    case DiscreteColumn: return row.discrete;
    case DiscreteSigmaColumn: return row.discreteSigma;
    case SystemColumn: return row.system;
    case SystemSigmaColumn: return row.systemSigma;
    case DifferenceColumn: return row.difference;
    case DifferenceSigmaColumn: return row.differenceSigma;
    case TruthColumn: return row.truth.value_or(std::numeric_limits<double>::quiet_NaN());
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

QVariant ComparisonTableModel::highlight(const ComparisonRow& row, int role) const {
  if (!row.beyondThreeSigma()) return {};
  switch (role) {
    case Qt::BackgroundRole: return QBrush(kBeyondBackground);
    case Qt::ForegroundRole: return QBrush(kBeyondForeground);
    case Qt::FontRole: {
      QFont bold;
      bold.setBold(true);
      return bold;
    }
    case Qt::ToolTipRole: return tr("The difference is larger than 3σ of the difference");
    default: return {};
  }
}

QVariant ComparisonTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const ComparisonRow& row = rows_[static_cast<std::size_t>(index.row())];
  const int column = index.column();
  const units::Unit& unit = termDisplayUnit(row.term);
  const bool numeric = column >= DiscreteColumn;

  switch (role) {
    case Qt::DisplayRole: break;
    case ValueRole: return numeric ? QVariant(units::fromSi(siValue(row, column), unit)) : QVariant();
    case Qt::TextAlignmentRole:
      return static_cast<int>((numeric ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
    default: return highlight(row, role);
  }

  if (column == TermColumn) return termName(row.term);
  if (column == UnitColumn) return unitText(unit);
  const double value = units::fromSi(siValue(row, column), unit);
  if (isSigma(column)) return significantText(value, kSigmaDigits);
  // A value to the decimals of its sigma (the truth to those of the system-level one),
  // where there is one.
  const int sigmaColumn = column == TruthColumn ? SystemSigmaColumn : column + 1;
  const double sigma = units::fromSi(siValue(row, sigmaColumn), unit);
  return fixedText(value, std::isfinite(sigma) ? decimalsFor(sigma, kSigmaDigits)
                                               : decimalsFor(value, kValueDigits));
}

QVariant ComparisonTableModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
  if (orientation != Qt::Horizontal) return QAbstractTableModel::headerData(section, orientation, role);
  if (role == Qt::ToolTipRole && section == DifferenceColumn) return tr("System-level minus discrete");
  if (role == Qt::ToolTipRole && isSigma(section)) return tr("1σ of the value on its left");
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case TermColumn: return tr("Term");
    case UnitColumn: return tr("Unit");
    case DiscreteColumn: return tr("Discrete");
    case SystemColumn: return tr("System-level");
    case DifferenceColumn: return tr("Difference");
    case TruthColumn: return tr("Truth");
    case DiscreteSigmaColumn:
    case SystemSigmaColumn:
    case DifferenceSigmaColumn: return tr("±1σ");
    default: return {};
  }
}

}  // namespace imucal::widgets
