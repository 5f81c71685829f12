// The command line's faults (issue 24): every output that cannot be written keeps the
// old file and exits 1 with "cannot write FILE: reason" (a file-size limit, EFBIG, set
// with prlimit: no root, no LD_PRELOAD); turns faster than a sample can follow are
// refused in a plan and warned about in a log; a result with terms not observable is
// marked, and apply refuses those terms unless told; the smaller checks of the issue.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/units.h"
#include "simulation_support.h"
#include "test_support.h"

using namespace imucal;

namespace {

struct Run {
  int exitCode = -1;
  QString out, err;
};

/// `imucal arguments`; with `fileLimit` > 0 no file of it may grow past that many
/// bytes (a full disk: writes beyond fail with EFBIG, SIGXFSZ ignored).
Run runImucal(const QStringList& arguments, int fileLimit = 0) {
  QProcess p;
  if (fileLimit > 0) {
    QStringList shell{QStringLiteral("-c"),
                      QStringLiteral("trap '' XFSZ; exec prlimit --fsize=%1 -- \"$0\" \"$@\"").arg(fileLimit),
                      QStringLiteral(IMUCAL_CLI_PATH)};
    p.start(QStringLiteral("/bin/sh"), shell + arguments);
  } else {
    p.start(QStringLiteral(IMUCAL_CLI_PATH), arguments);
  }
  if (!p.waitForFinished(15 * 60 * 1000)) {  // a hang guard only
    p.kill();
    p.waitForFinished();
    return {};
  }
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

const QString kPreset = QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");

}  // namespace

class TestCliFaults : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString path(const QString& name) const { return dir_.filePath(name); }
  QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

  /// A spec file: Table 1 with `changes` applied to its JSON.
  QString specWith(const char* name, const std::function<void(QJsonObject&)>& change) {
    QJsonObject root = QJsonDocument::fromJson(readAll(kPreset)).object();
    change(root);
    imucal::io::testing::writeFixture(path(name), QJsonDocument(root).toJson());
    return path(name);
  }

  /// Writes a log of `spec` along `path` (simulated in this process, so that the
  /// command line's checks do not stand in the way).
  QString simulatedLog(const char* name, const SensorSpec& spec, const RotationSequence& sequence) {
    const auto samples = testing::simulateSession(spec, sequence, drawTrueErrors(spec, 1), 1);
    io::writeImuLog(path(name).toStdString(), samples, {"a test's log"});
    return path(name);
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // A session with every face down, for the commands that need still poses.
    const Run simulate = runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--path"),
                                    QStringLiteral("six-position-hand"), QStringLiteral("--out"), path("faces.csv"),
                                    QStringLiteral("--truth"), path("faces-truth.json")});
    QVERIFY2(simulate.exitCode == 0, qPrintable(simulate.err));
  }

  void aFullDiskKeepsTheOldFile_data() {
    QTest::addColumn<QStringList>("arguments");  // "@out": the file written
    const QString spec = QStringLiteral("--spec"), out = QStringLiteral("--out"), log = QStringLiteral("--log");
    QTest::newRow("plan") << QStringList{QStringLiteral("plan"), spec, kPreset, out, QStringLiteral("@out")};
    QTest::newRow("analyze") << QStringList{QStringLiteral("analyze"), spec, kPreset, QStringLiteral("--path"),
                                            QStringLiteral("classic-19-position"), out, QStringLiteral("@out")};
    QTest::newRow("simulate") << QStringList{QStringLiteral("simulate"), spec, kPreset, QStringLiteral("--rotations"),
                                             QStringLiteral("+x"), out, QStringLiteral("@out"), QStringLiteral("--truth"),
                                             QStringLiteral("@dir/never.json")};
    QTest::newRow("inspect --out") << QStringList{QStringLiteral("inspect"), spec, kPreset, log, QStringLiteral("@faces"),
                                                  out, QStringLiteral("@out")};
    QTest::newRow("multipos") << QStringList{QStringLiteral("multipos"), spec, kPreset, log, QStringLiteral("@faces"), out,
                                             QStringLiteral("@out")};
    QTest::newRow("sixpos") << QStringList{QStringLiteral("sixpos"), spec, kPreset, log, QStringLiteral("@faces"), out,
                                           QStringLiteral("@out")};
    QTest::newRow("calibrate") << QStringList{QStringLiteral("calibrate"), spec, kPreset, log, QStringLiteral("@faces"),
                                              out, QStringLiteral("@out")};
    QTest::newRow("apply") << QStringList{QStringLiteral("apply"), QStringLiteral("--cal"), QStringLiteral("@truth"),
                                          QStringLiteral("--in"), QStringLiteral("@faces"), out, QStringLiteral("@out")};
  }
  void aFullDiskKeepsTheOldFile() {
    // Before: each output smaller than Qt's buffer became an empty file with exit 0, and
    // a larger one exit 2 "Unknown error".
    QFETCH(QStringList, arguments);
    const QString target = path("out.file");
    imucal::io::testing::writeFixture(target, "the old file\n");
    for (QString& a : arguments) {
      a.replace(QStringLiteral("@out"), target).replace(QStringLiteral("@faces"), path("faces.csv"));
      a.replace(QStringLiteral("@truth"), path("faces-truth.json")).replace(QStringLiteral("@dir"), dir_.path());
    }
    const Run r = runImucal(arguments, 1024);
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QStringLiteral("cannot write %1: file too large").arg(target)), qPrintable(r.err));
    QCOMPARE(readAll(target), QByteArray("the old file\n"));
    QVERIFY(!QFile::exists(path("never.json")));
    for (const QString& f : QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden))
      QVERIFY2(!f.endsWith(QLatin1String(".tmp")), qPrintable(f));
  }

  void aTurnFasterThanTheSamplesIsRefusedForAPlan() {
    // 1000 deg/s at 100 Hz: 13 deg a sample at the turns' peak; at 400 Hz, 3.3 deg.
    const auto fast = [](double rate) {
      return [rate](QJsonObject& root) {
        root.insert(QStringLiteral("sample_rate_hz"), rate);
        QJsonObject plan = root.value(QStringLiteral("plan")).toObject();
        plan.insert(QStringLiteral("rotation_rate_deg_s"), 1000);
        root.insert(QStringLiteral("plan"), plan);
      };
    };
    const QString slow = specWith("fast-100.json", fast(100)), quick = specWith("fast-400.json", fast(400));
    const Run plan = runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), slow, QStringLiteral("--out"), path("p.json")});
    QCOMPARE(plan.exitCode, 2);
    QVERIFY2(plan.err.contains(QStringLiteral("plan.rotation_rate_deg_s: the turns would peak at 1333 deg/s, 13.3 deg "
                                              "between samples at 100 Hz")),
             qPrintable(plan.err));
    QVERIFY(!QFile::exists(path("p.json")));
    const Run simulate = runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), slow, QStringLiteral("--rotations"),
                                    QStringLiteral("+x,+y"), QStringLiteral("--out"), path("fast.csv"),
                                    QStringLiteral("--truth"), path("fast.json")});
    QCOMPARE(simulate.exitCode, 2);
    QVERIFY2(simulate.err.contains(QStringLiteral("turn 1 (+x): the turns would peak at 1333 deg/s")), qPrintable(simulate.err));
    QVERIFY(!QFile::exists(path("fast.csv")));
    const Run analyze = runImucal({QStringLiteral("analyze"), QStringLiteral("--spec"), slow, QStringLiteral("--rotations"),
                                   QStringLiteral("+x"), QStringLiteral("--out"), path("a.json")});
    QCOMPARE(analyze.exitCode, 2);
    QCOMPARE(runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), quick, QStringLiteral("--out"), path("p.json")}).exitCode,
             0);
  }

  void everyMethodHonoursTheTimeLimit_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("greedy") << "greedy";
    QTest::newRow("beam") << "beam";
    QTest::newRow("shortest") << "shortest";
  }
  void everyMethodHonoursTheTimeLimit() {
    // max_rotations 10,000 and a target no plan reaches: greedy ignored --time-limit.
    QFETCH(QString, method);
    const QString spec = specWith("unreachable.json", [](QJsonObject& root) {
      QJsonObject plan = root.value(QStringLiteral("plan")).toObject();
      plan.insert(QStringLiteral("target_observability"), 1000);
      plan.insert(QStringLiteral("max_rotations"), 10000);
      root.insert(QStringLiteral("plan"), plan);
    });
    const Run r = runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), spec, QStringLiteral("--method"), method,
                             QStringLiteral("--time-limit"), QStringLiteral("2"), QStringLiteral("--out"), path("u.json")});
    QCOMPARE(r.exitCode, 0);
    const QRegularExpressionMatch planned =
        QRegularExpression(QStringLiteral("ended on time_limit; planned in ([0-9.]+) s")).match(r.out);
    QVERIFY2(planned.hasMatch(), qPrintable(r.out.right(1500)));
#if defined(__SANITIZE_ADDRESS__)
    const double late = 0.25;  // a greedy step takes some 90 ms sanitized
#else
    const double late = 0.10;
#endif
    QVERIFY2(planned.captured(1).toDouble() <= 2.0 * (1.0 + late), qPrintable(planned.captured(0)));
  }

  void aLogOfSuchTurnsIsWarnedAbout() {
    SensorSpec spec = io::readSensorSpec(kPreset.toStdString());
    spec.plan.rotationRate = 1000.0 * units::kDeg;
    const QString log = simulatedLog("aliased.csv", spec, rotationsPath("+x,+y,-z", spec));
    const Run inspect = runImucal({QStringLiteral("inspect"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log});
    QCOMPARE(inspect.exitCode, 0);
    QVERIFY2(inspect.out.contains(QStringLiteral("warning: the gyro turns up to 13.")) &&
                 inspect.out.contains(QStringLiteral("deg between two samples")),
             qPrintable(inspect.out));
    const Run calibrate = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                                     log, QStringLiteral("--out"), path("aliased.json")});
    QVERIFY2(calibrate.err.contains(QStringLiteral("aliased.csv: warning: the gyro turns up to 13.")),
             qPrintable(calibrate.err));
  }

  void aResultWithTermsNotObservableIsMarkedAndNotApplied() {
    // A unit that never moved: most terms keep their prior.
    const SensorSpec spec = io::readSensorSpec(kPreset.toStdString());
    RotationSequence still;
    still.initialStill = 120.0;
    const QString log = simulatedLog("still.csv", spec, still);
    const Run calibrate = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                                     log, QStringLiteral("--out"), path("still.json")});
    QVERIFY2(calibrate.exitCode == 0, qPrintable(calibrate.err));
    QVERIFY2(calibrate.err.contains(QStringLiteral("terms are not observable in this log (marked so in ")),
             qPrintable(calibrate.err));
    const QJsonArray marked = QJsonDocument::fromJson(readAll(path("still.json")))
                                  .object()
                                  .value(QStringLiteral("status"))
                                  .toObject()
                                  .value(QStringLiteral("not_observable"))
                                  .toArray();
    QVERIFY2(marked.size() >= 15, qPrintable(QString::number(marked.size())));
    const QStringList apply{QStringLiteral("apply"), QStringLiteral("--cal"), path("still.json"), QStringLiteral("--in"),
                            log, QStringLiteral("--out"), path("corrected.csv")};
    const Run refused = runImucal(apply);
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(QStringLiteral("still.json: status.not_observable: ")) &&
                 refused.err.contains(QStringLiteral("--allow-unobservable")),
             qPrintable(refused.err));
    QVERIFY(!QFile::exists(path("corrected.csv")));
    const Run allowed = runImucal(apply + QStringList{QStringLiteral("--allow-unobservable")});
    QVERIFY2(allowed.exitCode == 0, qPrintable(allowed.err));
    QVERIFY(allowed.err.contains(QStringLiteral("warning: using terms that are not observable")));
  }

  void theSmallerChecks_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("expected");  // in stderr, or stdout for inspect
    QStringList many;
    for (int i = 0; i < 10001; ++i) many << QStringLiteral("+x");
    QTest::newRow("10,001 rotations") << QStringList{QStringLiteral("analyze"), QStringLiteral("--spec"), kPreset,
                                                     QStringLiteral("--rotations"), many.join(QLatin1Char(',')),
                                                     QStringLiteral("--out"), QStringLiteral("@dir/a.json")}
                                      << 2 << "--rotations: 10001 steps, more than the limit of 10000";
    QTest::newRow("multipos --out first")
        << QStringList{QStringLiteral("multipos"), QStringLiteral("--spec"), QStringLiteral("@dir/none.json"), QStringLiteral("--log"),
                       QStringLiteral("@dir/none.csv"), QStringLiteral("--out"), QStringLiteral("/proc/m.json")}
        << 2 << "/proc/m.json: --out: cannot write in the folder";
    QTest::newRow("latitude 90") << QStringList{QStringLiteral("plan"), QStringLiteral("--spec"), QStringLiteral("@pole"),
                                                QStringLiteral("--out"), QStringLiteral("@dir/p.json")}
                                 << 2 << "site.latitude_deg: must lie between -89.99 and 89.99 (at a pole north is not defined)";
    QTest::newRow("a 400 Hz spec on a 100 Hz log")
        << QStringList{QStringLiteral("inspect"), QStringLiteral("--spec"), QStringLiteral("@fast"), QStringLiteral("--log"),
                       QStringLiteral("@faces")}
        << 0 << "warning: the samples come at 100 Hz, and the spec's sample_rate_hz says 400";
    QTest::newRow("rad/s labelled deg/s")
        << QStringList{QStringLiteral("inspect"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                       QStringLiteral("@mislabelled")}
        << 0 << "are the gyro columns in rad/s (gx_rad_s)?";
  }
  void theSmallerChecks() {
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    QFETCH(QString, expected);
    const QString pole = specWith("pole.json", [](QJsonObject& root) {
      QJsonObject site = root.value(QStringLiteral("site")).toObject();
      site.insert(QStringLiteral("latitude_deg"), 90);
      root.insert(QStringLiteral("site"), site);
    });
    const QString fast = specWith("rate-400.json", [](QJsonObject& root) { root.insert(QStringLiteral("sample_rate_hz"), 400); });
    QByteArray mislabelled = readAll(path("faces.csv"));
    mislabelled.replace("gx_rad_s,gy_rad_s,gz_rad_s", "gx_deg_s,gy_deg_s,gz_deg_s");
    imucal::io::testing::writeFixture(path("mislabelled.csv"), mislabelled);
    for (QString& a : arguments) {
      a.replace(QStringLiteral("@dir"), dir_.path()).replace(QStringLiteral("@pole"), pole);
      a.replace(QStringLiteral("@fast"), fast).replace(QStringLiteral("@faces"), path("faces.csv"));
      a.replace(QStringLiteral("@mislabelled"), path("mislabelled.csv"));
    }
    const Run r = runImucal(arguments);
    QCOMPARE(r.exitCode, exitCode);
    const QString said = r.err + r.out;
    QVERIFY2(said.contains(expected), qPrintable(said));
  }
};

QTEST_GUILESS_MAIN(TestCliFaults)
#include "test_cli_faults.moc"
