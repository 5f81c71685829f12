// The workbench with a recorded log, as a new user drives it (issue 23), offscreen: the
// real sessions in ../shared/data with their tests/data specs. One test per problem the
// issue found, each asserting what the user sees: a replay needs no plan and starts
// where the calibration does; the guidance follows the log's own turns; the end screen
// gives one verdict; the findings are listed with what to try, and one click calibrates
// again; a foreign log says how to read it; a new set-up shows nothing of the last run;
// the Plan tab says what the plan comes to; an inline field error moves no row; Quit
// can keep a partial result; session folders go where the user says; the report of a
// replay shows the path made, with correct plurals.
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QRegularExpression>
#include <QPushButton>
#include <QSettings>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <qwt_plot_curve.h>
#include <qwt_scale_div.h>

#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/plan/plan_target.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/log_import_dialog.h"
#include "imucal/widgets/observability_plot.h"
#include "imucal/widgets/plan_table_model.h"
#include "imucal/widgets/spec_fields.h"
#include "imucal/widgets/spec_panel.h"
#include "window_support.h"
#include "workbench/findings.h"
#include "workbench/findings_panel.h"
#include "workbench/guidance_panel.h"
#include "workbench/plan_panel.h"
#include "workbench/result_table_model.h"
#include "workbench/results_pane.h"
#include "workbench/session_folder.h"
#include "workbench/source_panel.h"
#include "../shared_data.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

const QString kFerrarisLog = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/imucal-ferraris-session/example_ferraris_session.csv");
const QString kFerrarisSpec = QStringLiteral(IMUCAL_TEST_DATA_DIR "/ferraris-session-spec.json");
const QString kMpuLog = QStringLiteral(IMUCAL_SHARED_DATA_DIR "/mpu6050-free-poses/example_data_calibration.csv");
const QString kMpuSpec = QStringLiteral(IMUCAL_TEST_DATA_DIR "/mpu6050-session-spec.json");
constexpr int kReplayTimeoutMs = 180000;

/// The results table's model.
const ResultTableModel* resultModel(const MainWindow& window) {
  for (const QTableView* table : window.findChildren<QTableView*>())
    if (auto* model = qobject_cast<const ResultTableModel*>(table->model())) return model;
  return nullptr;
}

QString cell(const QAbstractItemModel& model, int row, int column) { return model.index(row, column).data().toString(); }

}  // namespace

class TestWorkbenchReplay : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    settings_ = std::make_unique<QSettings>(dir_->filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    window_ = std::make_unique<MainWindow>(*settings_);
    window_->controller().setSessionRoot(dir_->filePath(QStringLiteral("sessions")));
    window_->resize(1366, 768);
    window_->show();
  }
  void cleanup() {
    window_.reset();
    settings_.reset();
    dir_.reset();
  }

  // Problem 1: F5 on a recorded log with its spec answered "cannot plan".
  void aRecordedLogReplaysWithoutAPlan() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    // The live filter too starts at the found start: it failed at t = 3.12 s, "the log
    // must start with the unit still".
    bool liveFailed = false;
    std::size_t liveSnapshots = 0;
    connect(&window_->controller(), &SessionController::statusChanged, this, [&](const SessionStatus& status) {
      liveFailed = liveFailed || status.health.phase == CalibrationFilter::Phase::Failed;
    });
    connect(&window_->controller(), &SessionController::snapshotsArrived, this,
            [&](const SnapshotBatch& batch) { liveSnapshots += batch.size(); });
    replay(kFerrarisLog, kFerrarisSpec);
    const Session& session = window_->controller().session();
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, kReplayTimeoutMs);
    QVERIFY(!liveFailed);
    QVERIFY(liveSnapshots > 100);
    // No planning problem; what the result says of its terms may stand there.
    QVERIFY2(!window_->problem().contains(QStringLiteral("plan")), qPrintable(window_->problem()));
    // It started where `imucal calibrate` does, without --start.
    QVERIFY(session.logPath());
    QCOMPARE(window_->controller().result()->startTime, session.logPath()->startTime);
    QVERIFY2(session.logPath()->startTime > 3.0, qPrintable(QString::number(session.logPath()->startTime)));
  }

  // Problem 1, the message: it named plan.dwell_s, marked no field, and the panel said valid.
  void aPlanningProblemNamesAndMarksItsField() {
    QVERIFY(window_->specPanel().loadFile(kFerrarisSpec));
    window_->action(MainWindow::Action::Plan)->trigger();  // for the simulated unit
    const QString problem = window_->problem();
    QVERIFY2(problem.contains(QStringLiteral("“Plan › Still after each turn”")), qPrintable(problem));
    QVERIFY2(!problem.contains(QStringLiteral("plan.dwell_s")), qPrintable(problem));
    auto* dwell = window_->findChild<QLineEdit*>(QStringLiteral("plan.dwell_s"));
    QVERIFY(dwell && dwell->property("specProblem").toBool());
    const auto* summary = window_->findChild<QLabel*>(QStringLiteral("problemSummary"));
    QVERIFY(summary && summary->text().contains(QStringLiteral("Plan › Still after each turn")));
  }

  // Problem 2: the guidance held the log against a plan it never followed.
  void theGuidanceFollowsTheLogsOwnTurns() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    QStringList instructions;
    std::vector<int> steps;
    const Session& session = window_->controller().session();
    connect(&session, &Session::guidanceChanged, this, [&](const Guidance& g) {
      instructions << g.instruction;
      if (steps.empty() || steps.back() != g.step) steps.push_back(g.step);
    });
    // 50 times real time: a batch of samples is about 1 s of the log, shorter than its stills.
    replay(kFerrarisLog, kFerrarisSpec, 50.0);
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, kReplayTimeoutMs);
    const LogPath& path = *session.logPath();
    for (const QString& i : instructions) QVERIFY2(!i.contains(QStringLiteral("moved during")), qPrintable(i));
    // Step by step, each of the log's turns in order, no jump.
    for (std::size_t k = 1; k < steps.size(); ++k)
      QVERIFY2(steps[k] == steps[k - 1] + 1 || steps[k] == steps[k - 1],
               qPrintable(QStringLiteral("step %1 after %2").arg(steps[k]).arg(steps[k - 1])));
    QCOMPARE(steps.back(), int(path.motions.size()));
    std::vector<double> starts;
    for (const LogMotion& m : path.motions) starts.push_back(m.start);
    QCOMPARE(session.rotationTimes(), starts);  // the plots' markers at the log's own turns
    QCOMPARE(window_->guidancePanel().stepList().steps().size(), int(path.motions.size()));
    QVERIFY(window_->guidancePanel().stepList().steps().join(QLatin1Char(' ')).contains(QStringLiteral("° about")));
    // The prediction is the log's path's, to the log's end, and the Predicted column its sigma.
    const auto* plot = window_->findChild<widgets::ObservabilityPlot*>();
    const QwtPlotCurve* predicted = plot->predictedCurve(0);
    QVERIFY(predicted->dataSize() > 2);
    QCOMPARE(predicted->sample(int(predicted->dataSize()) - 1).x(), path.endTime);
    const ResultTableModel* model = resultModel(*window_);
    const TermVector sigma = window_->controller().logAnalysis()->end.sigma;
    QCOMPARE(cell(*model, 0, ResultTableModel::PredictedColumn),
             widgets::significantText(units::fromSi(sigma(0), termDisplayUnit(0)), 4));
  }

  // Problem 3: the status bar kept a superseded filter failure beside the banner, and a
  // term whose inflated sigma missed its target read "at target".
  void theEndScreenGivesOneVerdict() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    replay(kFerrarisLog, kFerrarisSpec);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().result().has_value(), kReplayTimeoutMs);
    QTest::qWait(50);
    const QString status = window_->statusFields();
    QVERIFY2(!status.contains(QStringLiteral("failed")) && !status.contains(QStringLiteral("diverged")),
             qPrintable(status));
    const ResultTableModel* model = resultModel(*window_);
    QVERIFY(model && model->rowCount() == 21);
    const QString banner = window_->findChild<ResultsPane*>()->verdict();
    const QString headline = window_->findChild<ResultsPane*>()->verdictHeadline();
    QVERIFY2(!headline.isEmpty() && banner.startsWith(headline) && status.contains(headline),
             qPrintable(status + QStringLiteral(" / ") + banner));
    const UnitCalibration& result = *window_->controller().result();
    const PlanTarget target(window_->controller().session().spec());
    for (int i = 0; i < 21; ++i) {
      const bool missed = target.sigma()(i) > 0.0 && result.run.final.sigma(i) > target.sigma()(i);
      if (missed)
        QVERIFY2(cell(*model, i, ResultTableModel::StatusColumn) != QStringLiteral("at target"), kTermNames[std::size_t(i)].data());
    }
    // The banner and the table agree on how many are at target.
    int atTarget = 0;
    for (int i = 0; i < 21; ++i) atTarget += cell(*model, i, ResultTableModel::StatusColumn) == QStringLiteral("at target");
    QVERIFY2(banner.contains(QStringLiteral("%1 of 21").arg(atTarget)) ||
                 banner.contains(QStringLiteral("%1 of 21").arg(21 - atTarget)),
             qPrintable(banner));
  }

  // Problem 4: "model does not fit" only in a tooltip, no action, no warnings list; and
  // issue 22: with every model option off, the findings offer "auto" for what explains
  // them, and one click calibrates the same log again with it.
  void theFindingsListEveryWarningWithWhatToTry() {
    IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    replay(kMpuLog, mpuSpecWithEveryOptionOff());
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().result().has_value(), kReplayTimeoutMs);
    const FindingsPanel& panel = window_->findingsPanel();
    const UnitCalibration& result = *window_->controller().result();
    QVERIFY(result.check.mismatch());
    int warnings = 0;
    for (const FilterEvent& e : result.run.events) warnings += e.severity == FilterEvent::Severity::Warning ? 1 : 0;
    int listed = 0;
    for (const Finding& f : panel.findings())
      listed += f.severity == FilterEvent::Severity::Warning && f.origin == Finding::Origin::Calibration ? 1 : 0;
    QCOMPARE(listed, warnings);
    QVERIFY(warnings >= 3);
    // The still poses' rates: each option the spec left off, "auto", in the fields' words.
    std::size_t button = 0;
    const Finding* stills = nullptr;
    for (const Finding& f : panel.findings()) {
      if (!f.action) continue;
      if (f.text.contains(QStringLiteral("still poses do not fit"))) {
        stills = &f;
        break;
      }
      ++button;
    }
    QVERIFY(stills);
    const QString todo = stills->action->text;
    QVERIFY2(todo.contains(QStringLiteral("“Hand motion › Rotation during holds” = auto")) &&
                 todo.contains(QStringLiteral("“Gyroscope › g-sensitivity (1σ)” = auto")) &&
                 todo.contains(QStringLiteral("“Filter › Turn closure” = auto")),
             qPrintable(todo));
    const std::vector<SpecChange> changes = stills->action->changes;
    for (const SpecChange& c : changes) QCOMPARE(c.value, QJsonValue(QStringLiteral("auto")));
    for (const Finding& f : panel.findings())
      for (const char* key : {"gyro.g_sensitivity_deg_s_g", "hand_motion.hold_rate_deg_s", "filter.turn_closure_deg",
                              "filter.noise", "site.gravity_m_s2"})
        QVERIFY2(!f.text.contains(QLatin1String(key)), qPrintable(f.text));
    QVERIFY(button < panel.actionButtons().size() && panel.actionButtons()[button]->isEnabled());
    // One click: the same log again with the change, which the spec panel shows; the log
    // then decides each option, and the findings say how.
    QTest::mouseClick(panel.actionButtons()[button], Qt::LeftButton);
    const Session& session = window_->controller().session();
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, kReplayTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().result().has_value(), kReplayTimeoutMs);
    for (const SpecChange& c : changes) {
      const widgets::SpecField* field = widgets::specFieldOf(c.key);
      QCOMPARE(field->settingOf(session.spec()), OptionSetting::Auto);
      QCOMPARE(window_->findChild<QLineEdit*>(QString::fromStdString(c.key))->text(), QStringLiteral("auto"));
    }
    QCOMPARE(window_->specPanel().presetText(), QStringLiteral("custom"));
    QCOMPARE(window_->controller().samples().size(), std::size_t(10245));
    QStringList decided;
    for (const ModelDecision& d : window_->controller().result()->decisions)
      if (d.automatic) decided << QString::fromStdString(d.key);
    for (const SpecChange& c : changes) QVERIFY2(decided.contains(QString::fromStdString(c.key)), qPrintable(decided.join(QLatin1Char(','))));
  }

  // Issue 22: each model option the log decided is a note of the Findings tab, once, the
  // option named by its field, with the test's evidence.
  void theFindingsListWhatTheLogDecided() {
    IMUCAL_REQUIRE_SHARED_DATA("mpu6050-free-poses");
    replay(kMpuLog, kMpuSpec);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().result().has_value(), kReplayTimeoutMs);
    const UnitCalibration& result = *window_->controller().result();
    const std::vector<Finding>& findings = window_->findingsPanel().findings();
    int automatic = 0;
    for (const ModelDecision& d : result.decisions) {
      if (!d.automatic) continue;
      ++automatic;
      const QString name = QStringLiteral("“%1”").arg(widgets::specFieldName(d.key));
      const int shown = int(std::count_if(findings.begin(), findings.end(), [&](const Finding& f) {
        return f.text.startsWith(QStringLiteral("model option ") + name);
      }));
      QVERIFY2(shown == 1, qPrintable(QStringLiteral("%1 shown %2 times").arg(name).arg(shown)));
      const auto f = std::find_if(findings.begin(), findings.end(),
                                  [&](const Finding& x) { return x.text == decisionText(d); });
      QVERIFY(f != findings.end());
      QCOMPARE(f->severity, FilterEvent::Severity::Info);
      QVERIFY(!f->timed);
      QVERIFY2(f->text.contains(QString::fromStdString(d.evidence).left(20)), qPrintable(f->text));
    }
    QCOMPARE(automatic, 4);  // the session's spec leaves every option to the log
    for (const Finding& f : findings)
      for (const char* words : {"model option g-sensitivity", "model option turn closure", "model option rotation",
                                "model option noise"})
        QVERIFY2(!f.text.startsWith(QLatin1String(words)), qPrintable(f.text));
  }

  // Problem 5: a foreign log with the wrong spec said "csv:1: missing time column", no more;
  // and after Load... the preset box kept the preset's name.
  void aForeignLogSaysHowToReadIt() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Replay;
    choice.logPath = kFerrarisLog;
    choice.speed = 0.0;
    window_->sourcePanel().setChoice(choice);
    window_->action(MainWindow::Action::Start)->trigger();
    const QString problem = window_->problem();
    QVERIFY2(problem.contains(QStringLiteral("missing time column")) && problem.contains(QStringLiteral("import the log")) &&
                 problem.contains(QStringLiteral("Load")),
             qPrintable(problem));
    QVERIFY(!window_->controller().session().isRunning());
    QVERIFY(window_->specPanel().presetText() != QStringLiteral("custom"));
    QVERIFY(window_->specPanel().loadFile(kFerrarisSpec));
    QCOMPARE(window_->specPanel().presetText(), QStringLiteral("custom"));
    // Or the import: the unit's spec without its log section and rate, then the columns,
    // units and rate (a counter says none) as the user confirms them: the spec is the
    // hand-written one, and F5 replays.
    const SensorSpec byHand = io::readSensorSpec(kFerrarisSpec.toStdString());
    SensorSpec withoutLog = byHand;
    withoutLog.log = {};
    withoutLog.sampleRate = 100.0;
    window_->specPanel().setSpec(withoutLog);
    QVERIFY(window_->importLog(kFerrarisLog, [](widgets::LogImportDialog& dialog) {
      dialog.setSampleRate(102.4);
      return dialog.reads();
    }));
    QCOMPARE(io::sensorSpecToJson(window_->specPanel().spec()), io::sensorSpecToJson(byHand));
    QCOMPARE(window_->specPanel().presetText(), QStringLiteral("custom"));
    QCOMPARE(window_->sourcePanel().choice().logPath, kFerrarisLog);
    window_->action(MainWindow::Action::Start)->trigger();
    QVERIFY2(window_->controller().session().isRunning(), qPrintable(window_->problem()));
    window_->controller().stop();
  }

  // Problem 6, in part: the greyed spec panel kept a third of the width during a session.
  void theSetUpFoldsAwayDuringASession() {
    QVERIFY(window_->setUpPanelsShown());
    const int before = window_->guidancePanel().cube().width();
    SourceChoice choice;
    choice.speed = 1.0;  // real time: still running when looked at
    window_->sourcePanel().setChoice(choice);
    window_->action(MainWindow::Action::Start)->trigger();
    QVERIFY(window_->controller().session().isRunning());
    QVERIFY(!window_->setUpPanelsShown());
    QTRY_VERIFY(window_->guidancePanel().cube().width() > before);
    window_->controller().stop();
    QVERIFY(!window_->setUpPanelsShown());  // the result's room, until the next set-up
    window_->action(MainWindow::Action::NewSession)->trigger();
    QVERIFY(window_->setUpPanelsShown());
  }

  // Problem 8: "still periods restarted", the spec's old problem and the plots' axes of
  // the last run stayed in a new set-up.
  void aNewSetUpShowsNothingOfTheLastRun() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    MainWindow& window = *window_;
    window.action(MainWindow::Action::Plan)->trigger();
    Session& session = window.controller().session();
    session.start();
    // Still, then a jolt during the initial still: it starts again.
    std::vector<ImuSample> samples;
    for (int k = 0; k < 800; ++k) {
      ImuSample s;
      s.t = 0.01 * k;
      s.accel = Eigen::Vector3d(0.0, 0.0, 9.8);
      if (k >= 400 && k < 420) s.gyro = Eigen::Vector3d(0.5, 0.0, 0.0);
      samples.push_back(s);
    }
    session.process(samples);
    QVERIFY(window.guidancePanel().stepText().contains(QStringLiteral("restarted")));
    window.controller().stop();
    window.action(MainWindow::Action::NewSession)->trigger();
    QVERIFY2(!window.guidancePanel().stepText().contains(QStringLiteral("restarted")),
             qPrintable(window.guidancePanel().stepText()));

    typeInto(window, QStringLiteral("plan.rotation_rate_deg_s"), QStringLiteral("fast"));
    window.action(MainWindow::Action::Plan)->trigger();
    QVERIFY(window.problem().contains(QStringLiteral("cannot plan")));
    auto* presets = window.specPanel().findChild<QComboBox*>();
    emit presets->activated(0);  // the preset again: the spec is valid
    QVERIFY2(window.problem().isEmpty(), qPrintable(window.problem()));

    // A run's axes, then a new set-up: the plots start from a plain scale.
    replay(kFerrarisLog, kFerrarisSpec);
    QTRY_VERIFY_WITH_TIMEOUT(window.controller().result().has_value(), kReplayTimeoutMs);
    window.action(MainWindow::Action::NewSession)->trigger();
    auto* estimates = window.findChildren<widgets::EstimatePlot*>().front();
    estimates->replot();
    QVERIFY2(estimates->axisScaleDiv(QwtPlot::xBottom).upperBound() <= 60.0,
             qPrintable(QString::number(estimates->axisScaleDiv(QwtPlot::xBottom).upperBound())));
  }

  // Problem 9: terms not yet excited read red "not observable" while the filter ran.
  void aTermNotYetReachedIsNotYetObservable() {
    SourceChoice choice;
    choice.speed = 50.0;
    window_->sourcePanel().setChoice(choice);
    window_->action(MainWindow::Action::Start)->trigger();
    const ResultTableModel* model = resultModel(*window_);
    QTRY_VERIFY_WITH_TIMEOUT(model->rowCount() == 21, 60000);  // the first live snapshot
    QStringList statuses;
    for (int i = 0; i < 21; ++i) statuses << cell(*model, i, ResultTableModel::StatusColumn);
    QVERIFY2(statuses.contains(QStringLiteral("not yet observable")), qPrintable(statuses.join(QLatin1Char(','))));
    QVERIFY2(!statuses.contains(QStringLiteral("not observable")), qPrintable(statuses.join(QLatin1Char(','))));
    window_->controller().stop();
  }

  // Problem 9: the Plan tab had no total time or predicted verdict; greedy was the default.
  void thePlanTabSaysWhatThePlanComesTo() {
    window_->action(MainWindow::Action::Plan)->trigger();
    const Plan& plan = *window_->controller().session().plan();
    QCOMPARE(plan.steps.size(), std::size_t(9));  // beam k=6 d=2 on Table 1 (greedy: 10)
    QCOMPARE(plan.totalTime, 390.0);
    const QString summary = window_->planPanel().summary();
    QVERIFY2(summary.contains(QStringLiteral("9 turns, 390 s")) && summary.contains(QStringLiteral("21 of 21 terms at target")),
             qPrintable(summary));
    window_->planPanel().setMethod(PlanPanel::Method::Greedy);
    emit window_->planPanel().methodChanged();
    window_->action(MainWindow::Action::Plan)->trigger();
    QCOMPARE(window_->controller().session().plan()->steps.size(), std::size_t(10));
  }

  // Problem 9: an inline field error moved the rows under the cursor.
  void anInlineFieldErrorMovesNoRow() {
    auto* below = window_->findChild<QLineEdit*>(QStringLiteral("gyro.nonorth_arcsec"));
    const int y = below->mapTo(window_.get(), QPoint(0, 0)).y();
    typeInto(*window_, QStringLiteral("gyro.scale_ppm"), QStringLiteral("much"));
    QTest::qWait(20);
    auto* reason = window_->findChild<QLabel*>(QStringLiteral("gyro.scale_ppm:problem"));
    QVERIFY(reason && reason->isVisible());
    QCOMPARE(below->mapTo(window_.get(), QPoint(0, 0)).y(), y);
  }

  // Problem 9: Quit had no "stop and keep the partial result".
  void quitCanKeepThePartialResult() {
    SourceChoice choice;
    choice.speed = 0.0;
    window_->sourcePanel().setChoice(choice);
    QStringList asked;
    window_->setQuitQuestion([&](const QString& question) {
      asked << question;
      return MainWindow::QuitAnswer::KeepPartial;
    });
    window_->action(MainWindow::Action::Start)->trigger();
    const Session& session = window_->controller().session();
    QTRY_VERIFY_WITH_TIMEOUT(session.guidance().step >= 2 || !session.isRunning(), 60000);
    QVERIFY(session.isRunning());
    const QString folder = window_->controller().folder();
    window_->close();
    QCOMPARE(asked.size(), 1);
    QVERIFY(asked.front().contains(QStringLiteral("keep the partial result")));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->isVisible(), 60000);  // closed once the result is kept
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kPartialResult)));
  }

  // Problem 9: session folders went to ~/.local/share unasked.
  void sessionFoldersGoWhereTheUserSays() {
    QVERIFY(!SourcePanel::defaultSessionRoot().contains(QStringLiteral(".local/share")));
    const QString root = dir_->filePath(QStringLiteral("mine"));
    auto* edit = window_->sourcePanel().findChild<QLineEdit*>(QStringLiteral("sessionRoot"));
    edit->setText(root);
    emit edit->editingFinished();
    SourceChoice choice;
    choice.speed = 1.0;
    window_->sourcePanel().setChoice(choice);
    window_->action(MainWindow::Action::Start)->trigger();
    QVERIFY(window_->controller().folder().startsWith(root));
    window_->controller().stop();
    window_->saveSettings();
    QSettings settings(dir_->filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    MainWindow again(settings);
    QCOMPARE(again.sourcePanel().sessionRoot(), root);  // remembered
  }

  // Problem 9 and the report: "1 warnings"; the plan page of a replay described a plan.
  void theReportOfAReplayShowsThePathMadeInGoodEnglish() {
    IMUCAL_REQUIRE_SHARED_DATA("imucal-ferraris-session");
    replay(kFerrarisLog, kFerrarisSpec);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().result().has_value(), kReplayTimeoutMs);
    const QString pdf = dir_->filePath(QStringLiteral("report.pdf"));
    QVERIFY(window_->exportTo(pdf));
    QProcess pdftotext;
    pdftotext.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    QVERIFY(pdftotext.waitForFinished(60000));
    const QString text = QString::fromUtf8(pdftotext.readAllStandardOutput()).simplified();
    QVERIFY2(text.contains(QStringLiteral("The path made")), qPrintable(text.left(2000)));
    QVERIFY(!text.contains(QRegularExpression(QStringLiteral("\\b1 (warnings|errors|turns)\\b"))));
    QVERIFY(!text.contains(QStringLiteral("where the plan has")));
  }

 private:
  /// The MPU-6050 session's spec with every model option off, written beside the test's files.
  QString mpuSpecWithEveryOptionOff() const {
    SensorSpec spec = io::readSensorSpec(kMpuSpec.toStdString());
    spec.gyro.gSensitivitySetting = OptionSetting::Off;
    spec.filter.turnClosureSetting = OptionSetting::Off;
    spec.handMotion.holdRateSetting = OptionSetting::Off;
    spec.filter.noiseSetting = OptionSetting::Off;
    const QString path = dir_->filePath(QStringLiteral("mpu6050-every-option-off.json"));
    io::writeSensorSpec(path.toStdString(), spec);
    return path;
  }

  /// The log replayed as fast as it goes with the spec file loaded, as a user would.
  void replay(const QString& log, const QString& spec, double speed = 0.0) {
    QVERIFY(window_->specPanel().loadFile(spec));
    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Replay;
    choice.logPath = log;
    choice.speed = speed;
    window_->sourcePanel().setChoice(choice);
    window_->action(MainWindow::Action::Start)->trigger();
    QVERIFY2(window_->controller().session().isRunning(), qPrintable(window_->problem()));
  }

  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestWorkbenchReplay)
#include "test_workbench_replay.moc"
