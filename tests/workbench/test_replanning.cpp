// Re-planning during a session (issue 14, item 3): the simulated operator turns the
// wrong way once, and the session plans the rest from the live filter's covariance and
// the face the unit is on, without asking for an undo; the plan it ends on predicts the
// filter's sigma within 1 %. The same after every step, at any speed; and at the end,
// extra turns are offered when a term is below its target, and made in the same session.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/plan/plan_target.h"
#include "workbench/session_controller.h"
#include "workbench/session_folder.h"
#include "workbench/simulated_source.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

constexpr int kSessionTimeoutMs = 180000;

double worstRelativeDifference(const TermVector& a, const TermVector& b, int n) {
  return (a.head(n).cwiseQuotient(b.head(n)) - TermVector::Ones().head(n)).cwiseAbs().maxCoeff();
}

/// A turn about another axis than step `index`'s that puts another face down.
SignedAxis wrongAxisFor(const Plan& plan, std::size_t index, double heading) {
  const Quaternion before = nominalAttitudes(plan.sequence, heading)[index];
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {1, -1}) {
      const SignedAxis a{axis, sign};
      if (downAxis(attitudeAfterTurn(before, a, plan.steps[index].turn.angle)) != plan.steps[index].downAfter)
        return a;
    }
  return plan.steps[index].turn.axis;
}

struct Outcome {
  Plan plan;  ///< the session's plan at its end
  TermVector sigma, observability;  ///< the filter's at the end
  QByteArray log, planFile;
  bool sawWrongFace = false;
};

/// Runs Table 1 on seed 11 at `speed`, the operator turning step `wrongStep` (if >= 0)
/// about another axis, with `policy`.
void runSession(const QString& root, double speed, int wrongStep, const ReplanPolicy& policy, Outcome& out) {
  const SensorSpec spec = SensorSpec::defaults();
  SessionController controller;
  controller.setSessionRoot(root);
  controller.setReplanPolicy(policy);
  controller.newSession(spec);
  QVERIFY(controller.plan());
  auto source = std::make_unique<SimulatedSource>(spec, 11, speed);
  if (wrongStep >= 0)
    source->makeWrongTurn(wrongStep, wrongAxisFor(*controller.session().plan(), std::size_t(wrongStep),
                                                  spec.site.heading));
  const ErrorTerms truth = source->truth();
  QObject::connect(&controller.session(), &Session::guidanceChanged, [&out](const Guidance& g) {
    if (g.cue == Guidance::Cue::WrongFace) out.sawWrongFace = true;
  });
  QVERIFY(controller.start(std::move(source), truth));
  QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, kSessionTimeoutMs);
  out.plan = *controller.session().plan();
  out.sigma = controller.result()->run.final.sigma;
  out.observability = controller.result()->run.final.observability;
  QFile log(sessionFile(controller.folder(), session_files::kLog));
  QVERIFY(log.open(QIODevice::ReadOnly));
  out.log = log.readAll();
  QFile planFile(sessionFile(controller.folder(), session_files::kPlan));
  QVERIFY(planFile.open(QIODevice::ReadOnly));
  out.planFile = planFile.readAll();
}

ReplanPolicy onWrongFace() {
  ReplanPolicy p;
  p.wrongFace = true;
  return p;
}

}  // namespace

class TestReplanning : public QObject {
  Q_OBJECT

 private slots:
  void oneWrongTurnReachesTheTargetWithoutUndo_data() {
    QTest::addColumn<bool>("everyStep");
    QTest::newRow("on the wrong face") << false;
    QTest::newRow("after every step") << true;
  }

  void oneWrongTurnReachesTheTargetWithoutUndo() {
    QFETCH(bool, everyStep);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const SensorSpec spec = SensorSpec::defaults();
    const Plan planned = planPath(spec);
    constexpr int kWrong = 2;
    ReplanPolicy policy = onWrongFace();
    policy.afterEachStep = everyStep;
    Outcome out;
    runSession(dir.path(), 0.0, kWrong, policy, out);
    if (QTest::currentTestFailed()) return;
    // No undo was asked for: the turn as made is the plan's step 3, the rest re-planned.
    QVERIFY(!out.sawWrongFace);
    QCOMPARE(out.plan.steps[kWrong].turn.axis, wrongAxisFor(planned, kWrong, spec.site.heading));
    QVERIFY(!out.plan.steps[kWrong].replanned);
    for (std::size_t i = kWrong + 1; i < out.plan.steps.size(); ++i) QVERIFY(out.plan.steps[i].replanned);
    QVERIFY(out.planFile.contains("\"replanned\": true"));
    QCOMPARE(QString::fromStdString(out.plan.termination), QStringLiteral("target"));
    qInfo("planned %zu turns, %.0f s; with the wrong turn %zu turns, %.0f s", planned.steps.size(),
          planned.totalTime, out.plan.steps.size(), out.plan.totalTime);
    // The plan it ended on predicts the filter: every sigma within 1 %, and so the
    // filter reaches the target within that.
    const double worst = worstRelativeDifference(out.sigma, out.plan.finalSigma, spec.termCount());
    qInfo("worst sigma against the plan's prediction: %.2f %%", 100.0 * worst);
    QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
    const TermVector required = PlanTarget(spec).degree();
    for (int i = 0; i < spec.termCount(); ++i)
      QVERIFY2(out.observability(i) >= 0.99 * required(i), kTermNames[std::size_t(i)].data());
  }

  void aReplannedSessionIsTheSameAtEverySpeed() {
    // The plan starts from the filter's covariance at a sample time, and the unit rests
    // until the plan came and Session::kReplanSettle passed: the same log as fast as it
    // goes and paced.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Outcome fast, paced;
    runSession(dir.filePath(QStringLiteral("fast")), 0.0, 1, onWrongFace(), fast);
    runSession(dir.filePath(QStringLiteral("paced")), 100.0, 1, onWrongFace(), paced);
    QVERIFY(!fast.log.isEmpty());
    QVERIFY(fast.log == paced.log);
    QVERIFY(fast.sigma == paced.sigma);
  }

  void extraTurnsAreOfferedAndMade_data() {
    QTest::addColumn<bool>("ask");
    QTest::addColumn<bool>("accept");
    QTest::newRow("made without asking") << false << true;
    QTest::newRow("asked, made") << true << true;
    QTest::newRow("asked, declined") << true << false;
  }

  void extraTurnsAreOfferedAndMade() {
    // The first five turns of the greedy plan fall short of Table 1's target: at the end
    // of their final still the session offers the turns that reach it.
    QFETCH(bool, ask);
    QFETCH(bool, accept);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const SensorSpec spec = SensorSpec::defaults();
    RotationSequence shortPath = planPath(spec).sequence;
    shortPath.turns.resize(5);
    SessionController controller;
    controller.setSessionRoot(dir.path());
    ReplanPolicy policy;
    policy.extraTurns = true;
    policy.askBeforeExtraTurns = ask;
    controller.setReplanPolicy(policy);
    controller.newSession(spec);
    controller.session().setPlan(planOfPath(shortPath, spec.site.heading));
    std::optional<Plan> offer;
    QObject::connect(&controller.session(), &Session::stateChanged, [&](SessionState state) {
      if (state != SessionState::ExtraTurnsOffered) return;
      offer = controller.session().offeredPlan();
    });
    QVERIFY(controller.startSimulated(5, 0.0));
    if (ask) {
      QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::ExtraTurnsOffered, kSessionTimeoutMs);
      QCOMPARE(controller.session().guidance().cue, Guidance::Cue::ExtraTurns);
      QVERIFY(controller.session().guidance().instruction.contains(QStringLiteral("extra turns: ")));
      if (accept)
        controller.acceptExtraTurns();
      else
        controller.declineExtraTurns();
    }
    QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, kSessionTimeoutMs);
    QVERIFY(offer.has_value());
    QVERIFY(offer->steps.size() > shortPath.turns.size());
    QCOMPARE(QString::fromStdString(offer->termination), QStringLiteral("target"));
    const CalibrationRun& run = controller.result()->run;
    const TermVector required = PlanTarget(spec).degree();
    int below = 0;
    for (int i = 0; i < spec.termCount(); ++i) below += run.final.observability(i) < 0.99 * required(i) ? 1 : 0;
    if (!accept) {
      QCOMPARE(controller.session().plan()->steps.size(), shortPath.turns.size());
      QVERIFY(below > 0);
      return;
    }
    QCOMPARE(controller.session().plan()->steps.size(), offer->steps.size());
    QCOMPARE(below, 0);
    // The offer predicts the filter (the simulated unit makes no data while the
    // operator answers).
    const double worst = worstRelativeDifference(run.final.sigma, offer->finalSigma, spec.termCount());
    qInfo("%zu extra turns; worst sigma against the offer's prediction: %.2f %%",
          offer->steps.size() - shortPath.turns.size(), 100.0 * worst);
    QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
  }
};

QTEST_GUILESS_MAIN(TestReplanning)
#include "test_replanning.moc"
