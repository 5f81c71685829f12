// The path a log's unit took (log_path.h): on a simulated session the turns of its plan
// and the analysis of that plan; on the real Ferraris session the start that
// `imucal calibrate` finds, the three full turns and the faces of its section list; on
// the MPU-6050's free poses the turns between holds and poses on no face.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>
#include <cmath>

#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/plan/log_path.h"
#include "simulation_support.h"
#include "shared_data.h"

using namespace imucal;

namespace {

const std::string kFerrarisLog = IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session.csv";
const QString kFerrarisList = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session_list.json");
const std::string kFerrarisSpec = IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json";
const std::string kMpuLog = IMUCAL_SHARED_DATA_DIR "/mpu6050-free-poses/example_data_calibration.csv";
const std::string kMpuSpec = IMUCAL_TEST_DATA_DIR "/mpu6050-session-spec.json";
constexpr double kFerrarisRate = 102.4;

double degrees(double rad) { return rad / units::kDeg; }

/// The motion under way at time t; null when the unit rests.
const LogMotion* motionAt(const LogPath& path, double t) {
  for (const LogMotion& m : path.motions)
    if (t >= m.start && t <= m.end) return &m;
  return nullptr;
}

}  // namespace

class TestLogPath : public QObject {
  Q_OBJECT

 private slots:
  void aSimulatedSessionGivesItsPlansTurnsAndPrediction() {
    // Table 1 with 8 s still after each turn along its plan, noise-free but with the true
    // errors: the path found has the plan's turns, faces and times, and its analysis the
    // plan's prediction.
    SensorSpec spec = testing::presetSpec("mems-paper-table1.json");
    spec.plan.dwell = 8.0;
    const Plan plan = planPath(spec);
    const std::vector<ImuSample> log =
        testing::simulateSession(spec, plan.sequence, drawTrueErrors(spec, 3), 3, false);
    const LogPath path = logPath(log, spec);
    QCOMPARE(path.startTime, log.front().t);
    QCOMPARE(path.motions.size(), plan.steps.size());
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
      const LogMotion& m = path.motions[i];
      const PlannedStep& step = plan.steps[i];
      QVERIFY2(m.aboutBodyAxis() && m.nearestAxis == step.turn.axis, qPrintable(QString::number(i)));
      QVERIFY2(std::abs(degrees(m.angle) - 90.0) < 2.0, qPrintable(QString::number(degrees(m.angle))));
      QVERIFY(m.onFace);
      QCOMPARE(m.downAfter, step.downAfter);
      // The still detector's hold and release move the ends by a second or two.
      QVERIFY2(std::abs(m.start - log.front().t - step.start) < 2.0, qPrintable(QString::number(m.start)));
    }
    const PathAnalysis planned = analyzePath(plan.sequence, spec);
    const LogPathAnalysis found = analyzeLogPath(path, spec);
    double worst = 0.0;
    for (int term = 0; term < spec.termCount(); ++term) {
      const double ratio = found.end.sigma(term) / planned.sigma(term);
      worst = std::max(worst, std::abs(ratio - 1.0));
      QVERIFY2(std::abs(ratio - 1.0) < 0.02, qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(kTermNames[term].data())).arg(ratio)));
    }
    qInfo("the log's path against its plan: every sigma within %.2f %%", 100.0 * worst);
    QCOMPARE(found.afterMotion.size(), path.motions.size());
    QCOMPARE(found.curve.times.front(), path.startTime);
    QCOMPARE(found.curve.times.back(), path.endTime);
    const Plan asPlan = planOfLogPath(path, found, spec);
    QCOMPARE(asPlan.steps.size(), path.motions.size());
    QCOMPARE(asPlan.totalTime, path.duration());
    QCOMPARE(asPlan.termination, std::string("log"));
  }

  void theFerrarisSessionStartsWhereCalibrateDoesAndHasItsThreeFullTurns() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    const SensorSpec spec = io::readSensorSpec(kFerrarisSpec);
    const io::ImuLog log = io::readImuLog(kFerrarisLog, spec);
    const LogPath path = logPath(log.samples, spec);
    // The same start as the calibration's (no --start to type).
    QCOMPARE(path.startTime, log.samples[filterStartIndex(log.samples, spec)].t);
    QVERIFY2(path.startTime > 3.0 && path.startTime < 4.5, qPrintable(QString::number(path.startTime)));
    // The section list's turns x_rot, y_rot, z_rot: each inside one motion of about 360
    // deg about that axis.
    QFile file(kFerrarisList);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject sections = QJsonDocument::fromJson(file.readAll()).object();
    const char* turns[] = {"x_rot", "y_rot", "z_rot"};
    for (int axis = 0; axis < 3; ++axis) {
      const QJsonObject range = sections.value(QLatin1String(turns[axis])).toObject();
      const double middle =
          0.5 * (range.value(QStringLiteral("start")).toInt() + range.value(QStringLiteral("end")).toInt()) /
          kFerrarisRate;
      const LogMotion* m = motionAt(path, middle);
      QVERIFY2(m, turns[axis]);
      QVERIFY2(m->aboutBodyAxis() && m->nearestAxis.axis == axis, turns[axis]);
      QVERIFY2(std::abs(degrees(m->angle) - 360.0) < 20.0, qPrintable(QString::number(degrees(m->angle))));
    }
    // The poses of the list lie on their faces: x_a is x down.
    const QJsonObject xDown = sections.value(QStringLiteral("x_a")).toObject();
    const double t = 0.5 * (xDown.value(QStringLiteral("start")).toInt() + xDown.value(QStringLiteral("end")).toInt()) /
                     kFerrarisRate;
    const auto before = std::find_if(path.motions.rbegin(), path.motions.rend(),
                                     [&](const LogMotion& m) { return m.end <= t; });
    QVERIFY(before != path.motions.rend());
    QCOMPARE(before->downAfter, (SignedAxis{0, 1}));
    QVERIFY(before->onFace);
  }

  void theMpuFreePosesAreTurnsBetweenHoldsOnNoFace() {
    IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    const SensorSpec spec = io::readSensorSpec(kMpuSpec);
    const io::ImuLog log = io::readImuLog(kMpuLog, spec);
    const LogPath path = logPath(log.samples, spec);
    QCOMPARE(path.startTime, log.samples.front().t);  // 36.5 s at rest from the first sample
    QVERIFY2(path.initialStill > 35.0, qPrintable(QString::number(path.initialStill)));
    // Nine orientations held for 2-4 s after the start (the data's README).
    QCOMPARE(path.motions.size(), std::size_t(9));
    int free = 0;
    for (const LogMotion& m : path.motions) {
      free += m.onFace ? 0 : 1;
      QVERIFY2(m.rest >= kLogPoseMinimum, qPrintable(QString::number(m.rest)));
    }
    QVERIFY2(free >= 1, "free poses are on no face");
  }

  void aLogWithoutAStartStillIsRefused() {
    SensorSpec spec = testing::presetSpec("mems-paper-table1.json");
    spec.plan.initialStill = 3.0;  // shorter than filter.start_still_s
    const RotationSequence path = rotationsPath("+x,+y", spec);
    RotationSequence shortStart = path;
    shortStart.initialStill = 3.0;
    for (Turn& turn : shortStart.turns) turn.dwell = 3.0;
    shortStart.finalStill = 3.0;
    const std::vector<ImuSample> log = testing::simulateSession(spec, shortStart, ErrorTerms{}, 1, false);
    try {
      logPath(log, spec);
      QFAIL("a log without a still period of filter.start_still_s has no path");
    } catch (const CalibrationInputError& e) {
      QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("filter.start_still_s")), e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TestLogPath)
#include "test_log_path.moc"
