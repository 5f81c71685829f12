// A session killed mid-way (SIGKILL, nothing flushed on the way out) leaves a folder that
// opens and replays to the same estimates as the killed process last wrote
// (snapshot.json, whose samples were all in imu.csv when it was written); and --help
// works without a display.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "imucal/io/terms_json.h"
#include "workbench/session_controller.h"
#include "workbench/session_folder.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

std::optional<io::TermsFile> readSnapshot(const QString& folder) {
  const QString path = sessionFile(folder, session_files::kSnapshot);
  if (!QFile::exists(path)) return std::nullopt;
  return io::readTermsFile(path.toStdString());
}

double snapshotTime(const io::TermsFile& snapshot) { return snapshot.extra.value(QStringLiteral("t_s")).toDouble(); }

}  // namespace

class TestSessionKill : public QObject {
  Q_OBJECT

 private slots:
  void helpNeedsNoDisplay() {
    // No DISPLAY and no QT_QPA_PLATFORM, as on a server: --help prints the options and
    // exits 0 instead of opening a window or aborting.
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove(QStringLiteral("DISPLAY"));
    environment.remove(QStringLiteral("WAYLAND_DISPLAY"));
    environment.remove(QStringLiteral("QT_QPA_PLATFORM"));
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), {QStringLiteral("--help")});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 0);
    const QString out = QString::fromUtf8(process.readAllStandardOutput());
    QVERIFY2(out.contains(QStringLiteral("--headless")) && out.contains(QStringLiteral("--out")), qPrintable(out));
  }

  void killedSessionReplaysToItsLastSnapshot() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("session"));
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(QStringLiteral(IMUCAL_WORKBENCH_PATH),
                  {QStringLiteral("--headless"), QStringLiteral("--out"), folder, QStringLiteral("--speed"),
                   QStringLiteral("20")});
    QVERIFY(process.waitForStarted());
    // Kill it in the middle of the turns (the plan takes about 420 s of data).
    QTRY_VERIFY_WITH_TIMEOUT(readSnapshot(folder) && snapshotTime(*readSnapshot(folder)) > 150.0, 60000);
    QCOMPARE(process.state(), QProcess::Running);
    process.kill();
    QVERIFY(process.waitForFinished());
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kResult)));
    const io::TermsFile last = *readSnapshot(folder);
    const double t = snapshotTime(last);
    qInfo("killed after t = %.1f s of data; last snapshot at %.1f s", t, t);

    SavedSession saved = openSessionFolder(folder);
    QVERIFY(saved.samples.back().t >= t);
    qInfo("imu.csv holds %zu samples up to %.2f s%s", saved.samples.size(), saved.samples.back().t,
          saved.cutShort ? ", its last line cut short" : "");

    // The live snapshots of the replay (the final result's history is its last pass).
    SessionController replay;
    SnapshotBatch history;
    QObject::connect(&replay, &SessionController::snapshotsArrived,
                     [&](const SnapshotBatch& batch) { history.insert(history.end(), batch.begin(), batch.end()); });
    QVERIFY(replay.openSaved(folder, 0.0));
    QTRY_VERIFY_WITH_TIMEOUT(replay.result().has_value(), 60000);
    QCOMPARE(replay.session().state(), SessionState::Results);
    const auto at = std::find_if(history.begin(), history.end(),
                                 [&](const CalibrationSnapshot& s) { return std::abs(s.t - t) < 1e-9; });
    QVERIFY2(at != history.end(), "the replay has no snapshot at the killed process's last one");
    double worst = 0.0;
    for (int i = 0; i < kBaseTermCount; ++i) worst = std::max(worst, std::abs(at->estimate(i) - last.value(i)) / at->sigma(i));
    qInfo("largest difference from the killed process's snapshot: %.3g sigma", worst);
    QVERIFY(worst < 1e-9);
    QVERIFY(last.sigma.has_value());
    QVERIFY(((*last.sigma - at->sigma).cwiseQuotient(at->sigma)).cwiseAbs().maxCoeff() < 1e-12);
  }
};

QTEST_GUILESS_MAIN(TestSessionKill)
#include "test_session_kill.moc"
