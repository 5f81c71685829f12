// Pictures of the main window at each stage of a simulated session, at the two screen
// sizes operators have (1920 x 1080 and 1366 x 768), grabbed offscreen and written to
// screenshots/ in the build folder for people to look at: set-up, a plan that fails
// its target, the plan, each kind of guidance, a turn half way (the cube on the
// measured attitude, the target as an outline, "45 of 90°"), the results and the
// estimates; and the extra turns offered at the end of a plan that falls short. Checks
// what each stage must show, and that at 1920 x 1080 the six estimate plots fit without
// scrolling. Then the two real sessions of ../shared/data replayed with their tests/data
// specs and no other edit (issue 23): the log's own steps, the start found, one verdict
// in the banner and the status bar, the Findings tab, and the estimates and results
// without a horizontal scroll bar at 1366 x 768.
#include <QAction>
#include <QDir>
#include <QImage>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <set>

#include "imucal/model/units.h"
#include "imucal/plan/path_planner.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/plan_table_model.h"
#include "imucal/widgets/spec_panel.h"
#include "workbench/result_table_model.h"
#include "workbench/findings_panel.h"
#include "workbench/guidance_panel.h"
#include "workbench/results_pane.h"
#include "workbench/main_window.h"
#include "window_support.h"
#include "workbench/source_panel.h"
#include "../shared_data.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

QString screenshotPath(const QString& name) { return QStringLiteral(IMUCAL_SCREENSHOT_DIR "/") + name; }

void save(QWidget& window, const QString& name) {
  const QImage image = window.grab().toImage();
  QVERIFY(!image.isNull());
  QVERIFY(image.save(screenshotPath(name)));
}


/// The table whose model is of type Model.
template <class Model>
const QTableView* tableOf(const MainWindow& window) {
  for (const QTableView* table : window.findChildren<QTableView*>())
    if (qobject_cast<const Model*>(table->model())) return table;
  return nullptr;
}

/// The scroll area that holds the estimate plots.
const QScrollArea* estimatesArea(const MainWindow& window) {
  const auto plots = window.findChildren<widgets::EstimatePlot*>();
  if (plots.isEmpty()) return nullptr;
  for (QWidget* w = plots.front(); w; w = w->parentWidget())
    if (auto* area = qobject_cast<QScrollArea*>(w)) return area;
  return nullptr;
}

}  // namespace

class TestWorkbenchScreenshots : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(QDir().mkpath(QStringLiteral(IMUCAL_SCREENSHOT_DIR))); }

  void eachStage_data() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1920x1080") << QSize(1920, 1080);
    QTest::newRow("1366x768") << QSize(1366, 768);
  }

  void eachStage() {
    QFETCH(QSize, size);
    const QString prefix = QStringLiteral("workbench-%1x%2-").arg(size.width()).arg(size.height());
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    window.controller().setSessionRoot(dir.path());
    window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    SourceChoice choice;
    choice.speed = 50.0;
    window.sourcePanel().setChoice(choice);
    save(window, prefix + QStringLiteral("01-setup.png"));
    // The panels' minimum widths let the window fit the screen.
    QCOMPARE(window.size(), size);

    // The g-for-mg slip: the plan cannot reach its target and says so.
    typeInto(window, QStringLiteral("accel.bias_mg"), QStringLiteral("0.002"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY2(window.problem().startsWith(QStringLiteral("Plan failed")), qPrintable(window.problem()));
    save(window, prefix + QStringLiteral("02-failed-plan.png"));
    typeInto(window, QStringLiteral("accel.bias_mg"), QStringLiteral("2"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY2(window.problem().isEmpty(), qPrintable(window.problem()));
    save(window, prefix + QStringLiteral("03-planned.png"));

    // One picture the first time each state shows, a moment after (so that the cube and
    // the plots have drawn).
    std::set<SessionState> seen;
    int n = 4;
    const Session& session = window.controller().session();
    connect(&session, &Session::guidanceChanged, this, [&](const Guidance& g) {
      if (g.state == SessionState::SetUp || g.state == SessionState::Planned) return;  // taken above
      if (!seen.insert(g.state).second) return;
      const QString name = prefix + QStringLiteral("%1-%2.png").arg(n++, 2, 10, QLatin1Char('0')).arg(stateName(g.state).replace(QLatin1Char(' '), QLatin1Char('-')));
      QTimer::singleShot(200, &window, [&window, name, &session]() {
        window.showResultTab(session.state() == SessionState::Results ? 2 : 0);
        save(window, name);
      });
    });
    // The first turn half way: the cube shows the unit as measured and how far it went.
    bool halfWay = false;
    QString progress;
    double turnedDegrees = 0.0;
    connect(&session, &Session::attitudeMeasured, this, [&]() {
      const AttitudeTracker& measured = session.measured();
      if (halfWay || !measured.turn() || measured.turnedAngle() < 0.5 * measured.turn()->angle) return;
      halfWay = true;
      const widgets::CubeView& cube = window.guidancePanel().cube();
      QVERIFY(cube.isLive() && cube.scene().progress);
      QCOMPARE(cube.scene().progress->turned, measured.turnedAngle());  // the cube shows the measurement
      turnedDegrees = measured.turnedAngle() / units::kDeg;
      progress = widgets::progressText(*cube.scene().progress);
      save(window, prefix + QStringLiteral("turn-half-way.png"));
    });
    window.action(MainWindow::Action::Start)->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, 120000);
    QVERIFY(halfWay);
    // The first batch past half way: at 50x a batch is about 1 s of data, 3° of the turn,
    // but a slow machine (a sanitized build) owes more samples per tick.
    QVERIFY2(turnedDegrees >= 45.0 && turnedDegrees < 90.0, qPrintable(progress));
    QCOMPARE(progress, QStringLiteral("%1 of 90°").arg(std::lround(turnedDegrees)));
    QVERIFY(seen.count(SessionState::Rotate) && seen.count(SessionState::FinalStill));
    QTest::qWait(800);
    window.showResultTab(1);
    save(window, prefix + QStringLiteral("estimates.png"));
    if (size == QSize(1920, 1080)) {
      const QScrollArea* area = estimatesArea(window);
      QVERIFY(area);
      QCOMPARE(area->verticalScrollBar()->maximum(), 0);
      QCOMPARE(area->horizontalScrollBar()->maximum(), 0);
    }
  }

  void replays_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<QString>("log");
    QTest::addColumn<QString>("spec");
    QTest::addColumn<QString>("name");
    const QString ferraris = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session.csv");
    const QString ferrarisSpec = QStringLiteral(IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json");
    const QString mpu = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/mpu6050-free-poses/example_data_calibration.csv");
    const QString mpuSpec = QStringLiteral(IMUCAL_TEST_DATA_DIR "/mpu6050-session-spec.json");
    for (const QSize& size : {QSize(1920, 1080), QSize(1366, 768)}) {
      const QString at = QStringLiteral("%1x%2").arg(size.width()).arg(size.height());
      QTest::newRow(qPrintable(QStringLiteral("ferraris ") + at)) << size << ferraris << ferrarisSpec << QStringLiteral("ferraris");
      QTest::newRow(qPrintable(QStringLiteral("mpu6050 ") + at)) << size << mpu << mpuSpec << QStringLiteral("mpu6050");
    }
  }

  void replays() {
    QFETCH(QSize, size);
    QFETCH(QString, log);
    QFETCH(QString, spec);
    QFETCH(QString, name);
    if (name == QLatin1String("ferraris"))
      IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    else
      IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    const QString prefix = QStringLiteral("replay-%1-%2x%3-").arg(name).arg(size.width()).arg(size.height());
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    window.controller().setSessionRoot(dir.path());
    window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // The spec file loaded and the log chosen, nothing else edited.
    QVERIFY(window.specPanel().loadFile(spec));
    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Replay;
    choice.logPath = log;
    choice.speed = 10.0;
    window.sourcePanel().setChoice(choice);
    save(window, prefix + QStringLiteral("1-setup.png"));
    const Session& session = window.controller().session();
    // The found start (while the log moves before it, or as its still begins), then the
    // third of the log's turns: the cube, the step list.
    bool startPictured = false, pictured = false;
    connect(&session, &Session::guidanceChanged, this, [&](const Guidance& g) {
      if (!startPictured && g.state == SessionState::InitialStill) {
        startPictured = true;
        QVERIFY2(g.instruction.contains(QStringLiteral("the filter's start at t = ")) ||
                     g.instruction.contains(QStringLiteral("the still period the filter starts from")),
                 qPrintable(g.instruction));
        // Once the window has laid the folded set-up out, before the next batch.
        QTimer::singleShot(0, &window, [&window, prefix]() { save(window, prefix + QStringLiteral("2-found-start.png")); });
      }
      if (pictured || g.state != SessionState::Rotate || g.step != 3) return;
      pictured = true;
      QTimer::singleShot(300, &window, [&window, prefix]() {
        window.showResultTab(0);
        save(window, prefix + QStringLiteral("2-after-turn-3.png"));
      });
    });
    window.action(MainWindow::Action::Start)->trigger();
    QVERIFY2(window.problem().isEmpty(), qPrintable(window.problem()));
    QVERIFY(session.logPath() && session.logPath()->motions.size() >= 3);
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, 180000);
    QVERIFY(startPictured && pictured);
    QTest::qWait(500);
    // One verdict: the banner's in the status bar; the step list is the log's turns.
    const QString verdict = window.findChild<ResultsPane*>()->verdictHeadline();
    QVERIFY2(window.statusFields().contains(verdict), qPrintable(window.statusFields()));
    QCOMPARE(window.guidancePanel().stepList().steps().size(), int(session.logPath()->motions.size()));
    window.showResultTab(2);
    QTest::qWait(200);
    save(window, prefix + QStringLiteral("3-results.png"));
    const QTableView* results = tableOf<ResultTableModel>(window);
    QVERIFY(results);
    QCOMPARE(results->horizontalScrollBar()->maximum(), 0);
    window.showResultTab(3);
    QTest::qWait(200);
    save(window, prefix + QStringLiteral("4-findings.png"));
    QVERIFY(!window.findingsPanel().findings().empty());
    window.showResultTab(1);
    QTest::qWait(300);
    save(window, prefix + QStringLiteral("5-estimates.png"));
    const QScrollArea* area = estimatesArea(window);
    QVERIFY(area);
    QCOMPARE(area->horizontalScrollBar()->maximum(), 0);
    window.showResultTab(0);
    QTest::qWait(200);
    save(window, prefix + QStringLiteral("6-observability.png"));
    window.showResultTab(4);
    QTest::qWait(200);
    save(window, prefix + QStringLiteral("7-noise.png"));
    QVERIFY(window.noisePanel().plot(0).curve(0).size() > 10);
  }

  void extraTurnsOffered() {
    // Five turns of the greedy plan fall short of the target: at the end the window
    // offers the turns that reach it, with two buttons; made, they are marked re-planned.
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow window(settings);
    window.controller().setSessionRoot(dir.path());
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    SourceChoice choice;
    choice.speed = 0.0;
    window.sourcePanel().setChoice(choice);
    const SensorSpec spec = SensorSpec::defaults();
    RotationSequence shortPath = planPath(spec).sequence;
    shortPath.turns.resize(5);
    window.controller().newSession(spec);
    window.controller().session().setPlan(planOfPath(shortPath, spec.site.heading));
    window.action(MainWindow::Action::Start)->trigger();
    const Session& session = window.controller().session();
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::ExtraTurnsOffered, 120000);
    QPushButton& accept = window.guidancePanel().acceptExtraTurnsButton();
    QTRY_VERIFY(accept.isVisible());
    QVERIFY(window.guidancePanel().declineExtraTurnsButton().isVisible());
    QVERIFY(window.guidancePanel().instruction().startsWith(QStringLiteral("extra turns: ")));
    save(window, QStringLiteral("workbench-extra-turns-offered.png"));
    QTest::mouseClick(&accept, Qt::LeftButton);
    QCOMPARE(session.state(), SessionState::Rotate);
    QVERIFY(!accept.isVisible());
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, 120000);
    // The plan table marks the steps planned as the session went.
    const QAbstractItemModel* plan = nullptr;
    for (const QTableView* table : window.findChildren<QTableView*>())
      if (qobject_cast<const widgets::PlanTableModel*>(table->model())) plan = table->model();
    QVERIFY(plan);
    int replanned = 0;
    for (int row = 0; row < plan->rowCount(); ++row)
      replanned += plan->index(row, 0).data().toString().contains(QStringLiteral("re-planned")) ? 1 : 0;
    QCOMPARE(replanned, int(session.plan()->steps.size() - shortPath.turns.size()));
    save(window, QStringLiteral("workbench-extra-turns-made.png"));
  }
};

QTEST_MAIN(TestWorkbenchScreenshots)
#include "test_workbench_screenshots.moc"
