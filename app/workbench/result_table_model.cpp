#include "workbench/result_table_model.h"

#include <QBrush>
#include <QColor>
#include <cmath>
#include <limits>

#include "imucal/io/terms_json.h"
#include "imucal/widgets/display_text.h"

namespace imucal::workbench {

namespace {

const QColor kShortfallColour(0xb0, 0x00, 0x00);  ///< the status of a term not at target
const QColor kPendingColour(0x70, 0x70, 0x70);    ///< the same while the filter runs

}  // namespace

ResultTableModel::ResultTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultTableModel::setPlan(const Plan& plan, const SensorSpec& spec) {
  beginResetModel();
  target_.emplace(spec);
  predicted_ = plan.finalSigma;
  endResetModel();
}

void ResultTableModel::setLive(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth) {
  show(snapshot, truth, true, 1.0);
}

void ResultTableModel::setResult(const CalibrationSnapshot& result, const std::optional<TermVector>& truth,
                                 double inflation) {
  show(result, truth, false, inflation);
}

void ResultTableModel::show(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth,
                            bool live, double inflation) {
  // Live updates of the same shape change the cells only: the view keeps its selection.
  const bool sameShape = snapshot_ && termCountOf(snapshot_->sigma) == termCountOf(snapshot.sigma) &&
                         truth_.has_value() == truth.has_value();
  if (!sameShape) beginResetModel();
  snapshot_ = snapshot;
  truth_ = truth;
  errorInSigmas_ = truth ? inSigmas(snapshot.estimate - *truth, snapshot.sigma) : TermVector::Zero();
  live_ = live;
  inflation_ = inflation;
  if (!sameShape)
    endResetModel();
  else
    emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

void ResultTableModel::clear() {
  beginResetModel();
  snapshot_.reset();
  truth_.reset();
  live_ = false;
  inflation_ = 1.0;
  endResetModel();
}

report::Verdict ResultTableModel::verdict() const {
  if (!snapshot_) return {};
  if (target_) return report::resultVerdict(snapshot_->observability, inflation_, *target_);
  report::Verdict none;  // no plan: nothing is required, every term is at its target
  for (int i = 0; i < rowCount(); ++i) none.atTarget.push_back(i);
  return none;
}

double ResultTableModel::targetShare(int term) const {
  const double required = target_ ? target_->degree()(term) : 0.0;
  if (!snapshot_ || !(required > 0.0)) return std::numeric_limits<double>::infinity();
  return degree(term) / required;
}

double ResultTableModel::degree(int term) const {
  return report::resultDegree(snapshot_->observability, inflation_)(term);
}

std::vector<int> ResultTableModel::beyondTruth() const {
  std::vector<int> terms;
  for (int i = 0; i < rowCount(); ++i)
    if (isBeyondTruth(i)) terms.push_back(i);
  return terms;
}

bool ResultTableModel::isBeyondTruth(int term) const { return std::abs(errorInSigmas_(term)) > kTruthSigmaLimit; }

report::TermStatus ResultTableModel::targetStatus(int term) const {
  return report::resultStatus(snapshot_->observability(term), inflation_, target_ ? target_->degree()(term) : 0.0);
}

int ResultTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !snapshot_ ? 0 : termCountOf(snapshot_->sigma);
}

int ResultTableModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return truth_ ? ColumnCount : TruthColumn;
}

QVariant ResultTableModel::data(const QModelIndex& index, int role) const {
  if (!snapshot_ || !index.isValid()) return {};
  const int term = index.row();
  if (role == Qt::TextAlignmentRole)
    return index.column() <= UnitColumn || index.column() == StatusColumn
               ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
               : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ForegroundRole && index.column() == StatusColumn) {
    const bool shortfall = isBeyondTruth(term) || targetStatus(term) != report::TermStatus::AtTarget;
    return shortfall ? QVariant(QBrush(live_ ? kPendingColour : kShortfallColour)) : QVariant();
  }
  if (role != Qt::DisplayRole) return {};
  const units::Unit& unit = termDisplayUnit(term);
  const auto shown = [&](double si) { return widgets::significantText(units::fromSi(si, unit), 4); };
  switch (index.column()) {
    case TermColumn: return io::termKey(term);
    case UnitColumn: return widgets::unitText(unit);
    case EstimateColumn: return shown(snapshot_->estimate(term));
    case SigmaColumn: return shown(snapshot_->sigma(term));
    case PredictedColumn: return predicted_(term) > 0.0 ? shown(predicted_(term)) : tr("n/a");
    case TargetColumn: {
      const double target = target_ ? target_->sigma()(term) : 0.0;
      return target > 0.0 ? shown(target) : tr("none");
    }
    case ObservabilityColumn: return widgets::significantText(degree(term), 3);
    case StatusColumn: {
      if (isBeyondTruth(term)) return tr("beyond 3σ of truth");
      const report::TermStatus status = targetStatus(term);
      // While the filter runs, a term the turns so far have not reached is yet to come.
      if (live_ && status == report::TermStatus::NotObservable) return tr("not yet observable");
      return report::termStatusText(status);
    }
    case TruthColumn: return truth_ ? shown((*truth_)(term)) : QVariant();
    case ErrorColumn: return truth_ ? widgets::fixedText(errorInSigmas_(term), 2) : QVariant();
    default: return {};
  }
}

QVariant ResultTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    if (section == PredictedColumn) return tr("The 1σ the plan predicts at its end");
    if (section == TargetColumn) return tr("The 1σ the spec's targets require");
    if (section == ObservabilityColumn)
      return tr("The observability degree √(P₀/P) reached; a result's over its σ inflation, as its 1σ is");
    return {};
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case TermColumn: return tr("Term");
    case UnitColumn: return tr("Unit");
    case EstimateColumn: return tr("Estimate");
    case SigmaColumn: return tr("1σ");
    case PredictedColumn: return tr("Predicted");
    case TargetColumn: return tr("Target");
    case ObservabilityColumn: return tr("Degree");
    case StatusColumn: return tr("Status");
    case TruthColumn: return tr("Truth");
    case ErrorColumn: return tr("Error / σ");
    default: return {};
  }
}

}  // namespace imucal::workbench
