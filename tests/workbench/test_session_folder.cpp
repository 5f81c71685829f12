// The session folder's protection (session_folder.h): one session a folder (a second is
// refused while the first writes it), a new session removes what an earlier one left,
// a flush that fails part way writes no row twice, and a folder that cannot be written
// is a WriteError. The failures come from the writer's fault hook (atomic_file.h).
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cerrno>

#include "imucal/io/atomic_file.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/plan/path_planner.h"
#include "workbench/session_folder.h"

using namespace imucal;
using namespace imucal::workbench;

namespace {

void writeText(const QString& path, const char* text) {
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(text);
}

SampleBatch still(double from, int count) {
  SampleBatch samples;
  for (int k = 0; k < count; ++k) {
    ImuSample s;
    s.t = from + 0.01 * k;
    s.accel = Eigen::Vector3d(0.001 * k, -0.002, 9.80665);
    s.gyro = Eigen::Vector3d(1e-5, 2e-5 * k, -3e-5);
    samples.push_back(s);
  }
  return samples;
}

}  // namespace

class TestSessionFolder : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  SensorSpec spec_ = SensorSpec::defaults();
  Plan plan_ = planOfPath(namedPath("classic-19-position", SensorSpec::defaults()), 0.0);

 private slots:
  void cleanup() { io::setWriteFaultHook({}); }

  void aSecondSessionOnTheFolderIsRefused() {
    const QString folder = dir_.filePath(QStringLiteral("locked"));
    auto first = std::make_unique<SessionFolderWriter>(folder, spec_, plan_, std::nullopt);
    try {
      SessionFolderWriter second(folder, spec_, plan_, std::nullopt);
      QFAIL("a second writer on the same folder");
    } catch (const io::InputError& e) {
      QVERIFY2(QString::fromStdString(e.reason()).startsWith(QStringLiteral("another session writes this folder (process ")),
               e.what());
    }
    first.reset();  // the lock goes with it
    SessionFolderWriter again(folder, spec_, plan_, std::nullopt);
    QVERIFY(QFile::exists(sessionFile(folder, session_files::kLock)));
  }

  void anEarlierSessionsFilesAreRemovedFirst() {
    // Before, a rerun kept result.json and report.pdf beside the new log.
    const QString folder = dir_.filePath(QStringLiteral("rerun"));
    QVERIFY(QDir().mkpath(folder));
    for (const char* name : {session_files::kResult, session_files::kPartialResult, session_files::kReport,
                             session_files::kSnapshot, session_files::kTruth})
      writeText(sessionFile(folder, name), "an earlier session's");
    SessionFolderWriter writer(folder, spec_, plan_, std::nullopt);
    for (const char* name : {session_files::kResult, session_files::kPartialResult, session_files::kReport,
                             session_files::kSnapshot, session_files::kTruth})
      QVERIFY2(!QFile::exists(sessionFile(folder, name)), name);
    for (const char* name : {session_files::kSpec, session_files::kPlan, session_files::kLog})
      QVERIFY2(QFile::exists(sessionFile(folder, name)), name);
  }

  void aFlushThatFailsPartWayWritesNoRowTwice() {
    const QString folder = dir_.filePath(QStringLiteral("short-write"));
    SessionFolderWriter writer(folder, spec_, plan_, std::nullopt);
    const SampleBatch first = still(0.0, 3000), second = still(30.0, 3000);
    writer.append(first);
    int writes = 0;
    io::setWriteFaultHook([&](io::FileCall call) {
      if (call != io::FileCall::Write) return 0;
      return ++writes == 1 ? io::kShortWrite : ENOSPC;
    });
    QVERIFY_EXCEPTION_THROWN(writer.flush(), io::WriteError);
    QCOMPARE(writer.flushedUntil(), -std::numeric_limits<double>::infinity());
    io::setWriteFaultHook({});
    writer.append(second);
    writer.flush();
    QCOMPARE(writer.flushedUntil(), second.back().t);
    const io::ImuLog log = io::readImuLog(sessionFile(folder, session_files::kLog).toStdString(), spec_);
    QCOMPARE(log.samples.size(), first.size() + second.size());
    for (std::size_t k = 0; k < first.size(); ++k) QCOMPARE(log.samples[k].t, first[k].t);
  }

  void aFolderThatCannotBeWrittenIsAWriteError() {
    const QString folder = dir_.filePath(QStringLiteral("full"));
    io::setWriteFaultHook([](io::FileCall call) { return call == io::FileCall::Write ? ENOSPC : 0; });
    try {
      SessionFolderWriter writer(folder, spec_, plan_, std::nullopt);
      QFAIL("a folder on a full disk was written");
    } catch (const io::WriteError& e) {
      QCOMPARE(QString::fromStdString(e.reason()), QStringLiteral("no space left on device"));
    }
  }
};

QTEST_GUILESS_MAIN(TestSessionFolder)
#include "test_session_folder.moc"
