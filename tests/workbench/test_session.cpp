// The session state machine on scripted motion: the countdown of a still period, a still
// period started again after a bump, the turn asked for, a wrong face and its recovery,
// progress to the end; and, re-planning, a wrong face taken as made.
#include <QSignalSpy>
#include <QtTest>

#include "imucal/sim/imu_simulator.h"
#include "imucal/model/units.h"
#include "workbench/session.h"
#include "workbench/session_folder.h"
#include "workbench/workbench_types.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

/// A plan of two turns (+x, then +y) with 60 s still at the start and 20 s at the end.
Plan twoTurnPlan(const SensorSpec& spec) {
  RotationSequence seq;
  seq.initialStill = 60.0;
  seq.finalStill = 20.0;
  for (int axis : {0, 1}) seq.turns.push_back(Turn{SignedAxis{axis, 1}, 90.0 * units::kDeg, 9.0 * units::kDeg, 5.0});
  return planOfPath(seq, spec.site.heading);
}

/// Error-free samples along a trajectory from t0 to t1 (s), times offset by `offset`.
std::vector<ImuSample> samplesOf(const Trajectory& trajectory, double rate, double t0, double t1) {
  std::vector<ImuSample> out;
  for (long k = std::lround(t0 * rate); k <= std::lround(t1 * rate); ++k) out.push_back(idealImuSample(trajectory, static_cast<double>(k) / rate));
  return out;
}

}  // namespace

class TestSession : public QObject {
  Q_OBJECT

 private:
  SensorSpec spec_ = SensorSpec::defaults();

 private slots:
  void initTestCase() { registerWorkbenchTypes(); }

  void guidesThroughAScriptedSession() {
    Session session;
    session.setSpec(spec_);
    const Plan plan = twoTurnPlan(spec_);
    QCOMPARE(QString::fromStdString(plan.steps[0].downAfter.name()), QStringLiteral("-y"));
    session.setPlan(plan);
    QCOMPARE(session.state(), SessionState::Planned);
    QCOMPARE(session.guidance().instruction, QStringLiteral("place the unit with -z down, then start"));
    QSignalSpy turns(&session, &Session::turnRequested);
    session.start();

    // The operator's script: still 30 s, a bump of 5 deg about x and back (2 s), still
    // 61 s, then a turn about -x (the wrong way: +y down instead of -y), then +180 deg
    // about x onto the expected face, the +y turn, the final still.
    const double rate = spec_.sampleRate;
    Trajectory script(siteOf(spec_), levelAttitude(spec_.site.heading));
    script.addStill(30.0);
    script.addTurn(Eigen::Vector3d::UnitX(), 5.0 * units::kDeg, 1.0, nominalTurnProfile(1.0));
    script.addTurn(-Eigen::Vector3d::UnitX(), 5.0 * units::kDeg, 1.0, nominalTurnProfile(1.0));
    script.addStill(61.0);  // until 93 s
    script.addTurn(-Eigen::Vector3d::UnitX(), 90.0 * units::kDeg, 10.0, nominalTurnProfile(10.0));
    script.addStill(5.0);   // until 108 s
    script.addTurn(Eigen::Vector3d::UnitX(), 180.0 * units::kDeg, 20.0, nominalTurnProfile(20.0));
    script.addStill(8.0);   // until 136 s
    script.addTurn(Eigen::Vector3d::UnitY(), 90.0 * units::kDeg, 10.0, nominalTurnProfile(10.0));
    script.addStill(30.0);  // until 176 s

    session.process(samplesOf(script, rate, 0.0, 23.0));
    QCOMPARE(session.state(), SessionState::InitialStill);
    QCOMPARE(session.guidance().instruction, QStringLiteral("hold still 37 s"));
    QCOMPARE(session.guidance().cue, Guidance::Cue::HoldStill);
    const double progressAt23 = session.guidance().progress;
    QVERIFY(std::abs(progressAt23 - 23.0 / 110.0) < 0.005);  // 23 s of the plan's 110 s

    session.process(samplesOf(script, rate, 23.01, 31.0));  // in the bump
    QCOMPARE(session.guidance().cue, Guidance::Cue::MovedRestart);
    QCOMPARE(session.guidance().instruction,
             QStringLiteral("moved during the still period: hold still, it starts again"));
    QCOMPARE(session.guidance().stillRestarts, 1);

    // Still again from 32 s: 60 s more, so at 55 s, 37 s are left (23 s into it).
    session.process(samplesOf(script, rate, 31.01, 55.0));
    QCOMPARE(session.state(), SessionState::InitialStill);
    QCOMPARE(session.guidance().instruction, QStringLiteral("hold still 37 s"));
    QVERIFY(session.guidance().progress < progressAt23 + 0.01);  // the period started again

    session.process(samplesOf(script, rate, 55.01, 92.5));
    QCOMPARE(session.state(), SessionState::Rotate);
    QCOMPARE(turns.count(), 1);
    QCOMPARE(session.guidance().instruction, QStringLiteral("rotate +90° about +x"));
    QCOMPARE(session.guidance().step, 1);

    session.process(samplesOf(script, rate, 92.51, 107.0));  // turned about -x: +y down
    QCOMPARE(session.state(), SessionState::CheckFace);
    QCOMPARE(session.guidance().cue, Guidance::Cue::WrongFace);
    QCOMPARE(session.guidance().instruction, QStringLiteral("wrong face: expected -y down"));
    QCOMPARE(session.rotationTimes().size(), std::size_t(1));

    session.process(samplesOf(script, rate, 107.01, 135.0));  // +180 about x: -y down
    QCOMPARE(session.state(), SessionState::Rotate);
    QCOMPARE(session.guidance().step, 2);
    QCOMPARE(session.guidance().instruction, QStringLiteral("rotate +90° about +y"));
    QCOMPARE(turns.count(), 2);

    session.process(samplesOf(script, rate, 135.01, 150.0));  // +y turn, then the 5 s dwell
    QCOMPARE(session.state(), SessionState::Dwell);
    session.process(samplesOf(script, rate, 150.01, 156.0));  // the final still from ~151 s
    QCOMPARE(session.state(), SessionState::FinalStill);
    QCOMPARE(session.guidance().instruction, QStringLiteral("hold still 15 s"));

    session.process(samplesOf(script, rate, 156.01, 176.0));
    QCOMPARE(session.state(), SessionState::Finishing);
    QCOMPARE(session.guidance().progress, 1.0);
    // One per step: the turn onto the right face after the wrong one belongs to step 1.
    QCOMPARE(session.rotationTimes().size(), std::size_t(2));
  }

  void aWrongFaceIsTakenAsMadeAndPlannedFrom_data() {
    QTest::addColumn<bool>("planComes");
    QTest::newRow("a plan comes") << true;
    QTest::newRow("no plan can be made") << false;
  }

  void aWrongFaceIsTakenAsMadeAndPlannedFrom() {
    // With re-planning on, a turn about -x where +x was planned is taken as made: no
    // undo; the session asks for a plan from +y down and rests until it comes and 2 s
    // (the dwell here) passed; without one it goes on with the planned +y turn.
    QFETCH(bool, planComes);
    Session session;
    session.setSpec(spec_);
    session.setPlan(twoTurnPlan(spec_));
    ReplanPolicy policy;
    policy.wrongFace = true;
    session.setReplanPolicy(policy);
    QSignalSpy requests(&session, &Session::replanNeeded);
    QSignalSpy turns(&session, &Session::turnRequested);
    session.start();
    const double rate = spec_.sampleRate;
    Trajectory script(siteOf(spec_), levelAttitude(spec_.site.heading));
    script.addStill(61.0);
    script.addTurn(-Eigen::Vector3d::UnitX(), 90.0 * units::kDeg, 10.0, nominalTurnProfile(10.0));
    script.addStill(40.0);  // until 111 s
    session.process(samplesOf(script, rate, 0.0, 75.0));
    QCOMPARE(session.state(), SessionState::Dwell);
    QCOMPARE(requests.count(), 1);
    const auto request = qvariant_cast<ReplanRequest>(requests.front().front());
    QCOMPARE(request.made.size(), std::size_t(1));
    QCOMPARE(request.made[0].turn.axis, (SignedAxis{0, -1}));
    QCOMPARE(QString::fromStdString(downAxis(request.attitude).name()), QStringLiteral("+y"));
    QVERIFY(request.stillUntil >= request.at + Session::kReplanSettle);
    // Until the plan comes: the made turn, then the planned +y turn from the new face.
    QCOMPARE(session.plan()->steps.size(), std::size_t(2));
    QCOMPARE(session.plan()->steps[1].turn.axis, (SignedAxis{1, 1}));
    QCOMPARE(session.guidance().instruction, QStringLiteral("hold still: planning the next turns from here"));
    // It takes no sample past stillUntil before the plan comes.
    const std::vector<ImuSample> later = samplesOf(script, rate, 75.01, 90.0);
    const std::size_t used = session.process(later);
    QVERIFY(used < later.size());
    QVERIFY(session.waitsForPlan());
    QVERIFY(std::abs(session.time() - request.stillUntil) < 1.0 / rate + 1e-9);
    QCOMPARE(session.process(later), std::size_t(0));
    QCOMPARE(turns.count(), 1);
    if (planComes) {
      Plan plan = *session.plan();
      plan.steps.resize(1);
      PlannedStep next;
      next.turn = Turn{SignedAxis{2, 1}, 90.0 * units::kDeg, 9.0 * units::kDeg, 5.0};
      next.replanned = true;
      plan.steps.push_back(next);
      session.replan(plan);
    } else {
      session.replanFailed();
    }
    session.process(later);  // the turn is asked for at once (or at the next sample)
    QCOMPARE(session.state(), SessionState::Rotate);
    QCOMPARE(turns.count(), 2);
    QCOMPARE(session.guidance().instruction,
             planComes ? QStringLiteral("rotate +90° about +z") : QStringLiteral("rotate +90° about +y"));
    QVERIFY(!session.pendingReplan());
  }

  void ignoresSamplesUnlessRunning() {
    Session session;
    session.setSpec(spec_);
    Trajectory still(siteOf(spec_), levelAttitude(0.0));
    still.addStill(10.0);
    session.process(samplesOf(still, spec_.sampleRate, 0.0, 10.0));
    QCOMPARE(session.state(), SessionState::SetUp);
    session.setPlan(twoTurnPlan(spec_));
    session.start();
    session.stop();
    session.process(samplesOf(still, spec_.sampleRate, 0.0, 10.0));
    QCOMPARE(session.state(), SessionState::Stopped);
  }
};

QTEST_GUILESS_MAIN(TestSession)
#include "test_session.moc"
