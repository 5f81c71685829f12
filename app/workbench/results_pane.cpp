#include "workbench/results_pane.h"

#include <QHeaderView>
#include <QTableView>
#include <QVBoxLayout>

#include "imucal/widgets/table_view.h"
#include "workbench/result_table_model.h"
#include "workbench/verdict_banner.h"

namespace imucal::workbench {

ResultsPane::ResultsPane(QWidget* parent)
    : QWidget(parent), model_(new ResultTableModel(this)), banner_(new VerdictBanner), table_(new QTableView) {
  table_->setModel(model_);
  widgets::setUpReadOnlyTable(*table_);
  table_->horizontalHeader()->setStretchLastSection(false);  // error / sigma next to the truth
  // Rows one line of text high, told apart by their shade rather than a grid: 30 of
  // them, the header and the banner fit 700 px at the default font.
  QHeaderView& rows = *table_->verticalHeader();
  const int rowHeight = table_->fontMetrics().height();
  rows.setMinimumSectionSize(rowHeight);
  rows.setDefaultSectionSize(rowHeight);
  rows.setSectionResizeMode(QHeaderView::Fixed);
  table_->setShowGrid(false);
  table_->setAlternatingRowColors(true);
  table_->setStyleSheet(QStringLiteral("QTableView::item { padding: 0px 3px; }"));  // numbers apart

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(banner_);
  layout->addWidget(table_, 1);
}

void ResultsPane::setPlan(const Plan& plan, const SensorSpec& spec) { model_->setPlan(plan, spec); }

void ResultsPane::showLive(const CalibrationSnapshot& snapshot, const std::optional<TermVector>& truth) {
  model_->setLive(snapshot, truth);
  banner_->showLive(*model_);
}

void ResultsPane::showResult(const UnitCalibration& calibration, const std::optional<TermVector>& truth,
                             bool partial) {
  model_->setResult(calibration.run.final, truth, calibration.check.inflation);
  banner_->showResult(*model_, calibration, partial);
}

QString ResultsPane::verdict() const { return banner_->text(); }

QString ResultsPane::verdictHeadline() const { return banner_->headline(); }

void ResultsPane::clear() {
  model_->clear();
  banner_->showEmpty();
}

}  // namespace imucal::workbench
