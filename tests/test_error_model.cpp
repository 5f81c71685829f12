// The error model (21 terms, 30 with the gyro's g-sensitivity): state order, apply and
// compensate, composition.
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
  QCOMPARE(int(kTermNames.size()), 30);
  QCOMPARE(termCount(false), 21);
  QCOMPARE(termIndex("Gxx").value(), 21);
  QCOMPARE(termIndex("Gyx").value(), 22);  // G column by column, as dKg
  QCOMPARE(termIndex("Gzz").value(), 29);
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
  // "Kg<row><col>", "G<row><col>": row = the sensor axis that sees it, col = the input
  // axis (for G the specific-force axis).
  for (int i = 6; i < kTermCount; ++i) {
    TermVector v = TermVector::Zero();
    v(i) = 1.0;
    const ErrorTerms e = ErrorTerms::fromVector(v);
    const std::string_view name = kTermNames[i];
    const bool g = i >= kGSensitivityOffset;
    const int row = name[g ? 1 : 2] - 'x', col = name[g ? 2 : 3] - 'x';
    const Eigen::Matrix3d& m = g ? e.gSensitivity : i < 15 ? e.gyroMatrix : e.accelMatrix;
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
    QVERIFY((e.compensateGyro(e.applyGyro(w, f), f) - w).norm() < 1e-15 * (1 + w.norm()) * 4);
    QVERIFY((e.compensateAccel(e.applyAccel(f)) - f).norm() < 1e-15 * (1 + f.norm()) * 4);
  }
}

namespace {
/// Every term N(0, size^2); G a tenth of it per m/s^2 (0.03: 1.7 deg/s/g).
ErrorTerms randomTerms(std::mt19937_64& rng, double size) {
  std::normal_distribution<double> n(0.0, size);
  TermVector v;
  for (int i = 0; i < kTermCount; ++i) v(i) = n(rng) * (i >= kGSensitivityOffset ? 0.1 : 1.0);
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
    const Eigen::Vector3d rawW = total.applyGyro(w, f), rawF = total.applyAccel(f);
    const Eigen::Vector3d f1 = first.compensateAccel(rawF), w1 = first.compensateGyro(rawW, f1);
    const Eigen::Vector3d f2 = second.compensateAccel(f1), w2 = second.compensateGyro(w1, f2);
    QVERIFY((w2 - w).norm() < 1e-14 * (1 + w.norm() + f.norm()));
    QVERIFY((f2 - f).norm() < 1e-14 * (1 + f.norm()));
    // The same through SampleCompensation, which `apply` uses.
    const ImuSample once = SampleCompensation(total)(ImuSample{0.0, rawW, rawF});
    const ImuSample twice = SampleCompensation(second)(SampleCompensation(first)(ImuSample{0.0, rawW, rawF}));
    QVERIFY((once.gyro - w).norm() < 1e-14 * (1 + w.norm() + f.norm()));
    QVERIFY((twice.gyro - w).norm() < 1e-14 * (1 + w.norm() + f.norm()));
  }
  // The identity on either side.
  const ErrorTerms e = randomTerms(rng, 0.02);
  QVERIFY((compose(ErrorTerms{}, e).toVector() - e.toVector()).norm() < 1e-17);
  QVERIFY((compose(e, ErrorTerms{}).toVector() - e.toVector()).norm() < 1e-17);
}

void TestErrorModel::composeJacobianIsExact() {
  // compose is affine in `second`: a central difference of any step size is exact.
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
  QCOMPARE(spec.termCount(), 21);
  QVERIFY(s.tail<9>().isZero(0.0));  // no G without g-sensitivity
  SensorSpec g = spec;
  g.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  QCOMPARE(g.termCount(), 30);
  QCOMPARE(g.termPriorSigma()(*termIndex("Gyz")), g.gyro.gSensitivity);
  QCOMPARE(termCountOf(s), 21);
  QCOMPARE(termCountOf(g.termPriorSigma()), 30);
}

void TestErrorModel::displayUnits() {
  QVERIFY(termDisplayUnit(0).key == "deg_h");
  QVERIFY(termDisplayUnit(4).key == "ug");
  QVERIFY(termDisplayUnit(*termIndex("Kgxx")).key == "ppm");
  QVERIFY(termDisplayUnit(*termIndex("Kayx")).key == "arcsec");
  QVERIFY(termDisplayUnit(*termIndex("Gxy")).key == "deg_h_g");
  // 0.1 deg/s/g is 360 deg/h/g.
  QCOMPARE(units::fromSi(0.1 * units::kDegPerSecond / units::kG, termDisplayUnit(*termIndex("Gxy"))), 360.0);
}

QTEST_GUILESS_MAIN(TestErrorModel)
#include "test_error_model.moc"
