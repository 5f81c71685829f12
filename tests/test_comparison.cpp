// The term-by-term comparison of two calibrations (paper, Table 5 layout).
#include <QtTest>
#include <cmath>

#include "imucal/discrete/comparison.h"

using namespace imucal;

class TestComparison : public QObject {
  Q_OBJECT
 private slots:
  void differencesAndTheirSigma() {
    TermEstimates system, discrete;
    system.value.setConstant(1.0);
    system.sigma = TermVector::Constant(0.3);
    discrete.value.setConstant(0.5);
    discrete.sigma = TermVector::Constant(0.4);
    discrete.value(7) = -1.0;  // 2.0 off: beyond 3 x 0.5
    const TermVector truth = TermVector::Constant(0.9);
    const auto rows = compareCalibrations(system, discrete, truth);
    QCOMPARE(static_cast<int>(rows.size()), kBaseTermCount);
    for (int i = 0; i < kBaseTermCount; ++i) {
      const ComparisonRow& row = rows[static_cast<std::size_t>(i)];
      QCOMPARE(row.term, i);
      QCOMPARE(row.difference, i == 7 ? 2.0 : 0.5);
      QVERIFY(std::abs(row.differenceSigma - 0.5) < 1e-15);
      QCOMPARE(row.beyondThreeSigma(), i == 7);
      QVERIFY(row.truth.has_value());
      QCOMPARE(*row.truth, 0.9);
    }
  }

  void withoutSigmaNothingIsFlagged() {
    TermEstimates system, discrete;
    system.value.setConstant(100.0);
    const auto rows = compareCalibrations(system, discrete);
    for (const ComparisonRow& row : rows) {
      QVERIFY(std::isnan(row.differenceSigma));
      QVERIFY(!row.beyondThreeSigma());
      QVERIFY(!row.truth.has_value());
    }
  }
};

QTEST_APPLESS_MAIN(TestComparison)
#include "test_comparison.moc"
