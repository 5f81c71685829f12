// The 21-term error model: state order, apply and compensate.
#include <QtTest>
#include <random>

#include "imucal/model/error_model.h"
#include "imucal/model/sensor_spec.h"
#include "imucal/model/units.h"

using namespace imucal;

class TestErrorModel : public QObject {
  Q_OBJECT
 private slots:
  void namesAreInStateOrder();
  void vectorRoundTrip();
  void matrixEntriesFollowTheirNames();
  void compensateInvertsApply();
  void composeIsCompensationInSeries();
  void composeJacobianIsExact();
  void priorFollowsSpec();
  void displayUnits();
};

void TestErrorModel::namesAreInStateOrder() {
  QCOMPARE(int(kTermNames.size()), 21);
  QCOMPARE(termIndex("Bgx").value(), 0);
  QCOMPARE(termIndex("Kgyx").value(), 7);
  QCOMPARE(termIndex("Kgxz").value(), 12);
  QCOMPARE(termIndex("Kaxx").value(), 15);
  QCOMPARE(termIndex("Kazz").value(), 20);
  QVERIFY(!termIndex("Kaxy").has_value());  // dKa is lower triangular
}

void TestErrorModel::vectorRoundTrip() {
  TermVector v;
  for (int i = 0; i < kTermCount; ++i) v(i) = 0.001 * (i + 1);
  QCOMPARE(ErrorTerms::fromVector(v).toVector(), v);
  const ErrorTerms e = ErrorTerms::fromVector(v);
  QCOMPARE(e.accelMatrix(0, 1), 0.0);
  QCOMPARE(e.accelMatrix(0, 2), 0.0);
  QCOMPARE(e.accelMatrix(1, 2), 0.0);
}

void TestErrorModel::matrixEntriesFollowTheirNames() {
  // "Kg<row><col>": row = the sensor axis that sees it, col = the input axis.
  for (int i = 6; i < kTermCount; ++i) {
    TermVector v = TermVector::Zero();
    v(i) = 1.0;
    const ErrorTerms e = ErrorTerms::fromVector(v);
    const std::string_view name = kTermNames[i];
    const int row = name[2] - 'x', col = name[3] - 'x';
    const Eigen::Matrix3d& m = i < 15 ? e.gyroMatrix : e.accelMatrix;
    QCOMPARE(m(row, col), 1.0);
    QCOMPARE(m.sum(), 1.0);
  }
}

void TestErrorModel::compensateInvertsApply() {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  TermVector v;
  for (int i = 0; i < kTermCount; ++i) v(i) = 0.003 * n(rng);
  const ErrorTerms e = ErrorTerms::fromVector(v);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d w(n(rng), n(rng), n(rng)), f(10 * n(rng), 10 * n(rng), 10 * n(rng));
    QVERIFY((e.compensateGyro(e.applyGyro(w)) - w).norm() < 1e-15 * (1 + w.norm()) * 4);
    QVERIFY((e.compensateAccel(e.applyAccel(f)) - f).norm() < 1e-15 * (1 + f.norm()) * 4);
  }
}

namespace {
ErrorTerms randomTerms(std::mt19937_64& rng, double size) {
  std::normal_distribution<double> n(0.0, size);
  TermVector v;
  for (int i = 0; i < kTermCount; ++i) v(i) = n(rng);
  return ErrorTerms::fromVector(v);
}
}  // namespace

void TestErrorModel::composeIsCompensationInSeries() {
  // Consumer-size terms (3 %, 0.3 g): compensating with `first` and then with `second`
  // must equal compensating once with compose(first, second), to rounding.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const ErrorTerms first = randomTerms(rng, 0.03), second = randomTerms(rng, 0.01);
    const ErrorTerms total = compose(first, second);
    QCOMPARE(total.accelMatrix(0, 1), 0.0);
    QCOMPARE(total.accelMatrix(0, 2), 0.0);
    QCOMPARE(total.accelMatrix(1, 2), 0.0);
    const Eigen::Vector3d w(n(rng), n(rng), n(rng)), f(10 * n(rng), 10 * n(rng), 10 * n(rng));
    const Eigen::Vector3d rawW = total.applyGyro(w), rawF = total.applyAccel(f);
    QVERIFY((second.compensateGyro(first.compensateGyro(rawW)) - w).norm() < 1e-14 * (1 + w.norm()));
    QVERIFY((second.compensateAccel(first.compensateAccel(rawF)) - f).norm() < 1e-14 * (1 + f.norm()));
  }
  // The identity on either side.
  const ErrorTerms e = randomTerms(rng, 0.02);
  QVERIFY((compose(ErrorTerms{}, e).toVector() - e.toVector()).norm() < 1e-17);
  QVERIFY((compose(e, ErrorTerms{}).toVector() - e.toVector()).norm() < 1e-17);
}

void TestErrorModel::composeJacobianIsExact() {
  // compose is linear in `second`: a central difference of any step size is exact.
  std::mt19937_64 rng(12);
  const ErrorTerms first = randomTerms(rng, 0.03), second = randomTerms(rng, 0.01);
  const TermMatrix J = composeJacobian(first);
  for (int i = 0; i < kTermCount; ++i) {
    const TermVector h = 1e-3 * TermVector::Unit(i);
    const TermVector up = compose(first, ErrorTerms::fromVector(second.toVector() + h)).toVector();
    const TermVector down = compose(first, ErrorTerms::fromVector(second.toVector() - h)).toVector();
    QVERIFY(((up - down) / 2e-3 - J.col(i)).norm() < 1e-12);
  }
  QVERIFY((J - TermMatrix::Identity()).norm() > 0.01);  // not the identity for 3 % terms
}

void TestErrorModel::priorFollowsSpec() {
  const SensorSpec spec = SensorSpec::defaults();
  const TermVector s = spec.termPriorSigma();
  QCOMPARE(s(0), 20.0 * units::kDegPerHour);
  QCOMPARE(s(3), 2.0 * units::kMilliG);
  QCOMPARE(s(*termIndex("Kgyy")), 2000e-6);
  QCOMPARE(s(*termIndex("Kgzy")), 500.0 * units::kArcsec);
  QCOMPARE(s(*termIndex("Kazy")), 500.0 * units::kArcsec);
  QCOMPARE(s(*termIndex("Kazz")), 2000e-6);
}

void TestErrorModel::displayUnits() {
  QVERIFY(termDisplayUnit(0).key == "deg_h");
  QVERIFY(termDisplayUnit(4).key == "ug");
  QVERIFY(termDisplayUnit(*termIndex("Kgxx")).key == "ppm");
  QVERIFY(termDisplayUnit(*termIndex("Kayx")).key == "arcsec");
}

QTEST_GUILESS_MAIN(TestErrorModel)
#include "test_error_model.moc"
