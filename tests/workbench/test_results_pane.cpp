// The results pane: the status and predicted columns of the table, live updates, the
// verdict banner of a run, a calibrated and a failed result, and a table that shows
// every row and column in a 900 x 700 pane.
#include <QAbstractItemModelTester>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>
#include <QtTest>

#include "imucal/model/units.h"
#include "workbench/result_table_model.h"
#include "workbench/results_pane.h"
#include "workbench/verdict_banner.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

constexpr int kKgxy = 9;
constexpr int kKazz = 20;
constexpr double kAtTarget = 30.0;  ///< degree of the terms that reach the default target of 10

SensorSpec specOf(bool gSensitivity) {
  SensorSpec spec = SensorSpec::defaults();
  if (gSensitivity) spec.gyro.gSensitivity = 0.01 * units::kDegPerSecond / units::kG;
  return spec;
}

/// A plan whose predicted sigma of term i is (i + 1) tenths of the prior.
Plan planFor(const SensorSpec& spec) {
  Plan plan;
  plan.termCount = spec.termCount();
  for (int i = 0; i < spec.termCount(); ++i) plan.finalSigma(i) = 0.1 * (i + 1) * spec.termPriorSigma()(i);
  return plan;
}

/// Every term at `degree` (sigma = prior / degree), half a sigma from a truth of 0.
CalibrationSnapshot snapshotAt(const SensorSpec& spec, double degree) {
  CalibrationSnapshot s;
  s.t = 100.0;
  for (int i = 0; i < spec.termCount(); ++i) {
    s.observability(i) = degree;
    s.sigma(i) = spec.termPriorSigma()(i) / degree;
    s.estimate(i) = 0.5 * s.sigma(i);
  }
  return s;
}

/// Sets term i's degree, with its sigma.
void setDegree(CalibrationSnapshot& s, const SensorSpec& spec, int term, double degree) {
  s.observability(term) = degree;
  s.sigma(term) = spec.termPriorSigma()(term) / degree;
  s.estimate(term) = 0.5 * s.sigma(term);
}

UnitCalibration calibrationOf(const CalibrationSnapshot& final) {
  UnitCalibration calibration;
  calibration.run.final = final;
  calibration.converged = true;
  return calibration;
}

const TermVector kZeroTruth = TermVector::Zero();

}  // namespace

class TestResultsPane : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<ResultsPane> pane_;

  QTableView& table() const { return *pane_->findChild<QTableView*>(); }
  ResultTableModel& model() const { return *qobject_cast<ResultTableModel*>(table().model()); }
  const VerdictBanner& banner() const { return *pane_->findChild<VerdictBanner*>(); }
  QString cell(int row, int column) const { return model().index(row, column).data().toString(); }
  double number(int row, int column) const {
    bool ok = false;
    const double value = cell(row, column).toDouble(&ok);
    if (!ok) qFatal("cell (%d, %d) is no number: %s", row, column, qPrintable(cell(row, column)));
    return value;
  }

  /// The pane of 900 x 700 px, shown.
  void showPane() {
    pane_->resize(900, 700);
    pane_->show();
    QVERIFY(QTest::qWaitForWindowExposed(pane_.get()));
  }

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale::c()); }
  void init() { pane_ = std::make_unique<ResultsPane>(); }
  void cleanup() { pane_.reset(); }

  void isAProperModel() {
    const SensorSpec spec = specOf(false);
    QAbstractItemModelTester tester(&model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    pane_->setPlan(planFor(spec), spec);
    pane_->showLive(snapshotAt(spec, 5.0), std::nullopt);
    pane_->showLive(snapshotAt(spec, 6.0), std::nullopt);
    pane_->showResult(calibrationOf(snapshotAt(spec, kAtTarget)), kZeroTruth);
    pane_->clear();
  }

  void statusReadsEachTermAgainstItsTarget() {
    const SensorSpec spec = specOf(false);
    pane_->setPlan(planFor(spec), spec);
    CalibrationSnapshot s = snapshotAt(spec, kAtTarget);
    setDegree(s, spec, kKgxy, 4.0);
    setDegree(s, spec, kKazz, 1.5);
    s.estimate(0) = 3.5 * s.sigma(0);  // Bgx 3.5 sigma from the truth
    pane_->showResult(calibrationOf(s), kZeroTruth);

    QCOMPARE(model().rowCount(), 21);
    const int status = ResultTableModel::StatusColumn;
    QCOMPARE(cell(1, status), QStringLiteral("at target"));
    QCOMPARE(cell(kKgxy, status), QStringLiteral("below target"));
    QCOMPARE(cell(kKazz, status), QStringLiteral("not observable"));
    QCOMPARE(cell(0, status), QStringLiteral("beyond 3σ of truth"));
    QCOMPARE(number(0, ResultTableModel::ErrorColumn), 3.5);
    // Without the truth the same term reads by its target only.
    pane_->showResult(calibrationOf(s), std::nullopt);
    QCOMPARE(model().columnCount(), int(ResultTableModel::TruthColumn));
    QCOMPARE(cell(0, status), QStringLiteral("at target"));
  }

  void predictedIsThePlansFinalSigmaInDisplayUnits() {
    const SensorSpec spec = specOf(false);
    const Plan plan = planFor(spec);
    pane_->setPlan(plan, spec);
    pane_->showLive(snapshotAt(spec, 5.0), std::nullopt);
    QCOMPARE(model().headerData(ResultTableModel::PredictedColumn, Qt::Horizontal).toString(),
             QStringLiteral("Predicted"));
    // Beside it the target the spec sets: with a target degree only (eq. 3), each term's
    // prior 1σ over that degree.
    QVERIFY(spec.plan.targetObservability > 1.0);
    for (int i = 0; i < 21; ++i) {
      const double wanted = units::fromSi(spec.termPriorSigma()(i) / spec.plan.targetObservability, termDisplayUnit(i));
      QVERIFY2(std::abs(number(i, ResultTableModel::TargetColumn) - wanted) <= 1e-3 * wanted,
               qPrintable(cell(i, ResultTableModel::TargetColumn)));
    }
    for (int i = 0; i < 21; ++i) {
      const double expected = units::fromSi(plan.finalSigma(i), termDisplayUnit(i));
      const double shown = number(i, ResultTableModel::PredictedColumn);
      QVERIFY2(std::abs(shown - expected) <= 1e-3 * expected, qPrintable(cell(i, ResultTableModel::PredictedColumn)));
    }
    // Bgx: a tenth of the 20 deg/h prior; Kazz: 21 tenths of 2000 ppm.
    QCOMPARE(number(0, ResultTableModel::PredictedColumn), 2.0);
    QCOMPARE(number(kKazz, ResultTableModel::PredictedColumn), 4200.0);
    QCOMPARE(number(0, ResultTableModel::SigmaColumn), 4.0);  // the same units as 1σ
  }

  void liveUpdatesChangeTheEstimates() {
    const SensorSpec spec = specOf(false);
    pane_->setPlan(planFor(spec), spec);
    CalibrationSnapshot s = snapshotAt(spec, 5.0);
    s.estimate(0) = 12.0 * units::kDegPerHour;
    pane_->showLive(s, std::nullopt);
    QVERIFY(model().isLive());
    QCOMPARE(number(0, ResultTableModel::EstimateColumn), 12.0);
    QCOMPARE(cell(0, ResultTableModel::StatusColumn), QStringLiteral("below target"));

    QSignalSpy changed(&model(), &QAbstractItemModel::dataChanged);
    s = snapshotAt(spec, 15.0);
    s.estimate(0) = 17.5 * units::kDegPerHour;
    pane_->showLive(s, std::nullopt);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(number(0, ResultTableModel::EstimateColumn), 17.5);
    QVERIFY(std::abs(number(0, ResultTableModel::SigmaColumn) - 20.0 / 15.0) < 1e-3);
    QCOMPARE(cell(0, ResultTableModel::StatusColumn), QStringLiteral("at target"));

    pane_->showResult(calibrationOf(s), kZeroTruth);
    QVERIFY(!model().isLive());
    pane_->clear();
    QCOMPARE(model().rowCount(), 0);
    QCOMPARE(banner().text(), QStringLiteral("No results yet"));
  }

  void bannerOfALiveRun() {
    const SensorSpec spec = specOf(false);
    pane_->setPlan(planFor(spec), spec);
    CalibrationSnapshot s = snapshotAt(spec, kAtTarget);
    setDegree(s, spec, kKgxy, 2.5);  // a quarter of its target
    setDegree(s, spec, kKazz, 8.0);
    pane_->showLive(s, std::nullopt);
    QCOMPARE(banner().text(), QStringLiteral("Running: 19 of 21 terms at target, weakest Kgxy"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Neutral);

    pane_->showLive(snapshotAt(spec, kAtTarget), std::nullopt);
    QCOMPARE(banner().text(), QStringLiteral("Running: 21 of 21 terms at target"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Neutral);
  }

  void bannerOfACalibratedResult() {
    const SensorSpec spec = specOf(false);
    pane_->setPlan(planFor(spec), spec);
    pane_->showResult(calibrationOf(snapshotAt(spec, kAtTarget)), kZeroTruth);
    QCOMPARE(banner().text(), QStringLiteral("Calibrated: 21 of 21 terms at target"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Good);

    // A term far from the truth is said, and the banner is no longer green.
    CalibrationSnapshot s = snapshotAt(spec, kAtTarget);
    s.estimate(kKgxy) = -4.0 * s.sigma(kKgxy);
    pane_->showResult(calibrationOf(s), kZeroTruth);
    QCOMPARE(banner().text(), QStringLiteral("Calibrated: 21 of 21 terms at target; beyond 3σ of truth: Kgxy"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Warning);
  }

  void bannerOfAFailedResult() {
    const SensorSpec spec = specOf(false);
    pane_->setPlan(planFor(spec), spec);
    CalibrationSnapshot s = snapshotAt(spec, kAtTarget);
    setDegree(s, spec, kKgxy, 6.0);
    setDegree(s, spec, kKazz, 1.2);
    pane_->showResult(calibrationOf(s), std::nullopt);
    QCOMPARE(banner().text(), QStringLiteral("Not calibrated: 2 of 21 terms below target, weakest Kazz"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Bad);
    QVERIFY2(banner().toolTip().contains(QStringLiteral("Kazz, Kgxy")), qPrintable(banner().toolTip()));

    UnitCalibration diverged = calibrationOf(snapshotAt(spec, kAtTarget));
    diverged.run.failed = true;
    pane_->showResult(diverged, std::nullopt);
    QCOMPARE(banner().text(), QStringLiteral("Not calibrated: the filter diverged"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Bad);

    UnitCalibration misfit = calibrationOf(snapshotAt(spec, kAtTarget));
    misfit.check.inflation = 1.84;
    misfit.check.findings = {"the still residuals exceed their 99 % bound"};
    pane_->showResult(misfit, std::nullopt);
    QCOMPARE(banner().text(), QStringLiteral("Model does not fit: every σ inflated by 1.84; 21 of 21 terms at target"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Warning);
    QVERIFY(banner().toolTip().contains(QStringLiteral("still residuals")));

    // Passes that reached no fixed point: the result shows, and says so first.
    UnitCalibration unconverged = calibrationOf(snapshotAt(spec, kAtTarget));
    unconverged.converged = false;
    CalibrationPass last;
    last.change(kKgxy) = -1.37;
    unconverged.passes = {last};
    pane_->showResult(unconverged, std::nullopt);
    QCOMPARE(banner().text(),
             QStringLiteral("Not converged: the passes reached no fixed point (the last moved a term by 1.37 σ)"));
    QCOMPARE(banner().tone(), VerdictBanner::Tone::Bad);
  }

  void theTableFitsA900By700Pane_data() {
    QTest::addColumn<bool>("gSensitivity");
    QTest::newRow("21 terms") << false;
    QTest::newRow("30 terms") << true;
  }

  void theTableFitsA900By700Pane() {
    QFETCH(bool, gSensitivity);
    const SensorSpec spec = specOf(gSensitivity);
    pane_->setPlan(planFor(spec), spec);
    pane_->showLive(snapshotAt(spec, kAtTarget), kZeroTruth);
    showPane();
    // A live update with wider numbers widens their columns.
    CalibrationSnapshot s = snapshotAt(spec, kAtTarget);
    setDegree(s, spec, kKgxy, 3.0);
    s.estimate(0) = -0.0001234 * units::kDegPerHour;  // "-0.000123", wider than its column was
    TermVector truth = s.estimate - 0.5 * s.sigma;
    truth(0) = -0.0002345 * units::kDegPerHour;
    pane_->showLive(s, truth);
    QTest::qWait(0);  // the header resizes its sections after the update

    QTableView& view = table();
    QCOMPARE(model().rowCount(), spec.termCount());
    QCOMPARE(model().columnCount(), int(ResultTableModel::ColumnCount));
    const QSize viewport = view.viewport()->size();
    QVERIFY2(view.verticalHeader()->length() <= viewport.height(),
             qPrintable(QStringLiteral("rows %1 px, viewport %2 px").arg(view.verticalHeader()->length()).arg(viewport.height())));
    QCOMPARE(view.verticalScrollBar()->maximum(), 0);
    QVERIFY2(view.horizontalScrollBar()->maximum() == 0, qPrintable(QStringLiteral("%1 px too wide").arg(view.horizontalScrollBar()->maximum())));
    // Every column at least as wide as its contents, the last one inside the viewport.
    const QHeaderView& columns = *view.horizontalHeader();
    const QAbstractItemView& cells = view;  // sizeHintForColumn is public here
    const auto needed = [&](int c) { return std::max(cells.sizeHintForColumn(c), columns.sectionSizeHint(c)); };
    for (int c = 0; c < model().columnCount(); ++c)
      QVERIFY2(columns.sectionSize(c) >= needed(c), qPrintable(QString::number(c)));
    const int last = model().columnCount() - 1;
    QVERIFY(columns.sectionViewportPosition(last) + needed(last) <= viewport.width());
    QVERIFY(view.rowViewportPosition(spec.termCount() - 1) + view.rowHeight(0) <= viewport.height());
  }
};

QTEST_MAIN(TestResultsPane)
#include "test_results_pane.moc"
