#include "workbench/plan_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QTableView>
#include <QVBoxLayout>

#include "imucal/widgets/display_text.h"
#include "imucal/widgets/plan_table_model.h"
#include "imucal/widgets/table_view.h"
#include "report/report_verdict.h"

namespace imucal::workbench {

namespace {
const QString kMethodKey = QStringLiteral("plan/method");
}

PlanPanel::PlanPanel(widgets::PlanTableModel& model, QWidget* parent)
    : QWidget(parent), method_(new QComboBox), summary_(new QLabel), table_(new QTableView) {
  method_->addItem(tr("beam search, k = 6, d = 2 (the best in about a second)"), int(Method::Beam));
  method_->addItem(tr("greedy (the paper's)"), int(Method::Greedy));
  method_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  method_->setMinimumContentsLength(16);
  method_->setToolTip(tr("Beam search keeps the 6 best partial plans, looks 2 turns ahead and never ends later "
                         "than greedy; greedy takes the best turn at each step, as the paper does"));
  connect(method_, QOverload<int>::of(&QComboBox::activated), this, &PlanPanel::methodChanged);
  summary_->setWordWrap(true);
  table_->setModel(&model);
  widgets::setUpReadOnlyTable(*table_);
  auto* form = new QFormLayout;
  form->addRow(tr("Method"), method_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  clear();
}

PlanPanel::Method PlanPanel::method() const { return Method(method_->currentData().toInt()); }

void PlanPanel::setMethod(Method method) { method_->setCurrentIndex(method_->findData(int(method))); }

PlanOptions PlanPanel::options() const { return method() == Method::Beam ? defaultPlanOptions() : PlanOptions{}; }

void PlanPanel::load(const QSettings& settings) {
  setMethod(settings.value(kMethodKey, int(Method::Beam)).toInt() == int(Method::Greedy) ? Method::Greedy
                                                                                          : Method::Beam);
}

void PlanPanel::save(QSettings& settings) const { settings.setValue(kMethodKey, int(method())); }

void PlanPanel::showPlan(const Plan& plan, const SensorSpec& spec, bool logPath) {
  const report::Verdict verdict = report::verdictOf(plan.finalObservability, PlanTarget(spec));
  const int turns = static_cast<int>(plan.steps.size());
  const QString turnsText = widgets::countText(turns, tr("%1 turn"), tr("%1 turns"));
  const QString predicted = tr("%1 of %2 terms at target").arg(verdict.atTarget.size()).arg(spec.termCount());
  summary_->setText(logPath ? tr("The log's own path (no plan): %1, %2 s from the filter's start; predicted by "
                                 "its analysis: %3.")
                                  .arg(turnsText, widgets::fixedText(plan.totalTime, 0), predicted)
                            : tr("%1, %2 s in all; predicted: %3.")
                                  .arg(turnsText, widgets::fixedText(plan.totalTime, 0), predicted));
}

void PlanPanel::clear() { summary_->setText(tr("No plan yet: Plan (Ctrl+P) makes one for the spec.")); }

QString PlanPanel::summary() const { return summary_->text(); }

}  // namespace imucal::workbench
