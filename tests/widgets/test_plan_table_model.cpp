// The plan table: a row per step, the final still and the baseline; the texts and
// numbers of known steps; the model checker while the plan is set and cleared.
#include <QAbstractItemModelTester>
#include <QtTest>

#include "imucal/model/units.h"
#include "imucal/widgets/plan_table_model.h"

using namespace imucal;
using imucal::widgets::PlanTableModel;

namespace {

/// Two turns at 3 deg/s between 60 s still periods; step 1 leaves Kgyz weakest at 2.5.
Plan handMadePlan() {
  Plan plan;
  PlannedStep first;
  first.turn = Turn{SignedAxis{1, 1}, 90.0 * units::kDeg, 3.0 * units::kDeg, 0.0};
  first.start = 60.0;
  first.downAfter = SignedAxis{0, -1};
  first.observability = TermVector::Constant(20.0);
  first.observability(13) = 2.5;
  PlannedStep second;
  second.turn = Turn{SignedAxis{0, -1}, 90.0 * units::kDeg, 3.0 * units::kDeg, 5.0};
  second.start = 90.0;
  second.downAfter = SignedAxis{2, 1};
  second.observability = TermVector::Constant(12.0);
  second.observability(20) = 11.0;
  plan.steps = {first, second};
  plan.sequence.initialStill = 60.0;
  plan.sequence.turns = {first.turn, second.turn};
  plan.sequence.finalStill = 60.0;
  plan.totalTime = plan.sequence.totalTime();
  plan.termination = "target";
  plan.finalObservability = TermVector::Constant(15.0);
  plan.finalObservability(3) = 10.25;
  return plan;
}

PathAnalysis baseline() {
  PathAnalysis analysis;
  analysis.totalTime = 1860.0;
  analysis.observability = TermVector::Constant(30.0);
  analysis.observability(14) = 8.7;
  return analysis;
}

QString text(const PlanTableModel& model, int row, int column) {
  return model.data(model.index(row, column)).toString();
}

double value(const PlanTableModel& model, int row, int column) {
  return model.data(model.index(row, column), PlanTableModel::ValueRole).toDouble();
}

}  // namespace

class TestPlanTableModel : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale::c()); }

  void aRowPerStepAndTheFinalStill() {
    PlanTableModel model;
    QCOMPARE(model.rowCount(), 0);
    model.setPlan(handMadePlan());
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), int(PlanTableModel::ColumnCount));
    model.setBaseline(QStringLiteral("classic-19-position"), baseline());
    QCOMPARE(model.rowCount(), 4);
    model.clearBaseline();
    QCOMPARE(model.rowCount(), 3);
    model.clear();
    QCOMPARE(model.rowCount(), 0);
    model.setPlan(Plan{});
    QCOMPARE(model.rowCount(), 1);  // the final still alone
  }

  void theTextsOfAStep() {
    PlanTableModel model;
    model.setPlan(handMadePlan());
    QCOMPARE(text(model, 0, PlanTableModel::StepColumn), QStringLiteral("1"));
    QCOMPARE(text(model, 0, PlanTableModel::RotationColumn), QStringLiteral("+90° about +y"));
    QCOMPARE(text(model, 0, PlanTableModel::StartColumn), QStringLiteral("60.0"));
    QCOMPARE(text(model, 0, PlanTableModel::DurationColumn), QStringLiteral("30.0"));
    QCOMPARE(text(model, 0, PlanTableModel::DownColumn), QStringLiteral("-x"));
    QCOMPARE(text(model, 0, PlanTableModel::DegreeColumn), QStringLiteral("2.50"));
    QCOMPARE(text(model, 0, PlanTableModel::WeakestTermColumn), QStringLiteral("Kgyz"));
    QCOMPARE(value(model, 0, PlanTableModel::DegreeColumn), 2.5);

    // The second step's duration holds its dwell.
    QCOMPARE(text(model, 1, PlanTableModel::RotationColumn), QStringLiteral("+90° about -x"));
    QCOMPARE(value(model, 1, PlanTableModel::DurationColumn), 35.0);
    QCOMPARE(text(model, 1, PlanTableModel::WeakestTermColumn), QStringLiteral("Kazz"));
  }

  void theFinalStillAndTheBaseline() {
    PlanTableModel model;
    model.setPlan(handMadePlan());
    model.setBaseline(QStringLiteral("classic-19-position"), baseline());
    QCOMPARE(text(model, 2, PlanTableModel::StepColumn), QStringLiteral("End"));
    QCOMPARE(text(model, 2, PlanTableModel::RotationColumn), QStringLiteral("hold still"));
    QCOMPARE(value(model, 2, PlanTableModel::StartColumn), 125.0);
    QCOMPARE(value(model, 2, PlanTableModel::DurationColumn), 60.0);
    QCOMPARE(text(model, 2, PlanTableModel::DownColumn), QStringLiteral("+z"));
    QCOMPARE(value(model, 2, PlanTableModel::DegreeColumn), 10.25);
    QCOMPARE(text(model, 2, PlanTableModel::WeakestTermColumn), QStringLiteral("Bax"));

    QCOMPARE(text(model, 3, PlanTableModel::StepColumn), QStringLiteral("Baseline"));
    QCOMPARE(text(model, 3, PlanTableModel::RotationColumn), QStringLiteral("classic-19-position"));
    QCOMPARE(text(model, 3, PlanTableModel::StartColumn), QString());
    QCOMPARE(text(model, 3, PlanTableModel::DurationColumn), QStringLiteral("1860.0"));
    QCOMPARE(value(model, 3, PlanTableModel::DegreeColumn), 8.7);
    QCOMPARE(text(model, 3, PlanTableModel::WeakestTermColumn), QStringLiteral("Kgzz"));
  }

  void passesTheModelChecker() {
    PlanTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    model.setPlan(handMadePlan());
    model.setBaseline(QStringLiteral("classic-19-position"), baseline());
    model.setPlan(Plan{});
    model.clearBaseline();
    model.clear();
    model.setPlan(handMadePlan());
    QCOMPARE(model.rowCount(), 3);
  }
};

QTEST_MAIN(TestPlanTableModel)
#include "test_plan_table_model.moc"
