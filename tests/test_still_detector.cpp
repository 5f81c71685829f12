// Still detection with hysteresis on simulated sessions (truth known) and on the real
// Ferraris session (its published still sections).
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "imucal/sim/imu_simulator.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/signal/still_detector.h"
#include "imucal/model/units.h"
#include "shared_data.h"

using namespace imucal;

class TestStillDetector : public QObject {
  Q_OBJECT
 private slots:
  void findsEveryStillPeriodOfASimulatedSession_data();
  void findsEveryStillPeriodOfASimulatedSession();
  void briefPauseIsNotAPose();
  void spikeLeavesNoTrace();
  void findsTheStillSectionsOfTheRealSession();
};

void TestStillDetector::findsEveryStillPeriodOfASimulatedSession_data() {
  QTest::addColumn<bool>("hand");
  QTest::newRow("turntable-like, 3 deg/s, 100 Hz") << false;
  QTest::newRow("hand, 30 deg/s, 400 Hz") << true;
}

void TestStillDetector::findsEveryStillPeriodOfASimulatedSession() {
  QFETCH(bool, hand);
  SensorSpec spec = SensorSpec::defaults();
  if (hand) {
    spec.sampleRate = 400.0;
    spec.plan.rotationRate = 30.0 * units::kDeg;
    spec.handMotion.axisError = 3.0 * units::kDeg;
    spec.handMotion.rateUnevenness = 0.3;
    spec.handMotion.leverArm = Eigen::Vector3d(0.05, 0.03, 0.02);
  }
  spec.plan.dwell = 10.0;
  const RotationSequence seq = rotationsPath("+x,+y,-z,+y,-x,+z", spec);
  const Trajectory trajectory = buildTrajectory(seq, spec, 2);
  SimulationOptions options;
  options.seed = 2;
  const std::vector<ImuSample> samples =
      ImuSimulator(trajectory, spec, drawTrueErrors(spec, 2), options).remaining();
  const StillDetectorConfig config = StillDetectorConfig::forSpec(spec);
  const auto periods = findStillPeriods(samples, config, spec.sampleRate, 5.0);

  std::vector<const TrajectorySegment*> stills;
  for (const TrajectorySegment& s : trajectory.segments())
    if (s.angle == 0.0) stills.push_back(&s);
  QCOMPARE(periods.size(), stills.size());
  for (std::size_t i = 0; i < periods.size(); ++i) {
    // Found where the true still period is, to within the window: the slow end of a
    // turn's ramp already looks still.
    const double t0 = stills[i]->t0, t1 = t0 + stills[i]->duration;
    QVERIFY2(periods[i].startTime >= t0 - config.window && periods[i].startTime <= t0 + 1.0,
             qPrintable(QStringLiteral("start %1 vs %2").arg(periods[i].startTime).arg(t0)));
    QVERIFY2(periods[i].endTime <= t1 + 1e-9 && periods[i].endTime >= t1 - 1.0,
             qPrintable(QStringLiteral("end %1 vs %2").arg(periods[i].endTime).arg(t1)));
  }
}

void TestStillDetector::briefPauseIsNotAPose() {
  // A pause shorter than the hold time between two hand turns (30 deg/s) is not a
  // still period, and the detector does not flicker while the unit turns.
  SensorSpec spec = SensorSpec::defaults();
  Trajectory t(siteOf(spec), levelAttitude(0.0));
  t.addStill(5.0);
  t.addTurn(Eigen::Vector3d::UnitX(), 0.5 * units::kPi, 3.0);
  t.addStill(0.8);
  t.addTurn(Eigen::Vector3d::UnitX(), 0.5 * units::kPi, 3.0);
  t.addStill(5.0);
  const auto samples = ImuSimulator(t, spec, {}, SimulationOptions{}).remaining();
  const auto periods = findStillPeriods(samples, StillDetectorConfig::forSpec(spec), spec.sampleRate, 0.0);
  QCOMPARE(int(periods.size()), 2);
  QVERIFY(periods[0].endTime < 5.0 + 1e-9);
  QVERIFY(periods[1].startTime > 6.8 - StillDetectorConfig::forSpec(spec).window);
}

void TestStillDetector::spikeLeavesNoTrace() {
  // One sample of 1e8 rad/s and m/s^2 in a still (a corrupted line): once it has left the
  // window the unit is still again after the hold time, and the window's mean force is
  // the still's. A running sum of squares alone would keep 1e-16 of its 1e16 (rad/s)^2,
  // a spread of 1 rad/s, for ever.
  SensorSpec spec = SensorSpec::defaults();
  Trajectory t(siteOf(spec), levelAttitude(0.0));
  t.addStill(20.0);
  auto samples = ImuSimulator(t, spec, {}, SimulationOptions{}).remaining();
  const StillDetectorConfig config = StillDetectorConfig::forSpec(spec);
  StillDetector detector(config, spec.sampleRate);
  const std::size_t spike = samples.size() / 4;
  samples[spike].gyro.setConstant(1e8);
  samples[spike].accel.setConstant(1e8);
  const double stillAgain = samples[spike].t + config.window + config.holdTime + 0.05;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples) {
    const bool still = detector.push(s);
    if (s.t > samples[spike].t && s.t < samples[spike].t + config.window - 0.05) QVERIFY(!still);
    if (s.t > stillAgain) QVERIFY2(still, qPrintable(QStringLiteral("not still at %1 s").arg(s.t)));
    force = detector.meanAccel();
  }
  QVERIFY((force - samples.back().accel).norm() < 0.01);
}

void TestStillDetector::findsTheStillSectionsOfTheRealSession() {
  IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
  const QString dir = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/");
  const SensorSpec spec = io::readSensorSpec(IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json");
  const io::ImuLog log = io::readImuLog(QString(dir + QStringLiteral("example_ferraris_session.csv")).toStdString(), spec);
  QFile listFile(dir + QStringLiteral("example_ferraris_session_list.json"));
  QVERIFY(listFile.open(QIODevice::ReadOnly));
  const QJsonObject sections = QJsonDocument::fromJson(listFile.readAll()).object();
  const auto periods = findStillPeriods(log.samples, StillDetectorConfig::forSpec(spec), spec.sampleRate, 2.0);
  for (const QString& pose : {QStringLiteral("x_p"), QStringLiteral("x_a"), QStringLiteral("y_p"),
                              QStringLiteral("y_a"), QStringLiteral("z_p"), QStringLiteral("z_a")}) {
    const auto first = std::size_t(sections[pose].toObject()[QStringLiteral("start")].toInt());
    const auto last = std::size_t(sections[pose].toObject()[QStringLiteral("end")].toInt());
    // Most of the published section lies in one detected still period.
    std::size_t best = 0;
    for (const StillPeriod& p : periods) {
      const std::size_t lo = std::max(first, p.first), hi = std::min(last, p.last);
      if (hi > lo) best = std::max(best, hi - lo);
    }
    QVERIFY2(double(best) >= 0.8 * double(last - first),
             qPrintable(QStringLiteral("%1: %2 of %3 samples").arg(pose).arg(best).arg(last - first)));
  }
  // No detected still period lies inside one of the 360 deg turns.
  for (const QString& turn : {QStringLiteral("x_rot"), QStringLiteral("y_rot"), QStringLiteral("z_rot")}) {
    const auto first = std::size_t(sections[turn].toObject()[QStringLiteral("start")].toInt());
    const auto last = std::size_t(sections[turn].toObject()[QStringLiteral("end")].toInt());
    for (const StillPeriod& p : periods) QVERIFY(p.last < first + 20 || p.first > last - 20);
  }
}

QTEST_GUILESS_MAIN(TestStillDetector)
#include "test_still_detector.moc"
