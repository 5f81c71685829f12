// The headless run's faults (issue 24): SIGINT and SIGTERM keep the samples and give the
// partial result, as Stop does; a second run on a folder in use is refused; a rerun
// removes the earlier result before anything else; a folder file that cannot be written
// fails the run (exit 1, a file-size limit set with prlimit: no root); an empty --out
// is refused instead of writing into the working folder.
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "imucal/io/calibration_result_reader.h"
#include "imucal/io/terms_json.h"
#include "workbench/session_folder.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

double snapshotTime(const QString& folder) {
  const QString path = sessionFile(folder, session_files::kSnapshot);
  if (!QFile::exists(path)) return -1.0;
  try {
    return io::readTermsFile(path.toStdString()).extra.value(QStringLiteral("t_s")).toDouble();
  } catch (const std::exception&) {
    return -1.0;
  }
}

QStringList headless(const QString& folder, const char* speed) {
  return {QStringLiteral("--headless"), QStringLiteral("--out"), folder, QStringLiteral("--speed"), QString::fromLatin1(speed)};
}

}  // namespace

class TestHeadlessFaults : public QObject {
  Q_OBJECT

 private slots:
  void aSignalKeepsThePartialResult_data() {
    QTest::addColumn<int>("signal");
    QTest::newRow("SIGINT") << int(SIGINT);
    QTest::newRow("SIGTERM") << int(SIGTERM);
  }
  void aSignalKeepsThePartialResult() {
    // Before, the signal ended the process at once: no partial result, and up to 0.5 s
    // of samples not in imu.csv.
    QFETCH(int, signal);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("session"));
    QProcess process;
    process.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), headless(folder, "20"));
    QVERIFY(process.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(snapshotTime(folder) > 100.0, 60000);
    QCOMPARE(::kill(pid_t(process.processId()), signal), 0);
    QVERIFY(process.waitForFinished(120000));
    const QString out = QString::fromLocal8Bit(process.readAllStandardOutput());
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 128 + signal);
    QVERIFY2(out.contains(QStringLiteral("partial result: ")), qPrintable(out.right(2000)));
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kPartialResult)));
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kReport)));
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kResult)));
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kLock)));
    // The result's samples are all in imu.csv.
    const SavedSession saved = openSessionFolder(folder);
    QVERIFY(!saved.cutShort);
    const io::CalibrationResultFile result =
        io::readCalibrationResult(sessionFile(folder, session_files::kPartialResult).toStdString());
    QVERIFY(!result.run.history.empty());
    qInfo("stopped at %.2f s of data; the partial result's history ends at %.2f s", saved.samples.back().t,
          result.run.history.back().t);
    QVERIFY(saved.samples.back().t >= result.run.history.back().t);
  }

  void aFolderInUseIsRefused() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("session"));
    QProcess first;
    first.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), headless(folder, "1"));
    QVERIFY(first.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(sessionFile(folder, session_files::kLog)), 60000);
    QProcess second;
    second.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), headless(folder, "0"));
    QVERIFY(second.waitForFinished(60000));
    const QString out = QString::fromLocal8Bit(second.readAllStandardOutput());
    QCOMPARE(second.exitCode(), 2);
    QVERIFY2(out.contains(QStringLiteral("another session writes this folder")), qPrintable(out));
    QCOMPARE(first.state(), QProcess::Running);
    first.kill();
    QVERIFY(first.waitForFinished());
  }

  void aRerunRemovesTheEarlierResultFirst() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("session"));
    QVERIFY(QDir().mkpath(folder));
    for (const char* name : {session_files::kResult, session_files::kReport}) {
      QFile file(sessionFile(folder, name));
      QVERIFY(file.open(QIODevice::WriteOnly) && file.write("another seed's") > 0);
    }
    QProcess process;
    process.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), headless(folder, "1"));
    QVERIFY(process.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(sessionFile(folder, session_files::kLog)), 60000);
    process.kill();  // as a crash would
    QVERIFY(process.waitForFinished());
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kResult)));
    QVERIFY(!QFile::exists(sessionFile(folder, session_files::kReport)));
  }

  void aFolderThatCannotBeWrittenFailsTheRun() {
    // imu.csv may grow to 200 kB (about 20 s of samples): then every write fails, as on
    // a full disk. Before, the run exited 0 and printed "report: ... (0 pages)".
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("session"));
    QProcess process;
    process.start(QStringLiteral("/bin/sh"), QStringList{QStringLiteral("-c"),
                                                         QStringLiteral("trap '' XFSZ; exec prlimit --fsize=200000 -- \"$0\" \"$@\""),
                                                         QStringLiteral(IMUCAL_WORKBENCH_PATH)} +
                                                 headless(folder, "0"));
    QVERIFY(process.waitForFinished(300000));
    const QString out = QString::fromLocal8Bit(process.readAllStandardOutput());
    QCOMPARE(process.exitCode(), 1);
    QVERIFY2(out.contains(QStringLiteral("cannot write %1: file too large").arg(sessionFile(folder, session_files::kLog))),
             qPrintable(out.right(2000)));
    QVERIFY2(!out.contains(QStringLiteral("report: ")), qPrintable(out.right(2000)));
  }

  void anEmptyOutIsRefused() {
    QTemporaryDir dir;
    QProcess process;
    process.setWorkingDirectory(dir.path());
    process.start(QStringLiteral(IMUCAL_WORKBENCH_PATH), {QStringLiteral("--headless"), QStringLiteral("--out"), QString()});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 2);
    QVERIFY(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty());
  }
};

QTEST_GUILESS_MAIN(TestHeadlessFaults)
#include "test_headless_faults.moc"
