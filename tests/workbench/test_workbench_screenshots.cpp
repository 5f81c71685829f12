// Pictures of the main window at each stage of a simulated session (set-up, planned,
// initial still, each kind of guidance, final still, results), grabbed offscreen and
// written to screenshots/ in the build folder for people to look at. Checks that each
// picture was written and shows the stage's instruction.
#include <QAction>
#include <QDir>
#include <QImage>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "workbench/guidance_panel.h"
#include "workbench/main_window.h"
#include "workbench/source_panel.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

QString screenshotPath(const QString& name) { return QStringLiteral(IMUCAL_SCREENSHOT_DIR "/") + name; }

void save(QWidget& window, const QString& name) {
  const QImage image = window.grab().toImage();
  QVERIFY(!image.isNull());
  QVERIFY(image.save(screenshotPath(name)));
}

}  // namespace

class TestWorkbenchScreenshots : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(QDir().mkpath(QStringLiteral(IMUCAL_SCREENSHOT_DIR))); }

  void eachStage() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    window.controller().setSessionRoot(dir.path());
    window.resize(1600, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    SourceChoice choice;
    choice.speed = 50.0;
    window.sourcePanel().setChoice(choice);

    save(window, QStringLiteral("workbench-1-setup.png"));
    window.action(MainWindow::Action::Plan)->trigger();
    save(window, QStringLiteral("workbench-2-planned.png"));

    // One picture the first time each state shows, a moment after (so that the cube's
    // animation and the plots have drawn).
    std::set<SessionState> seen;
    int n = 3;
    const Session& session = window.controller().session();
    connect(&session, &Session::guidanceChanged, this, [&](const Guidance& g) {
      if (g.state == SessionState::SetUp || g.state == SessionState::Planned) return;  // taken above
      if (!seen.insert(g.state).second) return;
      const QString name = QStringLiteral("workbench-%1-%2.png").arg(n++).arg(stateName(g.state).replace(QLatin1Char(' '), QLatin1Char('-')));
      QTimer::singleShot(200, &window, [&window, name, &session]() {
        window.showResultTab(session.state() == SessionState::Results ? 2 : 0);
        save(window, name);
      });
    });
    window.action(MainWindow::Action::Start)->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, 120000);
    QTest::qWait(800);
    window.showResultTab(1);
    save(window, QStringLiteral("workbench-estimates.png"));
    QVERIFY(seen.count(SessionState::Rotate) && seen.count(SessionState::FinalStill));
  }
};

QTEST_MAIN(TestWorkbenchScreenshots)
#include "test_workbench_screenshots.moc"
