// WGS-84: radii and normal gravity against closed forms and published values.
#include <QtTest>
#include <cmath>

#include "imucal/model/earth.h"
#include "imucal/model/units.h"

using namespace imucal;

class TestEarth : public QObject {
  Q_OBJECT
 private slots:
  void radiiAtEquatorAndPole();
  void normalGravityPublishedValues_data();
  void normalGravityPublishedValues();
  void gravityDecreasesWithHeightByFreeAirGradient();
  void latitudeDerivativeMatchesFiniteDifferences();
  void earthRateVector();
  void transportRate();
};

void TestEarth::radiiAtEquatorAndPole() {
  const double a = earth::kSemiMajorAxis, e2 = earth::kEccentricitySq;
  QVERIFY(std::abs(earth::primeVerticalRadius(0.0) - a) < 1e-6);
  QVERIFY(std::abs(earth::meridianRadius(0.0) - a * (1.0 - e2)) < 1e-6);
  const double polar = a / std::sqrt(1.0 - e2);  // both radii at the pole
  QVERIFY(std::abs(earth::primeVerticalRadius(0.5 * units::kPi) - polar) < 1e-6);
  QVERIFY(std::abs(earth::meridianRadius(0.5 * units::kPi) - polar) < 1e-6);
}

void TestEarth::normalGravityPublishedValues_data() {
  QTest::addColumn<double>("latitudeDeg");
  QTest::addColumn<double>("gamma");
  QTest::addColumn<double>("tolerance");
  // NIMA TR8350.2 (equator, pole), and the International Gravity Formula 1980 series
  // 9.780327 (1 + 0.0053024 sin^2 L - 0.0000058 sin^2 2L): its rounded equatorial value
  // is 1.7e-6 above WGS-84's and the truncated series adds about 1e-6.
  QTest::newRow("equator") << 0.0 << 9.7803253359 << 1e-10;
  QTest::newRow("pole") << 90.0 << 9.8321849378 << 1e-10;
  QTest::newRow("45 deg, 1980 series") << 45.0 << 9.780327 * (1.0 + 0.0053024 * 0.5 - 0.0000058) << 5e-6;
  QTest::newRow("40 deg, 1980 series") << 40.0 << 9.8016990 << 5e-6;
}

void TestEarth::normalGravityPublishedValues() {
  QFETCH(double, latitudeDeg);
  QFETCH(double, gamma);
  QFETCH(double, tolerance);
  QVERIFY2(std::abs(earth::normalGravity(latitudeDeg * units::kDeg, 0.0) - gamma) < tolerance,
           qPrintable(QString::number(earth::normalGravity(latitudeDeg * units::kDeg, 0.0), 'g', 12)));
}

void TestEarth::gravityDecreasesWithHeightByFreeAirGradient() {
  // About 3.086e-6 s^-2 at mid latitudes.
  const double lat = 40.0 * units::kDeg;
  const double gradient = (earth::normalGravity(lat, 0.0) - earth::normalGravity(lat, 100.0)) / 100.0;
  QVERIFY2(std::abs(gradient - 3.086e-6) < 0.01e-6, qPrintable(QString::number(gradient, 'g', 8)));
  QCOMPARE(earth::gravityNav({lat, 0.0, 50.0}).z(), -earth::normalGravity(lat, 50.0));
}

void TestEarth::latitudeDerivativeMatchesFiniteDifferences() {
  for (double deg : {-60.0, 0.0, 10.0, 40.0, 80.0}) {
    const double L = deg * units::kDeg, h = 1e-5;
    const double numeric = (earth::normalGravity(L + h, 50.0) - earth::normalGravity(L - h, 50.0)) / (2 * h);
    QVERIFY2(std::abs(earth::normalGravityLatitudeDerivative(L, 50.0) - numeric) < 1e-9,
             qPrintable(QStringLiteral("%1 deg: %2 vs %3").arg(deg).arg(earth::normalGravityLatitudeDerivative(L, 50.0)).arg(numeric)));
    const double numericH = (earth::normalGravity(L, 60.0) - earth::normalGravity(L, 40.0)) / 20.0;
    QVERIFY(std::abs(earth::normalGravityHeightDerivative(L, 50.0) - numericH) < 1e-12);
  }
}

void TestEarth::earthRateVector() {
  const double lat = 40.0 * units::kDeg;
  const Eigen::Vector3d w = earth::earthRateNav(lat);
  QCOMPARE(w.x(), 0.0);
  QVERIFY(std::abs(w.norm() - 7.2921151467e-5) < 1e-18);
  QVERIFY(std::abs(std::atan2(w.z(), w.y()) - lat) < 1e-15);  // in the meridian plane at latitude
}

void TestEarth::transportRate() {
  // Moving north at 1 m/s turns the frame about -East at 1/(R_M + h).
  const earth::Site site{0.3, 0.0, 100.0};
  const Eigen::Vector3d w = earth::transportRateNav(site, Eigen::Vector3d(0.0, 1.0, 0.0));
  QVERIFY(std::abs(w.x() + 1.0 / (earth::meridianRadius(0.3) + 100.0)) < 1e-20);
  QCOMPARE(w.y(), 0.0);
}

QTEST_GUILESS_MAIN(TestEarth)
#include "test_earth.moc"
