// The one writer every output goes through (atomic_file.h), tested as SQLite tests its
// I/O: a failure injected into each system call of a write in turn (the fault hook, no
// root, no LD_PRELOAD), and each time the old file must survive whole, no temporary file
// may stay, and the error must say why in the system's words. /dev/full gives the same
// error from the kernel itself for the appended file.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cerrno>
#include <sys/stat.h>

#include "imucal/io/atomic_file.h"

using namespace imucal::io;

namespace {

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("<missing>");
}

/// `bytes` of text, long enough for several write calls.
std::string text(std::size_t bytes, char fill) {
  std::string s;
  for (std::size_t i = 0; s.size() < bytes; ++i) s += fill + std::to_string(i) + "\n";
  return s;
}

/// The calls one write of `bytes` to `path` makes, in order.
std::vector<FileCall> callsOf(const std::string& path, const std::string& bytes) {
  std::vector<FileCall> calls;
  setWriteFaultHook([&](FileCall call) {
    calls.push_back(call);
    return 0;
  });
  writeFileAtomically(path, bytes);
  setWriteFaultHook({});
  return calls;
}

}  // namespace

class TestAtomicFile : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }
  /// The folder holds only `name`: no temporary file stayed.
  void onlyFileIs(const char* name) const {
    const QStringList files = QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden);
    QCOMPARE(files, QStringList{QString::fromLatin1(name)});
  }

 private slots:
  void init() {
    for (const QString& f : QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden)) QFile::remove(dir_.filePath(f));
  }
  void cleanup() { setWriteFaultHook({}); }

  void replacesTheFileAndKeepsItsPermissions() {
    const std::string target = path("out.json").toStdString();
    writeFileAtomically(target, "old");
    QVERIFY(::chmod(target.c_str(), 0640) == 0);
    const std::string bytes = text(200 * 1024, 'n');  // four write calls
    writeFileAtomically(target, bytes);
    QCOMPARE(readAll(path("out.json")), QByteArray::fromStdString(bytes));
    struct stat st {};
    QVERIFY(::stat(target.c_str(), &st) == 0);
    QCOMPARE(int(st.st_mode & 0777), 0640);
    onlyFileIs("out.json");
  }

  void everyFailedCallKeepsTheOldFile_data() {
    QTest::addColumn<int>("error");
    QTest::addColumn<QString>("reason");
    QTest::newRow("full disk") << ENOSPC << QStringLiteral("no space left on device");
    QTest::newRow("I/O error") << EIO << QStringLiteral("input/output error");
    QTest::newRow("quota") << EDQUOT << QStringLiteral("disk quota exceeded");
  }
  void everyFailedCallKeepsTheOldFile() {
    QFETCH(int, error);
    QFETCH(QString, reason);
    const std::string target = path("plan.json").toStdString();
    const std::string old = text(1000, 'o'), bytes = text(150 * 1024, 'n');
    const std::vector<FileCall> calls = callsOf(target, bytes);
    QCOMPARE(calls.size(), std::size_t{7});  // open, 3 writes, sync, close, rename
    for (std::size_t failing = 0; failing < calls.size(); ++failing) {
      writeFileAtomically(target, old);
      std::size_t call = 0;
      setWriteFaultHook([&](FileCall) { return call++ == failing ? error : 0; });
      try {
        writeFileAtomically(target, bytes);
        QFAIL(qPrintable(QStringLiteral("no error when call %1 failed").arg(failing)));
      } catch (const WriteError& e) {
        QCOMPARE(QString::fromStdString(e.reason()), reason);
        QCOMPARE(QString::fromStdString(e.what()),
                 QStringLiteral("cannot write %1: %2").arg(QString::fromStdString(target), reason));
      }
      setWriteFaultHook({});
      QCOMPARE(readAll(path("plan.json")), QByteArray::fromStdString(old));
      onlyFileIs("plan.json");
    }
  }

  void aShortWriteIsContinued() {
    // A kernel may take part of a write; the rest follows in the next call.
    const std::string target = path("log.csv").toStdString();
    const std::string bytes = text(100 * 1024, 's');
    setWriteFaultHook([](FileCall call) { return call == FileCall::Write ? kShortWrite : 0; });
    writeFileAtomically(target, bytes);
    setWriteFaultHook({});
    QCOMPARE(readAll(path("log.csv")), QByteArray::fromStdString(bytes));
  }

  void aShortWriteThenAFullDiskKeepsTheOldFile() {
    // What a nearly full disk does: part of the first write, then ENOSPC. QSaveFile saw
    // neither when its buffer flushed at commit, and left an empty file.
    const std::string target = path("spec.json").toStdString();
    writeFileAtomically(target, "{\"old\": true}");
    int writes = 0;
    setWriteFaultHook([&](FileCall call) {
      if (call != FileCall::Write) return 0;
      return writes++ == 0 ? kShortWrite : ENOSPC;
    });
    QVERIFY_EXCEPTION_THROWN(writeFileAtomically(target, "{\"new\": true}"), WriteError);
    setWriteFaultHook({});
    QCOMPARE(readAll(path("spec.json")), QByteArray("{\"old\": true}"));
    onlyFileIs("spec.json");
  }

  void aFailedNewFileLeavesNothing() {
    setWriteFaultHook([](FileCall call) { return call == FileCall::Sync ? ENOSPC : 0; });
    QVERIFY_EXCEPTION_THROWN(writeFileAtomically(path("new.json").toStdString(), "x"), WriteError);
    setWriteFaultHook({});
    QVERIFY(QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
  }

  void anAppendedFileWritesNoByteTwice() {
    // A flush that fails part way keeps the rest for the next: the rows are on the disk
    // once each (the log writer used to write its whole buffer again).
    const std::string target = path("imu.csv").toStdString();
    AppendedFile file(target);
    const std::string rows = text(100 * 1024, 'r');
    std::string pending = rows;
    int writes = 0;
    setWriteFaultHook([&](FileCall call) {
      if (call != FileCall::Write) return 0;
      return ++writes == 1 ? kShortWrite : writes == 2 ? ENOSPC : 0;
    });
    QVERIFY_EXCEPTION_THROWN(file.appendAndSync(pending), WriteError);
    QVERIFY(!pending.empty() && pending.size() < rows.size());
    QCOMPARE(readAll(path("imu.csv")).size(), qsizetype(rows.size() - pending.size()));
    setWriteFaultHook({});
    file.appendAndSync(pending);
    QVERIFY(pending.empty());
    QCOMPARE(readAll(path("imu.csv")), QByteArray::fromStdString(rows));
  }

  void theKernelsFullDiskIsSaidInItsWords() {
    if (!QFile::exists(QStringLiteral("/dev/full"))) QSKIP("no /dev/full here");
    AppendedFile full("/dev/full");
    std::string pending = "0.01,0,0,0,0,0,9.8\n";
    try {
      full.appendAndSync(pending);
      QFAIL("/dev/full took the bytes");
    } catch (const WriteError& e) {
      QCOMPARE(QString::fromStdString(e.what()), QStringLiteral("cannot write /dev/full: no space left on device"));
    }
    QCOMPARE(pending.size(), std::size_t{19});  // nothing reached it, nothing is lost
  }
};

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
