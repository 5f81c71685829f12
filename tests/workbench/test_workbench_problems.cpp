// What the window says when something is wrong, offscreen: no plan while a spec field
// is invalid (and the message names it), a plan that cannot reach its target shown as
// failed with its weakest terms, a problem message that stays until dismissed or a
// later success, a question before a running session is quit or stopped, and a stopped
// session's partial result.
#include <QAction>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include "workbench/main_window.h"
#include "window_support.h"
#include "workbench/problem_bar.h"
#include "workbench/session_folder.h"
#include "workbench/source_panel.h"

using namespace imucal;
using namespace imucal::workbench;


class TestWorkbenchProblems : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    settingsDir_ = std::make_unique<QTemporaryDir>();
    settings_ = std::make_unique<QSettings>(settingsDir_->filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    window_ = std::make_unique<MainWindow>(*settings_);
    window_->show();
  }
  void cleanup() {
    window_.reset();
    settings_.reset();
    settingsDir_.reset();
  }

  void anInvalidFieldGivesNoPlan() {
    MainWindow& window = *window_;
    typeInto(window, QStringLiteral("plan.rotation_rate_deg_s"), QStringLiteral("20 deg/s"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY(!window.controller().session().plan());
    const QString problem = window.problem();
    QVERIFY2(problem.contains(QStringLiteral("cannot plan")) && problem.contains(QStringLiteral("Rotation rate")),
             qPrintable(problem));
    // Corrected, the plan comes and the message goes.
    typeInto(window, QStringLiteral("plan.rotation_rate_deg_s"), QStringLiteral("20"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY(window.controller().session().plan());
    QVERIFY2(window.problem().isEmpty(), qPrintable(window.problem()));
  }

  void aPlanShortOfItsTargetIsShownAsFailed() {
    // The g-for-mg slip: an accelerometer bias of 0.002 mg, a prior the plan
    // cannot improve on ten times.
    MainWindow& window = *window_;
    typeInto(window, QStringLiteral("accel.bias_mg"), QStringLiteral("0.002"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY(window.controller().session().plan());
    const QString problem = window.problem();
    QVERIFY2(problem.startsWith(QStringLiteral("Plan failed")) && problem.contains(QStringLiteral("Ba")),
             qPrintable(problem));
  }

  void quitAndStopAskWhileRunning() {
    MainWindow& window = *window_;
    window.controller().setSessionRoot(settingsDir_->filePath(QStringLiteral("sessions")));
    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Simulated;
    choice.seed = 1;
    choice.speed = 1.0;  // real time: still running when asked
    window.sourcePanel().setChoice(choice);
    QStringList asked;
    bool answer = false;
    window.setConfirmation([&](const QString& question) {
      asked << question;
      return answer;
    });
    window.setQuitQuestion([&](const QString& question) {
      asked << question;
      return answer ? MainWindow::QuitAnswer::Discard : MainWindow::QuitAnswer::Cancel;
    });
    window.close();  // not running: no question
    QVERIFY(asked.isEmpty());
    window.show();
    window.action(MainWindow::Action::Start)->trigger();
    QVERIFY(window.controller().session().isRunning());
    window.close();
    QCOMPARE(asked.size(), 1);
    QVERIFY(window.isVisible() && window.controller().session().isRunning());  // "no" keeps it
    window.action(MainWindow::Action::Stop)->trigger();
    QCOMPARE(asked.size(), 2);
    QVERIFY(window.controller().session().isRunning());
    answer = true;
    window.action(MainWindow::Action::Stop)->trigger();
    QCOMPARE(asked.size(), 3);
    QVERIFY(!window.controller().session().isRunning());
  }

  void stopKeepsAPartialResult() {
    MainWindow& window = *window_;
    window.controller().setSessionRoot(settingsDir_->filePath(QStringLiteral("sessions")));
    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Simulated;
    choice.speed = 0.0;
    window.sourcePanel().setChoice(choice);
    window.setConfirmation([](const QString&) { return true; });
    window.action(MainWindow::Action::Start)->trigger();
    const Session& session = window.controller().session();
    QTRY_VERIFY_WITH_TIMEOUT(session.guidance().step >= 3 || !session.isRunning(), 60000);
    QVERIFY(session.isRunning());
    const QString folder = window.controller().folder();
    QCOMPARE(window.shownFolder(), QDir::toNativeSeparators(folder));
    window.action(MainWindow::Action::Stop)->trigger();
    QCOMPARE(session.state(), SessionState::Stopped);
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().result().has_value(), 60000);
    QVERIFY(window.controller().resultIsPartial());
    QCOMPARE(session.state(), SessionState::Stopped);  // not Results: the plan was not done
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kPartialResult)));
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kResult)));
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kReport)));
    QVERIFY(window.action(MainWindow::Action::Export)->isEnabled());
  }

  void aProblemStaysUntilDismissed() {
    MainWindow& window = *window_;
    typeInto(window, QStringLiteral("plan.rotation_rate_deg_s"), QStringLiteral("fast"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY(!window.problem().isEmpty());
    QTest::qWait(50);
    QVERIFY(!window.problem().isEmpty());  // no timer takes it away
    auto* bar = window.findChild<ProblemBar*>();
    QVERIFY(bar);
    auto* dismiss = bar->findChild<QToolButton*>();
    QVERIFY(dismiss);
    dismiss->click();
    QVERIFY(window.problem().isEmpty());
    QVERIFY(bar->isHidden());
  }

 private:
  std::unique_ptr<QTemporaryDir> settingsDir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestWorkbenchProblems)
#include "test_workbench_problems.moc"
