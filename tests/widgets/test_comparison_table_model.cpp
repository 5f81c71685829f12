// The comparison table (paper, Table 5): values in display units, the beyond-3-sigma
// marking on exactly the rows that have it, the truth column, the model checker.
#include <QAbstractItemModelTester>
#include <QBrush>
#include <QFont>
#include <QtTest>
#include <cmath>

#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"
#include "imucal/widgets/comparison_table_model.h"

using namespace imucal;
using imucal::widgets::ComparisonTableModel;
using Model = ComparisonTableModel;

namespace {

constexpr int kBay = 4;   // discrete 5 sigma away
constexpr int kKgxy = 9;  // discrete 2 sigma away: not marked

/// System at the spec magnitudes with 0.6 % sigma; discrete the same with 0.8 %, but for
/// two terms moved by 5 and 2 sigma of the difference.
std::vector<ComparisonRow> rows(bool withTruth, bool discreteSigma = true) {
  const SensorSpec spec = SensorSpec::defaults();
  TermEstimates system;
  system.value = spec.termsAtSpecMagnitude().toVector();
  system.sigma = spec.termPriorSigma() * 0.006;
  TermEstimates discrete;
  discrete.value = system.value;
  discrete.sigma = spec.termPriorSigma() * 0.008;
  const TermVector differenceSigma = spec.termPriorSigma() * 0.01;  // hypot(0.6, 0.8) %
  discrete.value(kBay) -= 5.0 * differenceSigma(kBay);
  discrete.value(kKgxy) += 2.0 * differenceSigma(kKgxy);
  if (!discreteSigma) discrete.sigma.reset();
  std::optional<TermVector> truth;
  if (withTruth) truth = system.value * 1.001;
  return compareCalibrations(system, discrete, truth);
}

QVariant cell(const Model& model, int row, int column, int role = Qt::DisplayRole) {
  return model.data(model.index(row, column), role);
}

}  // namespace

class TestComparisonTableModel : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QLocale::setDefault(QLocale::c()); }

  void valuesInDisplayUnits() {
    Model model;
    model.setRows(rows(false));
    QCOMPARE(model.rowCount(), 21);
    QCOMPARE(cell(model, 0, Model::TermColumn).toString(), QStringLiteral("Bgx"));
    QCOMPARE(cell(model, 0, Model::UnitColumn).toString(), QStringLiteral("°/h"));
    QCOMPARE(cell(model, 3, Model::UnitColumn).toString(), QStringLiteral("µg"));
    QCOMPARE(cell(model, 6, Model::UnitColumn).toString(), QStringLiteral("ppm"));
    QCOMPARE(cell(model, 7, Model::UnitColumn).toString(), QStringLiteral("arcsec"));

    // 20 deg/h with a 0.12 deg/h sigma: the value to the sigma's two digits.
    QCOMPARE(cell(model, 0, Model::SystemColumn, Model::ValueRole).toDouble(), 20.0);
    QCOMPARE(cell(model, 0, Model::SystemColumn).toString(), QStringLiteral("20.00"));
    QCOMPARE(cell(model, 0, Model::SystemSigmaColumn).toString(), QStringLiteral("0.12"));
    QCOMPARE(cell(model, 0, Model::DiscreteSigmaColumn).toString(), QStringLiteral("0.16"));
    QCOMPARE(cell(model, 0, Model::DifferenceColumn).toString(), QStringLiteral("0.00"));
    QCOMPARE(cell(model, 0, Model::DifferenceSigmaColumn).toString(), QStringLiteral("0.20"));

    // Bay: 2 mg = 2000 ug, the discrete 5 x 20 ug lower, so the difference is +100 ug.
    QCOMPARE(cell(model, kBay, Model::SystemColumn, Model::ValueRole).toDouble(), 2000.0);
    QCOMPARE(cell(model, kBay, Model::DiscreteColumn).toString(), QStringLiteral("1900"));
    QVERIFY(std::abs(cell(model, kBay, Model::DifferenceColumn, Model::ValueRole).toDouble() - 100.0) < 1e-9);
    QCOMPARE(cell(model, kBay, Model::DifferenceSigmaColumn).toString(), QStringLiteral("20"));
    // Kgxy: 500 arcsec.
    QCOMPARE(cell(model, kKgxy, Model::SystemColumn, Model::ValueRole).toDouble(), 500.0);
  }

  void marksExactlyTheRowsBeyondThreeSigma() {
    Model model;
    model.setRows(rows(true));
    for (int row = 0; row < model.rowCount(); ++row) {
      for (int column = 0; column < model.columnCount(); ++column) {
        const bool beyond = row == kBay;
        QCOMPARE(cell(model, row, column, Qt::BackgroundRole).isValid(), beyond);
        QCOMPARE(cell(model, row, column, Qt::ForegroundRole).isValid(), beyond);
        QCOMPARE(cell(model, row, column, Qt::FontRole).value<QFont>().bold(), beyond);
      }
    }
    // Still apart in grey print: a mid-grey ground under near-black text.
    const QColor ground = cell(model, kBay, 0, Qt::BackgroundRole).value<QBrush>().color();
    const QColor text = cell(model, kBay, 0, Qt::ForegroundRole).value<QBrush>().color();
    QVERIFY(qGray(ground.rgb()) < 215);
    QVERIFY(qGray(text.rgb()) < 80);
    QVERIFY(qGray(ground.rgb()) - qGray(text.rgb()) > 120);
  }

  void noSigmaNoMarking() {
    Model model;
    model.setRows(rows(false, false));
    QVERIFY(std::isnan(cell(model, kBay, Model::DiscreteSigmaColumn, Model::ValueRole).toDouble()));
    QCOMPARE(cell(model, kBay, Model::DiscreteSigmaColumn).toString(), QString());
    QCOMPARE(cell(model, kBay, Model::DiscreteColumn).toString(), QStringLiteral("1900"));
    for (int row = 0; row < model.rowCount(); ++row)
      QVERIFY(!cell(model, row, Model::TermColumn, Qt::BackgroundRole).isValid());
  }

  void theTruthColumnOnlyWithATruth() {
    Model model;
    model.setRows(rows(false));
    QVERIFY(!model.hasTruth());
    QCOMPARE(model.columnCount(), int(Model::TruthColumn));
    model.setRows(rows(true));
    QVERIFY(model.hasTruth());
    QCOMPARE(model.columnCount(), Model::TruthColumn + 1);
    QCOMPARE(model.headerData(Model::TruthColumn, Qt::Horizontal).toString(), QStringLiteral("Truth"));
    QVERIFY(std::abs(cell(model, 0, Model::TruthColumn, Model::ValueRole).toDouble() - 20.02) < 1e-9);
    QCOMPARE(cell(model, 0, Model::TruthColumn).toString(), QStringLiteral("20.02"));
  }

  void passesTheModelChecker() {
    Model model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
    model.setRows(rows(false));
    model.setRows(rows(true));
    model.clear();
    model.setRows(rows(true, false));
    QCOMPARE(model.rowCount(), 21);
  }
};

QTEST_MAIN(TestComparisonTableModel)
#include "test_comparison_table_model.moc"
