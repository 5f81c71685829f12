// Attitude conventions: exp/log maps with edge cases, Euler angles, level attitude.
#include <QtTest>
#include <cmath>
#include <random>

#include "imucal/model/attitude.h"
#include "imucal/model/units.h"

using namespace imucal;

class TestAttitude : public QObject {
  Q_OBJECT
 private slots:
  void skewIsCrossProduct();
  void rotationVectorRoundTrip_data();
  void rotationVectorRoundTrip();
  void rotationVectorMatchesAngleAxis();
  void smallRotationIsIPlusSkew();
  void eulerRoundTrip();
  void eulerMeaning();
  void levelAttitudeHeading();
  void angleBetween();
};

void TestAttitude::skewIsCrossProduct() {
  const Eigen::Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  QVERIFY((skew(a) * b - a.cross(b)).norm() < 1e-15);
  QVERIFY((skew(a) + skew(a).transpose()).norm() == 0.0);
}

void TestAttitude::rotationVectorRoundTrip_data() {
  QTest::addColumn<double>("angle");
  QTest::newRow("zero") << 0.0;
  QTest::newRow("1e-12") << 1e-12;
  QTest::newRow("1e-5") << 1e-5;
  QTest::newRow("1e-3") << 1e-3;
  QTest::newRow("1 rad") << 1.0;
  QTest::newRow("pi/2") << 0.5 * units::kPi;
  QTest::newRow("pi - 1e-6") << units::kPi - 1e-6;
}

void TestAttitude::rotationVectorRoundTrip() {
  QFETCH(double, angle);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, -0.5, 0.8).normalized();
  const Eigen::Vector3d theta = axis * angle;
  const Quaternion q = rotationVectorToQuaternion(theta);
  QVERIFY(std::abs(q.norm() - 1.0) < 1e-15);
  const Eigen::Vector3d back = quaternionToRotationVector(q);
  QVERIFY2((back - theta).norm() <= 1e-15 + 1e-13 * angle,
           qPrintable(QString::number((back - theta).norm(), 'g', 3)));
}

void TestAttitude::rotationVectorMatchesAngleAxis() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d theta(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(theta.norm(), theta.normalized()).toRotationMatrix();
    QVERIFY((rotationVectorToQuaternion(theta).toRotationMatrix() - expected).norm() < 1e-14);
  }
}

void TestAttitude::smallRotationIsIPlusSkew() {
  const Eigen::Vector3d phi(1e-7, -2e-7, 3e-7);
  const Eigen::Matrix3d C = rotationVectorToQuaternion(phi).toRotationMatrix();
  QVERIFY((C - (Eigen::Matrix3d::Identity() + skew(phi))).norm() < 1e-13);
}

void TestAttitude::eulerRoundTrip() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), pitch(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Euler e{angle(rng), pitch(rng), angle(rng)};
    const Euler back = dcmToEuler(eulerToDcm(e));
    QVERIFY(std::abs(back.roll - e.roll) < 1e-12);
    QVERIFY(std::abs(back.pitch - e.pitch) < 1e-12);
    QVERIFY(std::abs(back.yaw - e.yaw) < 1e-12);
  }
}

void TestAttitude::eulerMeaning() {
  // yaw = 90 deg turns body x from East to North (counter-clockwise seen from above).
  const Eigen::Matrix3d C = eulerToDcm({0.0, 0.0, 0.5 * units::kPi});
  QVERIFY((C * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // roll = 90 deg about x lifts body y to Up.
  const Eigen::Matrix3d R = eulerToDcm({0.5 * units::kPi, 0.0, 0.0});
  QVERIFY((R * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
}

void TestAttitude::levelAttitudeHeading() {
  // heading: azimuth of body x from North towards East.
  const Quaternion north = levelAttitude(0.0);
  QVERIFY((north * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  QVERIFY((north * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  const Quaternion east = levelAttitude(0.5 * units::kPi);
  QVERIFY((east * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  const Euler e = dcmToEuler(levelAttitude(30.0 * units::kDeg).toRotationMatrix());
  QVERIFY(std::abs(e.yaw - 60.0 * units::kDeg) < 1e-14);
}

void TestAttitude::angleBetween() {
  const Quaternion a = levelAttitude(0.1);
  const Quaternion b = a * rotationVectorToQuaternion(Eigen::Vector3d(0.0, 0.0, 0.25));
  QVERIFY(std::abs(imucal::angleBetween(a, b) - 0.25) < 1e-15);
  QVERIFY(imucal::angleBetween(a, a) < 1e-15);
}

QTEST_GUILESS_MAIN(TestAttitude)
#include "test_attitude.moc"
