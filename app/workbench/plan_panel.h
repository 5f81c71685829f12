#pragma once
// The Plan tab: how plans are made (beam search k = 6, d = 2 by default, the best plan
// found in about a second, or the paper's greedy search), a line with the plan's turns,
// total time and predicted verdict, and its steps (plan_table_model.h). A replayed log
// followed no plan: its path made shows here instead, with the analysis of that path.
// The method is kept between runs in QSettings.

#include <QWidget>

#include "imucal/plan/path_planner.h"

class QComboBox;
class QLabel;
class QSettings;
class QTableView;

namespace imucal::widgets {
class PlanTableModel;
}

namespace imucal::workbench {

class PlanPanel : public QWidget {
  Q_OBJECT

 public:
  enum class Method { Beam, Greedy };

  explicit PlanPanel(widgets::PlanTableModel& model, QWidget* parent = nullptr);

  /// The options of the method chosen (defaultPlanOptions() for beam).
  PlanOptions options() const;
  Method method() const;
  void setMethod(Method method);
  void load(const QSettings& settings);
  void save(QSettings& settings) const;

  /// The plan's line above the table; `logPath`: the plan is a log's path made.
  void showPlan(const Plan& plan, const SensorSpec& spec, bool logPath);
  void clear();
  QString summary() const;
  QTableView& table() const { return *table_; }

 signals:
  void methodChanged();

 private:
  QComboBox* method_;
  QLabel* summary_;
  QTableView* table_;
};

}  // namespace imucal::workbench
