// Rotation sequences, named paths and the 24 face-down attitudes.
#include <QtTest>
#include <set>

#include "imucal/sim/rotation_sequence.h"
#include "imucal/model/units.h"

using namespace imucal;

class TestRotationSequence : public QObject {
  Q_OBJECT
 private slots:
  void parsesSignedAxes();
  void classicNineteenPosition();
  void rotationsList();
  void rotationsListErrors_data();
  void rotationsListErrors();
  void unknownPathNamesTheKnownOnes();
  void zeroRateIsRejected();
  void twentyFourDistinctFaceAttitudes();
  void downAxis();
  void nominalAttitudesFollowTheTurns();
  void sixPositionPathsVisitEveryFace_data();
  void sixPositionPathsVisitEveryFace();
};

void TestRotationSequence::parsesSignedAxes() {
  QCOMPARE(parseSignedAxis("+x")->axis, 0);
  QCOMPARE(parseSignedAxis("-Y")->sign, -1);
  QCOMPARE(parseSignedAxis("z")->axis, 2);
  QCOMPARE(parseSignedAxis("z")->sign, 1);
  QVERIFY(!parseSignedAxis("w"));
  QVERIFY(!parseSignedAxis("+xx"));
  QVERIFY(!parseSignedAxis(""));
  QCOMPARE(QString::fromStdString(SignedAxis{1, -1}.name()), QStringLiteral("-y"));
}

void TestRotationSequence::classicNineteenPosition() {
  const SensorSpec spec = SensorSpec::defaults();
  const RotationSequence seq = namedPath("classic-19-position", spec);
  QCOMPARE(int(seq.turns.size()), 18);
  QString axes;
  for (const Turn& t : seq.turns) axes += QString::fromStdString(t.axis.name());
  QCOMPARE(axes, QStringLiteral("+y+y+y-y-y-y+z+x+x+x-x-x-x+z+z-z-z-z"));
  for (const Turn& t : seq.turns) {
    QCOMPARE(t.angle, 90.0 * units::kDeg);
    QCOMPARE(t.rate, 3.0 * units::kDeg);
  }
  QCOMPARE(seq.turns.front().dwell, 40.0);
  QCOMPARE(seq.turns.back().dwell, 0.0);
  // 60 s + 18 turns of 30 s + 17 dwells of 40 s + 60 s.
  QVERIFY(std::abs(seq.totalTime() - 1340.0) < 1e-9);
}

void TestRotationSequence::rotationsList() {
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.dwell = 5.0;
  const RotationSequence seq = rotationsPath("+x, +x,-y,+z", spec);
  QCOMPARE(int(seq.turns.size()), 4);
  QCOMPARE(seq.turns[2].axis, (SignedAxis{1, -1}));
  QCOMPARE(seq.turns[3].dwell, 5.0);
  QVERIFY(std::abs(seq.totalTime() - (60 + 4 * 30 + 4 * 5 + 60)) < 1e-9);
}

void TestRotationSequence::rotationsListErrors_data() {
  QTest::addColumn<QString>("list");
  QTest::addColumn<QString>("message");
  QTest::newRow("bad axis") << "+x,+w" << "rotation 2 '+w' is not a body axis";
  QTest::newRow("empty item") << "+x,,+y" << "rotation 2 '' is not a body axis";
  QTest::newRow("empty") << "" << "rotation 1 '' is not a body axis";
}

void TestRotationSequence::rotationsListErrors() {
  QFETCH(QString, list);
  QFETCH(QString, message);
  try {
    rotationsPath(list.toStdString(), SensorSpec::defaults());
    QFAIL("accepted a bad list");
  } catch (const PathError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
  }
}

void TestRotationSequence::unknownPathNamesTheKnownOnes() {
  try {
    namedPath("classic-20", SensorSpec::defaults());
    QFAIL("accepted an unknown path");
  } catch (const PathError& e) {
    QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("classic-19-position")), e.what());
  }
}

void TestRotationSequence::zeroRateIsRejected() {
  SensorSpec spec = SensorSpec::defaults();
  spec.plan.rotationRate = 0.0;
  QVERIFY_EXCEPTION_THROWN(rotationsPath("+x", spec), PathError);
}

void TestRotationSequence::twentyFourDistinctFaceAttitudes() {
  const auto faces = faceAttitudes(0.3);
  int downCount[6] = {};
  for (std::size_t i = 0; i < faces.size(); ++i) {
    // Exactly a face down: one body axis along -Up.
    const Eigen::Vector3d down_b = faces[i].conjugate() * Eigen::Vector3d(0, 0, -1);
    QVERIFY(std::abs(down_b.cwiseAbs().maxCoeff() - 1.0) < 1e-12);
    const SignedAxis d = imucal::downAxis(faces[i]);
    ++downCount[d.axis + (d.sign > 0 ? 0 : 3)];
    for (std::size_t j = 0; j < i; ++j) QVERIFY(angleBetween(faces[i], faces[j]) > 0.1);
  }
  for (int c : downCount) QCOMPARE(c, 4);
}

void TestRotationSequence::downAxis() {
  // Level, z up: -z is down. Turn +90 deg about body +y: body +x goes down... check by
  // the rotation itself rather than by memory.
  const Quaternion level = levelAttitude(0.0);
  QCOMPARE(imucal::downAxis(level), (SignedAxis{2, -1}));
  const Quaternion turned = level * rotationVectorToQuaternion(Eigen::Vector3d(0, 0.5 * units::kPi, 0));
  const Eigen::Vector3d down_b = turned.conjugate() * Eigen::Vector3d(0, 0, -1);
  QVERIFY((down_b - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);
  QCOMPARE(imucal::downAxis(turned), (SignedAxis{0, 1}));
}

void TestRotationSequence::nominalAttitudesFollowTheTurns() {
  SensorSpec spec = SensorSpec::defaults();
  const RotationSequence path = rotationsPath("+x,+x,-z", spec);
  const auto attitudes = nominalAttitudes(path, 30.0 * units::kDeg);
  QCOMPARE(attitudes.size(), std::size_t{4});
  QVERIFY(angleBetween(attitudes[0], levelAttitude(30.0 * units::kDeg)) < 1e-15);
  // z up; +x: y up (-y down); +x again: z down; -z about the vertical: still z down.
  QCOMPARE(imucal::downAxis(attitudes[1]), (SignedAxis{1, -1}));
  QCOMPARE(imucal::downAxis(attitudes[2]), (SignedAxis{2, 1}));
  QCOMPARE(imucal::downAxis(attitudes[3]), (SignedAxis{2, 1}));
  // Body x seen from above after turning 90 deg about body z: a quarter turn in azimuth.
  const Eigen::Vector3d x2 = attitudes[2] * Eigen::Vector3d::UnitX(), x3 = attitudes[3] * Eigen::Vector3d::UnitX();
  QVERIFY(std::abs(x2.head<2>().dot(x3.head<2>())) < 1e-12);
}

void TestRotationSequence::sixPositionPathsVisitEveryFace_data() {
  QTest::addColumn<QString>("name");
  QTest::addColumn<int>("spins");
  QTest::newRow("hand") << "six-position-hand" << 3;
  QTest::newRow("turntable") << "six-position-turntable" << 6;
}

void TestRotationSequence::sixPositionPathsVisitEveryFace() {
  QFETCH(QString, name);
  QFETCH(int, spins);
  const RotationSequence path = namedPath(name.toStdString(), SensorSpec::defaults());
  std::set<std::string> faces;
  for (const Quaternion& q : nominalAttitudes(path, 0.0)) faces.insert(imucal::downAxis(q).name());
  QCOMPARE(faces.size(), std::size_t{6});
  // Each spin turns about the axis that points up at the time (Ferraris), at least 360 deg.
  const auto attitudes = nominalAttitudes(path, 0.0);
  int found = 0;
  for (std::size_t i = 0; i < path.turns.size(); ++i) {
    if (path.turns[i].angle < 350.0 * units::kDeg) continue;
    ++found;
    const Eigen::Vector3d axisUp = attitudes[i] * path.turns[i].axis.vector();
    QVERIFY(std::abs(std::abs(axisUp.z()) - 1.0) < 1e-12);
  }
  QCOMPARE(found, spins);
}

QTEST_GUILESS_MAIN(TestRotationSequence)
#include "test_rotation_sequence.moc"
