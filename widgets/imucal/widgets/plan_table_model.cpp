#include "imucal/widgets/plan_table_model.h"

#include <cmath>
#include <limits>

#include "imucal/model/error_model.h"
#include "imucal/widgets/display_text.h"

namespace imucal::widgets {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PlanTableModel::PlanTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PlanTableModel::setPlan(const Plan& plan) {
  beginResetModel();
  plan_ = plan;
  endResetModel();
}

void PlanTableModel::setBaseline(const QString& name, const PathAnalysis& analysis) {
  beginResetModel();
  baseline_.emplace(name, analysis);
  endResetModel();
}

void PlanTableModel::clearBaseline() {
  beginResetModel();
  baseline_.reset();
  endResetModel();
}

void PlanTableModel::clear() {
  beginResetModel();
  plan_.reset();
  baseline_.reset();
  endResetModel();
}

int PlanTableModel::stepRows() const {
  return plan_ ? static_cast<int>(plan_->steps.size()) + 1 : 0;
}

int PlanTableModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid()) return 0;
  return stepRows() + (baseline_ ? 1 : 0);
}

int PlanTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

PlanTableModel::Row PlanTableModel::rowAt(int row) const {
  if (row >= stepRows()) {
    const auto& [name, analysis] = *baseline_;
    return {tr("Baseline"), name, QString(), kNone, analysis.totalTime, analysis.observability};
  }
  const std::size_t count = plan_->steps.size();
  if (static_cast<std::size_t>(row) == count) {
    const double still = plan_->sequence.finalStill;
    const QString down = count == 0 ? QString() : QString::fromStdString(plan_->steps.back().downAfter.name());
    return {tr("End"), tr("hold still"), down, plan_->totalTime - still, still,
            plan_->finalObservability};
  }
  const PlannedStep& step = plan_->steps[static_cast<std::size_t>(row)];
  static const units::Unit degree = *units::unitByKey("deg");
  const QString angle = QString::number(units::fromSi(step.turn.angle, degree), 'g', 6);
  // A step planned as the session ran (re-planning) says so.
  return {step.replanned ? tr("%1 (re-planned)").arg(row + 1) : QString::number(row + 1),
          tr("+%1° about %2").arg(angle, QString::fromStdString(step.turn.axis.name())),
          QString::fromStdString(step.downAfter.name()), step.start,
          step.turn.duration() + step.turn.dwell, step.observability};
}

QVariant PlanTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const Row row = rowAt(index.row());
  int weakest = 0;
  const double smallest = row.observability.head(plan_ ? plan_->termCount : kBaseTermCount).minCoeff(&weakest);
  const int column = index.column();

  if (role == ValueRole) {
    switch (column) {
      case StartColumn: return row.start;
      case DurationColumn: return row.duration;
      case DegreeColumn: return smallest;
      default: return {};
    }
  }
  if (role == Qt::TextAlignmentRole) {
    const bool number = column == StepColumn || column == StartColumn ||
                        column == DurationColumn || column == DegreeColumn;
    return static_cast<int>((number ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
  }
  if (role != Qt::DisplayRole) return {};
  const QLocale locale;
  switch (column) {
    case StepColumn: return row.step;
    case RotationColumn: return row.rotation;
    case StartColumn: return fixedText(row.start, 1, locale);
    case DurationColumn: return fixedText(row.duration, 1, locale);
    case DownColumn: return row.down;
    case DegreeColumn: return significantText(smallest, 3, locale);
    case WeakestTermColumn: return termName(weakest);
    default: return {};
  }
}

QVariant PlanTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return QAbstractTableModel::headerData(section, orientation, role);
  // Short headers, so that every column shows in a narrow panel; the tooltips say more.
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case StepColumn: return tr("The step");
      case RotationColumn: return tr("The turn: its angle and the body axis it turns about");
      case StartColumn: return tr("When the step starts (s from the start)");
      case DurationColumn: return tr("How long its turn and the still after it take (s)");
      case DownColumn: return tr("The face down after the turn");
      case DegreeColumn: return tr("The smallest predicted observability degree after the step");
      case WeakestTermColumn: return tr("The term with that smallest degree");
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case StepColumn: return tr("Step");
    case RotationColumn: return tr("Turn");
    case StartColumn: return tr("At (s)");
    case DurationColumn: return tr("Takes (s)");
    case DownColumn: return tr("Down");
    case DegreeColumn: return tr("Lowest");
    case WeakestTermColumn: return tr("Term");
    default: return {};
  }
}

}  // namespace imucal::widgets
