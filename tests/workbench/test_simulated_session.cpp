// The simulated session is the same at every speed: the log, the turn times and the
// result bit for bit, whether the samples come 10 s a batch as fast as they go or a few
// at a time paced against the clock. Each turn starts at the sample after the session
// asks for it, so the turns follow the plan's times but for the still detector's lag.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "imucal/model/sensor_spec.h"
#include "workbench/session_controller.h"
#include "workbench/session_folder.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

struct SessionRecord {
  QByteArray log;
  std::vector<double> turnTimes;
  TermVector estimate;
  TermVector sigma;
};

/// Runs the default session on seed 7 at `speed` into `record` (its log empty when it failed).
void runSimulated(const QString& root, double speed, SessionRecord& record) {
  SessionController controller;
  controller.setSessionRoot(root);
  controller.newSession(SensorSpec::defaults());
  QVERIFY(controller.plan());
  QVERIFY(controller.startSimulated(7, speed));
  QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, 120000);
  QFile log(sessionFile(controller.folder(), session_files::kLog));
  if (log.open(QIODevice::ReadOnly)) record.log = log.readAll();
  record.turnTimes = controller.session().rotationTimes();
  record.estimate = controller.result()->run.final.estimate;
  record.sigma = controller.result()->run.final.sigma;
}

}  // namespace

class TestSimulatedSession : public QObject {
  Q_OBJECT

 private slots:
  void sameSessionAtEverySpeed() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // As fast as it goes (10 s batches), then 200 and 50 times real time (a few
    // samples a tick).
    SessionRecord fast;
    runSimulated(dir.filePath(QStringLiteral("fast")), 0.0, fast);
    QVERIFY(!fast.log.isEmpty());
    for (const double speed : {200.0, 50.0}) {
      SessionRecord paced;
      runSimulated(dir.filePath(QStringLiteral("x%1").arg(speed)), speed, paced);
      QVERIFY2(paced.log == fast.log, qPrintable(QStringLiteral("the log at %1x differs").arg(speed)));
      QVERIFY(paced.turnTimes == fast.turnTimes);
      QVERIFY(paced.estimate == fast.estimate);
      QVERIFY(paced.sigma == fast.sigma);
    }
  }

  void turnsStartWhenThePlanSays() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    SessionController controller;
    controller.setSessionRoot(dir.path());
    controller.newSession(SensorSpec::defaults());
    QVERIFY(controller.plan());
    const Plan plan = *controller.session().plan();
    QVERIFY(controller.startSimulated(3, 0.0));
    QTRY_COMPARE_WITH_TIMEOUT(controller.session().state(), SessionState::Results, 120000);
    const std::vector<double>& turns = controller.session().rotationTimes();
    QCOMPARE(turns.size(), plan.steps.size());
    // The still detector sees a turn start late, and the end too: it counts the unit
    // still once its 0.5 s window is quiet, so each dwell begins about 1 s after the turn
    // ends and the steps come that much later than planned. That lag is the same at every
    // step (it was 10 s, a batch, when a turn waited for the end of a batch).
    QVERIFY(turns.front() - plan.steps.front().start > 0.0 && turns.front() - plan.steps.front().start < 1.0);
    std::vector<double> lags;
    for (std::size_t k = 1; k < turns.size(); ++k)
      lags.push_back((turns[k] - turns[k - 1]) - (plan.steps[k].start - plan.steps[k - 1].start));
    const auto [least, most] = std::minmax_element(lags.begin(), lags.end());
    qInfo("each step %.2f to %.2f s later than planned", *least, *most);
    QVERIFY(*least > 0.0 && *most < 1.2);
    QVERIFY(*most - *least < 0.1);
  }
};

QTEST_GUILESS_MAIN(TestSimulatedSession)
#include "test_simulated_session.moc"
