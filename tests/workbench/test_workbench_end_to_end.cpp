// The whole workflow through the main window, offscreen: the simulated unit as fast as
// it goes, planned and started from the window's actions, to the results. Every one of
// the 21 estimates must lie within 3 sigma of the simulated unit's true terms, and the
// session folder must hold what the design says.
#include <QAction>
#include <QDir>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "workbench/calibration_export_files.h"
#include <cmath>

#include "imucal/io/terms_json.h"
#include "workbench/calibration_export_files.h"
#include "workbench/guidance_panel.h"
#include "workbench/main_window.h"
#include "workbench/plan_panel.h"
#include "workbench/session_folder.h"
#include "workbench/source_panel.h"

using namespace imucal;
using namespace imucal::workbench;

class TestWorkbenchEndToEnd : public QObject {
  Q_OBJECT

 private slots:
  void simulatedSessionReachesTheTruth() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    // The paper's greedy plan, along which this single-seed check of every term within
    // 3 sigma was set up; the window's default is beam search (test_workbench_replay).
    settings.setValue(QStringLiteral("plan/method"), int(PlanPanel::Method::Greedy));
    MainWindow window(settings);
    window.controller().setSessionRoot(dir.filePath(QStringLiteral("sessions")));
    window.resize(1400, 900);
    window.show();

    SourceChoice choice;
    choice.kind = SourceChoice::Kind::Simulated;
    choice.seed = 1;
    choice.speed = 0.0;  // as fast as it goes
    window.sourcePanel().setChoice(choice);

    QCOMPARE(window.action(MainWindow::Action::Start)->shortcut(), QKeySequence(Qt::Key_F5));
    window.action(MainWindow::Action::Plan)->trigger();
    const Session& session = window.controller().session();
    QCOMPARE(session.state(), SessionState::Planned);
    const std::size_t steps = session.plan()->steps.size();
    QVERIFY(steps >= 6);

    window.action(MainWindow::Action::Start)->trigger();
    QVERIFY(session.isRunning());
    QVERIFY(!window.action(MainWindow::Action::Start)->isEnabled());
    QTRY_COMPARE_WITH_TIMEOUT(session.state(), SessionState::Results, 120000);

    const auto& result = window.controller().result();
    const auto& truth = window.controller().truth();
    QVERIFY(result && truth);
    QVERIFY(!result->run.failed);
    double worst = 0.0;
    for (int i = 0; i < kBaseTermCount; ++i) {
      const double errorInSigma = (result->run.final.estimate(i) - (*truth)(i)) / result->run.final.sigma(i);
      worst = std::max(worst, std::abs(errorInSigma));
      QVERIFY2(std::abs(errorInSigma) < 3.0,
               qPrintable(QStringLiteral("%1: %2 sigma").arg(QString::fromLatin1(kTermNames[i].data())).arg(errorInSigma)));
    }
    qInfo("largest error of the 21 terms: %.2f sigma", worst);

    // Every planned turn was seen; the plots got the history; the operator was told.
    QCOMPARE(session.rotationTimes().size(), steps);
    QVERIFY(window.controller().snapshots().size() > 3000);  // 10 Hz over more than 300 s
    QCOMPARE(window.guidancePanel().instruction(), QStringLiteral("results ready"));
    QVERIFY(window.statusFields().contains(QStringLiteral("lost 0 samples")));
    QVERIFY(window.action(MainWindow::Action::Export)->isEnabled());

    // The session folder: spec, plan, raw log, truth and the result with the same numbers.
    const QString folder = window.controller().folder();
    for (const char* name : {session_files::kSpec, session_files::kPlan, session_files::kLog,
                             session_files::kTruth, session_files::kResult})
      QVERIFY2(QFile::exists(sessionFile(folder, name)), name);
    const io::TermsFile written = io::readTermsFile(sessionFile(folder, session_files::kResult).toStdString());
    QCOMPARE(written.value, result->run.final.estimate);

    // Export: the result file again, and the PDF report with a Table 5 comparison (the
    // session's own result standing in for a discrete one: every difference is 0).
    const QString exported = dir.filePath(QStringLiteral("exported.json"));
    QVERIFY(window.exportTo(exported));
    QCOMPARE(io::readTermsFile(exported.toStdString()).value, result->run.final.estimate);
    QVERIFY(window.compareWith(sessionFile(folder, session_files::kResult)));
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    QVERIFY(window.exportTo(pdf));
    QFile report(pdf);
    QVERIFY(report.open(QIODevice::ReadOnly));
    QVERIFY(report.read(5) == "%PDF-");
    QVERIFY(report.size() > 50000);
    QVERIFY(!window.compareWith(dir.filePath(QStringLiteral("missing.json"))));

    // The Noise tab: the first still period's Allan deviation, beside the spec's ARW.
    QVERIFY(window.noisePanel().plot(0).curve(0).size() > 10);
    QVERIFY(window.noisePanel().plot(1).curve(2).size() > 10);
    QVERIFY2(window.noisePanel().summary().contains(QStringLiteral("The first still period")),
             qPrintable(window.noisePanel().summary()));

    // The calibration in another software's files (each format's contents:
    // test_calibration_export): the dialog offers all four, and the C header holds the
    // session's gyro bias to the last digit.
    QCOMPARE(calibrationExportFilters().size(), 4);
    QCOMPARE(calibrationExportFormat(calibrationExportFilters().at(3)), std::optional(io::ExportFormat::CHeader));
    QVERIFY(!calibrationExportFormat(QStringLiteral("PDF report (*.pdf)")));
    const QString header = dir.filePath(QStringLiteral("imu_calibration.h"));
    QVERIFY(window.exportTo(header, io::ExportFormat::CHeader));
    QFile c(header);
    QVERIFY(c.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(c.readAll());
    // The shortest text that reads back to the same double (not Qt's 17 digits, which
    // differ from it wherever 16 suffice): read back, it is the estimate exactly.
    const QRegularExpressionMatch bias =
        QRegularExpression(QStringLiteral("IMUCAL_GYRO_BIAS\\[3\\] = \\{([^,]+),")).match(text);
    QVERIFY2(bias.hasMatch(), qPrintable(text.left(1500)));
    QCOMPARE(bias.captured(1).toDouble(), result->run.final.estimate(0));
    const QString yaml = dir.filePath(QStringLiteral("imu.yaml"));
    QVERIFY(window.exportTo(yaml, io::ExportFormat::Kalibr));
    QVERIFY(QFile::exists(yaml));
  }
};

QTEST_MAIN(TestWorkbenchEndToEnd)
#include "test_workbench_end_to_end.moc"
