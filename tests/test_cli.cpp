// The imucal command line as a user meets it: help, exit codes, a whole simulate run,
// and bad input that must give exit code 2, a message with file, line and reason, and
// no output file.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "imucal/sim/imu_simulator.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/model/units.h"
#include "test_support.h"

namespace {

struct Run {
  int exitCode = -1;
  QString out, err;
};

Run runImucal(const QStringList& arguments) {
  QProcess p;
  p.start(QStringLiteral(IMUCAL_CLI_PATH), arguments);
  // A hang guard only: a calibration of 87,000 samples takes 3 s in Release and over
  // two minutes sanitized with the slow unwinder on a busy machine.
  if (!p.waitForFinished(15 * 60 * 1000)) {
    p.kill();
    p.waitForFinished();
    return {-1, {}, QStringLiteral("imucal %1 did not finish in 15 minutes").arg(arguments.join(QLatin1Char(' ')))};
  }
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

const QString kPreset = QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");


}  // namespace

class TestCli : public QObject {
  Q_OBJECT
 private slots:
  void init() {  // a fresh folder for every test and data row
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
  }
  void toolHelpAndUsageErrors();
  void commandHelp_data();
  void commandHelp();
  void simulateWritesLogAndTruth();
  void simulateIsReproducible();
  void inspectListsStillPeriods();
  void badSimulateInput_data();
  void badSimulateInput();
  void badLogInput_data();
  void badLogInput();
  void planWritesAPlanThatSimulateReads();
  void analyzeNamesTheTermsBelowTarget();
  void unplannableSpecGivesExitTwo();
  void calibrateWritesTheResult();
  void calibrateStartsAtTheFirstLongStill();
  void calibrateWithoutAFixedPointWritesItMarkedExitThree();
  void sixposAndCompareShowBothAgainstTruth();
  void sixposFromARateTable();
  void sixposNamesMissingPoses();
  void applyWithTheTruthGivesTheIdealSignals();
  void exportWritesEveryFormatAndRefusesBadUse();
  void noiseWritesTheFiguresAndKalibrsImuYaml();
  void applyRefusesABadCalibration_data();
  void applyRefusesABadCalibration();
  void reproducersGiveExitTwoAndWriteNothing_data();
  void reproducersGiveExitTwoAndWriteNothing();
  void outputPathsAreCheckedBeforeAnyWork_data();
  void outputPathsAreCheckedBeforeAnyWork();

 private:
  QString path(const QString& name) const { return dir_->filePath(name); }
  std::unique_ptr<QTemporaryDir> dir_;
};

void TestCli::toolHelpAndUsageErrors() {
  const Run help = runImucal({QStringLiteral("--help")});
  QCOMPARE(help.exitCode, 0);
  QVERIFY(help.out.contains(QStringLiteral("simulate")));
  QVERIFY(help.out.contains(QStringLiteral("inspect")));
  QCOMPARE(runImucal({}).exitCode, 2);
  const Run unknown = runImucal({QStringLiteral("frobnicate")});
  QCOMPARE(unknown.exitCode, 2);
  QVERIFY(unknown.err.contains(QStringLiteral("unknown command 'frobnicate'")));
}

void TestCli::commandHelp_data() {
  QTest::addColumn<QString>("command");
  QTest::addColumn<QString>("mentions");
  QTest::newRow("simulate") << "simulate" << "--rotations";
  QTest::newRow("inspect") << "inspect" << "--log";
}

void TestCli::commandHelp() {
  QFETCH(QString, command);
  QFETCH(QString, mentions);
  const Run r = runImucal({command, QStringLiteral("--help")});
  QCOMPARE(r.exitCode, 0);
  QVERIFY2(r.out.contains(mentions), qPrintable(r.out));
  QVERIFY(r.out.contains(QStringLiteral("--spec")));
}

void TestCli::simulateWritesLogAndTruth() {
  const Run r = runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                        QStringLiteral("+x,-y"), QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--out"),
                        path(QStringLiteral("log.csv")), QStringLiteral("--truth"), path(QStringLiteral("truth.json"))});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  QVERIFY(r.out.contains(QStringLiteral("18001 samples")));
  const imucal::SensorSpec spec = imucal::io::readSensorSpec(kPreset.toStdString());
  const imucal::io::ImuLog log = imucal::io::readImuLog(path(QStringLiteral("log.csv")).toStdString(), spec);
  QCOMPARE(log.samples.size(), std::size_t(18001));  // 60 s + 2 x 30 s + 60 s at 100 Hz
  QCOMPARE(log.samples.back().t, 180.0);
  const imucal::io::TermsFile truth = imucal::io::readTermsFile(path(QStringLiteral("truth.json")).toStdString());
  QVERIFY(!truth.sigma.has_value());
  QVERIFY(truth.value.cwiseAbs().maxCoeff() > 0.0);
  QCOMPARE(truth.extra.value(QStringLiteral("seed")).toString(), QStringLiteral("3"));
}

void TestCli::simulateIsReproducible() {
  const auto run = [this](const QString& seed, const QString& name) {
    return runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                   QStringLiteral("+z"), QStringLiteral("--seed"), seed, QStringLiteral("--out"), path(name + QStringLiteral(".csv")),
                   QStringLiteral("--truth"), path(name + QStringLiteral(".json"))})
        .exitCode;
  };
  QCOMPARE(run(QStringLiteral("5"), QStringLiteral("a")), 0);
  QCOMPARE(run(QStringLiteral("5"), QStringLiteral("b")), 0);
  QCOMPARE(run(QStringLiteral("6"), QStringLiteral("c")), 0);
  const auto bytes = [this](const QString& name) {
    QFile f(path(name));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  };
  // Same seed, same bytes but for the comment naming the truth file.
  QCOMPARE(bytes(QStringLiteral("a.csv")).mid(bytes(QStringLiteral("a.csv")).indexOf("t_s")),
           bytes(QStringLiteral("b.csv")).mid(bytes(QStringLiteral("b.csv")).indexOf("t_s")));
  QVERIFY(bytes(QStringLiteral("a.csv")).mid(200) != bytes(QStringLiteral("c.csv")).mid(200));
}

void TestCli::inspectListsStillPeriods() {
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                   QStringLiteral("+x,-y"), QStringLiteral("--out"), path(QStringLiteral("s.csv")), QStringLiteral("--truth"),
                   path(QStringLiteral("s.json"))})
               .exitCode,
           0);
  const Run r = runImucal({QStringLiteral("inspect"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                        path(QStringLiteral("s.csv")), QStringLiteral("--out"), path(QStringLiteral("summary.json"))});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  QVERIFY(QFile::exists(path(QStringLiteral("summary.json"))));
  // The preset has no dwell: two still periods, -z down at the start and -y down after
  // +90 deg about +x and +90 deg about -y.
  QCOMPARE(r.out.count(QStringLiteral("  -z  ")), 1);
  QCOMPARE(r.out.count(QStringLiteral("  -y  ")), 1);
  QCOMPARE(r.out.count(QRegularExpression(QStringLiteral("^ +\\d+ +\\d+\\.\\d+ +\\d+\\.\\d+ +[+-][xyz] "),
                                          QRegularExpression::MultilineOption)),
           2);
}

void TestCli::badSimulateInput_data() {
  QTest::addColumn<QString>("specText");  // empty: use the preset
  QTest::addColumn<QStringList>("pathArgs");
  QTest::addColumn<QString>("expected");
  const QString good = QStringLiteral("+x");
  QTest::newRow("negative noise") << "{\n  \"gyro\": {\n    \"arw_deg_sqrt_h\": -0.25\n  }\n}\n"
                                  << QStringList{QStringLiteral("--rotations"), good}
                                  << "spec.json:3: gyro.arw_deg_sqrt_h: must not be negative";
  QTest::newRow("unknown key") << "{\n  \"name\": \"x\",\n  \"sampel_rate_hz\": 100\n}\n"
                               << QStringList{QStringLiteral("--rotations"), good} << "spec.json:3: sampel_rate_hz: unknown key";
  QTest::newRow("syntax error") << "{\n  \"name\": \"x\",\n  \"gyro\": {\"bias_deg_h\": 20,,}\n}\n"
                                << QStringList{QStringLiteral("--rotations"), good} << "spec.json:3:";
  QTest::newRow("bad rotation") << QString() << QStringList{QStringLiteral("--rotations"), QStringLiteral("+x,+w")}
                                << "rotation 2 '+w' is not a body axis";
  QTest::newRow("unknown path") << QString() << QStringList{QStringLiteral("--path"), QStringLiteral("spiral")}
                                << "unknown path 'spiral'";
  QTest::newRow("two paths") << QString() << QStringList{QStringLiteral("--path"), QStringLiteral("classic-19-position"), QStringLiteral("--rotations"), good}
                             << "exactly one of --plan, --path and --rotations";
  QTest::newRow("bad plan") << QString() << QStringList{QStringLiteral("--plan"), QStringLiteral("@plan")} << "plan.json:";
  QTest::newRow("rotations for more than a day")  // 3000 turns of 30 s
      << QString() << QStringList{QStringLiteral("--rotations"), QStringLiteral("+x,").repeated(2999) + QStringLiteral("+x")}
      << "--rotations: the plan would last 90120 s, more than the limit of 86400 s (a day)";
  QTest::newRow("bad seed") << QString() << QStringList{QStringLiteral("--rotations"), good, QStringLiteral("--seed"), QStringLiteral("x1")}
                            << "--seed must be a whole number";
}

void TestCli::badSimulateInput() {
  QFETCH(QString, specText);
  QFETCH(QStringList, pathArgs);
  QFETCH(QString, expected);
  QString spec = kPreset;
  if (!specText.isEmpty()) {
    spec = path(QStringLiteral("spec.json"));
    imucal::io::testing::writeFixture(spec, specText.toUtf8());
  }
  for (QString& a : pathArgs)
    if (a == QLatin1String("@plan")) {
      a = path(QStringLiteral("plan.json"));
      imucal::io::testing::writeFixture(a, "{\"steps\": [{\"axis\": \"q\", \"sign\": 1, \"angle_deg\": 90}]}\n");
    }
  const QString log = path(QStringLiteral("out.csv")), truth = path(QStringLiteral("out.json"));
  const Run r = runImucal(QStringList{QStringLiteral("simulate"), QStringLiteral("--spec"), spec} + pathArgs +
                       QStringList{QStringLiteral("--out"), log, QStringLiteral("--truth"), truth});
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(expected), qPrintable(r.err));
  QVERIFY(!QFile::exists(log));
  QVERIFY(!QFile::exists(truth));
}

void TestCli::badLogInput_data() {
  QTest::addColumn<QByteArray>("log");
  QTest::addColumn<QString>("expected");  // after "log.csv:"
  const QByteArray header = "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n";
  const QByteArray row0 = "0.00,0,0,0,0,0,9.8\n", row1 = "0.01,0,0,0,0,0,9.8\n";
  QTest::newRow("missing column") << QByteArray("t_s,gx_rad_s,gy_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n0,0,0,0,0,9.8\n") << "1:";
  QTest::newRow("unknown unit") << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_furlong,ax_m_s2,ay_m_s2,az_m_s2\n") + row0 << "1:";
  QTest::newRow("NaN") << header + row0 + "0.01,0,nan,0,0,0,9.8\n" << "3:";
  QTest::newRow("text in a number") << header + row0 + "0.01,0,0,0,0,zero,9.8\n" << "3:";
  QTest::newRow("backward time") << header + row0 + row1 + "0.005,0,0,0,0,0,9.8\n" << "4:";
  QTest::newRow("repeated time") << header + row0 + row1 + row1 << "4:";
  QTest::newRow("empty file") << QByteArray() << "";
  QTest::newRow("header only") << QByteArray("# a comment\n") + header << "";
  QTest::newRow("truncated last line") << header + row0 + row1 + "0.02,0,0" << "4:";
  QTest::newRow("unit mistake") << QByteArray("t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n0,0,0,0,0,0,1.0\n0.01,0,0,0,0,0,1.0\n") << "1:";
}

void TestCli::badLogInput() {
  QFETCH(QByteArray, log);
  QFETCH(QString, expected);
  imucal::io::testing::writeFixture(path(QStringLiteral("log.csv")), log);
  const QString summary = path(QStringLiteral("summary.json"));
  const Run r = runImucal({QStringLiteral("inspect"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                        path(QStringLiteral("log.csv")), QStringLiteral("--out"), summary});
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(QStringLiteral("log.csv:") + expected), qPrintable(r.err));
  // A reason follows the location.
  QVERIFY2(r.err.trimmed().length() > r.err.indexOf(QStringLiteral("log.csv:")) + 12, qPrintable(r.err));
  QVERIFY(!QFile::exists(summary));
}

void TestCli::planWritesAPlanThatSimulateReads() {
  const Run plan = runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), kPreset, QStringLiteral("--out"),
                              path(QStringLiteral("p.json"))});
  QVERIFY2(plan.exitCode == 0, qPrintable(plan.err));
  QVERIFY(plan.out.contains(QStringLiteral("ended on target")));
  // The plan file is a path for simulate: same total time as the plan says.
  const Run sim = runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--plan"),
                             path(QStringLiteral("p.json")), QStringLiteral("--out"), path(QStringLiteral("s.csv")),
                             QStringLiteral("--truth"), path(QStringLiteral("t.json"))});
  QVERIFY2(sim.exitCode == 0, qPrintable(sim.err));
  QFile f(path(QStringLiteral("p.json")));
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QJsonObject planJson = QJsonDocument::fromJson(f.readAll()).object();
  const double total = planJson.value(QStringLiteral("total_time_s")).toDouble();
  QVERIFY(sim.out.contains(QStringLiteral(", %1 s;").arg(total, 0, 'f', 1)));
  QCOMPARE(planJson.value(QStringLiteral("steps")).toArray().first().toObject().value(QStringLiteral("down")).toString(),
           QStringLiteral("-y"));
}

void TestCli::analyzeNamesTheTermsBelowTarget() {
  const Run r = runImucal({QStringLiteral("analyze"), QStringLiteral("--spec"), kPreset, QStringLiteral("--path"),
                           QStringLiteral("classic-19-position"), QStringLiteral("--out"), path(QStringLiteral("a.json"))});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  QVERIFY(r.out.contains(QRegularExpression(QStringLiteral("Kgzz .*below target"))));
  QVERIFY(r.out.contains(QStringLiteral("1340.0 s")));
  QFile f(path(QStringLiteral("a.json")));
  QVERIFY(f.open(QIODevice::ReadOnly));
  const QJsonObject terms = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("terms")).toObject();
  QCOMPARE(terms.size(), 21);
  QVERIFY(terms.value(QStringLiteral("Bax")).toObject().value(QStringLiteral("observability")).toDouble() > 10.0);
}

void TestCli::unplannableSpecGivesExitTwo() {
  const QString spec = path(QStringLiteral("spec.json"));
  imucal::io::testing::writeFixture(spec, "{\"plan\": {\"target_observability\": 1}}\n");
  const QString out = path(QStringLiteral("p.json"));
  const Run r = runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), spec, QStringLiteral("--out"), out});
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(QStringLiteral("spec.json: the spec cannot be planned: plan.target_observability: must be greater than 1")),
           qPrintable(r.err));
  QVERIFY(!QFile::exists(out));
}

void TestCli::calibrateWritesTheResult() {
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x,+y"), QStringLiteral("--out"), path(QStringLiteral("s.csv")), QStringLiteral("--truth"),
                      path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  const Run r = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                           path(QStringLiteral("s.csv")), QStringLiteral("--truth"), path(QStringLiteral("t.json")),
                           QStringLiteral("--out"), path(QStringLiteral("r.json"))});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  // Two turns about x and y leave the z scale factor unobserved: said by name.
  QVERIFY(r.out.contains(QRegularExpression(QStringLiteral("Kgzz .*NOT OBSERVABLE"))));
  const imucal::io::TermsFile result = imucal::io::readTermsFile(path(QStringLiteral("r.json")).toStdString());
  QVERIFY(result.sigma.has_value());
  const QJsonObject status = result.extra.value(QStringLiteral("status")).toObject();
  QVERIFY(status.value(QStringLiteral("not_observable")).toArray().contains(QStringLiteral("Kgzz")));
  const QJsonObject history = result.extra.value(QStringLiteral("history")).toObject();
  QCOMPARE(history.value(QStringLiteral("t_s")).toArray().size(), 1801);  // 180 s at 10 Hz
  QCOMPARE(history.value(QStringLiteral("sigma")).toObject().value(QStringLiteral("Bgx")).toArray().size(), 1801);
  QVERIFY(result.extra.value(QStringLiteral("compensation")).toObject().contains(QStringLiteral("gyro_correction")));
}

void TestCli::calibrateStartsAtTheFirstLongStill() {
  // A log cut 65 s in starts in the middle of the first turn: the filter starts at the
  // final still (60 s) and says so.
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x,+y"), QStringLiteral("--out"), path(QStringLiteral("s.csv")), QStringLiteral("--truth"),
                      path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  const QString result = path(QStringLiteral("r.json"));
  const Run cut = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                             path(QStringLiteral("s.csv")), QStringLiteral("--start"), QStringLiteral("65"),
                             QStringLiteral("--out"), result});
  QVERIFY2(cut.exitCode == 0, qPrintable(cut.err));
  QVERIFY2(cut.out.contains(QStringLiteral("the filter starts at t = ")), qPrintable(cut.out));
  QFile::remove(result);

  // A spec that asks for a longer still than the log has anywhere: exit 2, nothing written.
  imucal::SensorSpec spec = imucal::io::readSensorSpec(kPreset.toStdString());
  spec.filter.startStill = 100.0;
  const QString longStart = path(QStringLiteral("long-start.json"));
  imucal::io::writeSensorSpec(longStart.toStdString(), spec);
  const Run r = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), longStart, QStringLiteral("--log"),
                           path(QStringLiteral("s.csv")), QStringLiteral("--out"), result});
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(QStringLiteral("s.csv: the filter needs a still period of at least 100.0 s")) &&
               r.err.contains(QStringLiteral("the longest in the log is 6")),
           qPrintable(r.err));
  QVERIFY(!QFile::exists(result));
  QCOMPARE(runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"),
                      path(QStringLiteral("s.csv")), QStringLiteral("--start"), QStringLiteral("-1"),
                      QStringLiteral("--out"), result})
               .exitCode,
           2);
}

void TestCli::calibrateWithoutAFixedPointWritesItMarkedExitThree() {
  // The consumer unit's first pass moves its terms by many sigmas: with filter.max_passes
  // 1 there is no fixed point. The result is written all the same, marked not converged,
  // and the exit status says so (3), for a batch to tell it from a good one.
  const QString consumer = QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/consumer-mems-raw.json");
  const QString plan = path(QStringLiteral("p.json")), log = path(QStringLiteral("s.csv"));
  QCOMPARE(runImucal({QStringLiteral("plan"), QStringLiteral("--spec"), consumer, QStringLiteral("--method"),
                      QStringLiteral("greedy"), QStringLiteral("--out"), plan})
               .exitCode,
           0);
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), consumer, QStringLiteral("--plan"), plan,
                      QStringLiteral("--seed"), QStringLiteral("71"), QStringLiteral("--out"), log,
                      QStringLiteral("--truth"), path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  imucal::SensorSpec spec = imucal::io::readSensorSpec(consumer.toStdString());
  spec.filter.maxPasses = 1;
  const QString onePass = path(QStringLiteral("one-pass.json"));
  imucal::io::writeSensorSpec(onePass.toStdString(), spec);
  const QString result = path(QStringLiteral("r.json"));
  const Run r = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), onePass, QStringLiteral("--log"), log,
                           QStringLiteral("--out"), result});
  QVERIFY2(r.exitCode == 3, qPrintable(r.err));
  QVERIFY2(r.err.contains(QStringLiteral("not converged: no fixed point within 1 pass (filter.max_passes)")) &&
               r.err.contains(QStringLiteral("r.json holds the last pass's result, marked so")),
           qPrintable(r.err));
  const imucal::io::TermsFile file = imucal::io::readTermsFile(result.toStdString());
  QVERIFY(file.sigma.has_value());
  const QJsonObject stages = file.extra.value(QStringLiteral("stages")).toObject();
  QCOMPARE(stages.value(QStringLiteral("converged")).toBool(true), false);
  QVERIFY(stages.value(QStringLiteral("last_change_sigma")).toDouble() > 1.0);
  // With the default five passes the same log converges: exit 0.
  QCOMPARE(runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), consumer, QStringLiteral("--log"), log,
                      QStringLiteral("--out"), result})
               .exitCode,
           0);
}

void TestCli::sixposAndCompareShowBothAgainstTruth() {
  // One simulated hand session through both methods.
  const QString log = path(QStringLiteral("hand.csv")), truth = path(QStringLiteral("t.json"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--path"),
                      QStringLiteral("six-position-hand"), QStringLiteral("--out"), log, QStringLiteral("--truth"), truth})
               .exitCode,
           0);
  const Run discrete = runImucal({QStringLiteral("sixpos"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log,
                                  QStringLiteral("--truth"), truth, QStringLiteral("--out"), path(QStringLiteral("d.json"))});
  QVERIFY2(discrete.exitCode == 0, qPrintable(discrete.err));
  QVERIFY(discrete.out.contains(QStringLiteral("err/sig")));
  const Run system = runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log,
                                QStringLiteral("--out"), path(QStringLiteral("r.json"))});
  QVERIFY2(system.exitCode == 0, qPrintable(system.err));

  const imucal::io::TermsFile d = imucal::io::readTermsFile(path(QStringLiteral("d.json")).toStdString());
  QVERIFY(d.sigma.has_value());
  QCOMPARE(d.extra.value(QStringLiteral("gyro_method")).toString(), QStringLiteral("turns"));
  QCOMPARE(d.extra.value(QStringLiteral("poses")).toArray().size(), 6);
  QVERIFY(d.extra.value(QStringLiteral("compensation")).toObject().contains(QStringLiteral("accel_correction")));

  const Run compare = runImucal({QStringLiteral("compare"), QStringLiteral("--system"), path(QStringLiteral("r.json")),
                                 QStringLiteral("--discrete"), path(QStringLiteral("d.json")), QStringLiteral("--truth"), truth});
  QVERIFY2(compare.exitCode == 0, qPrintable(compare.err));
  for (const char* column : {"discrete", "system", "difference", "truth", "disc. err", "sys. err"})
    QVERIFY2(compare.out.contains(QLatin1String(column)), column);
  // A row per term, in display units: the truth's Bgx as the simulate run printed it.
  for (int i = 0; i < imucal::kBaseTermCount; ++i) {  // a model without G
    const std::string_view name = imucal::kTermNames[i];
    QVERIFY(compare.out.contains(QRegularExpression(QStringLiteral("\\n  %1 ").arg(QLatin1String(name.data(), int(name.size()))))));
  }
  const imucal::io::TermsFile t = imucal::io::readTermsFile(truth.toStdString());
  const QString bgx = QString::number(t.value(0) / imucal::units::kDegPerHour, 'f', 3);
  QVERIFY2(compare.out.contains(QRegularExpression(QStringLiteral("\\n  Bgx .* %1 ").arg(QRegularExpression::escape(bgx)))),
           qPrintable(compare.out));
}

void TestCli::sixposFromARateTable() {
  const QString log = path(QStringLiteral("table.csv"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--path"),
                      QStringLiteral("six-position-turntable"), QStringLiteral("--out"), log, QStringLiteral("--truth"),
                      path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  const Run r = runImucal({QStringLiteral("sixpos"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log,
                           QStringLiteral("--rate-table"), QStringLiteral("3"), QStringLiteral("--out"),
                           path(QStringLiteral("d.json"))});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  QVERIFY(r.out.contains(QStringLiteral("rate-table segments")));
  const imucal::io::TermsFile d = imucal::io::readTermsFile(path(QStringLiteral("d.json")).toStdString());
  QCOMPARE(d.extra.value(QStringLiteral("gyro_method")).toString(), QStringLiteral("rate-table"));
  int used = 0;
  for (const QJsonValue& rotation : d.extra.value(QStringLiteral("rotations")).toArray())
    used += rotation.toObject().value(QStringLiteral("used")).toBool() ? 1 : 0;
  QCOMPARE(used, 6);  // +w and -w about each axis
  const Run bad = runImucal({QStringLiteral("sixpos"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log,
                             QStringLiteral("--rate-table"), QStringLiteral("-3"), QStringLiteral("--out"),
                             path(QStringLiteral("e.json"))});
  QCOMPARE(bad.exitCode, 2);
  QVERIFY2(bad.err.contains(QStringLiteral("--rate-table must be a number > 0")), qPrintable(bad.err));
}

void TestCli::sixposNamesMissingPoses() {
  const QString log = path(QStringLiteral("two-turns.csv")), out = path(QStringLiteral("d.json"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x,+y"), QStringLiteral("--out"), log, QStringLiteral("--truth"), path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  const Run r = runImucal({QStringLiteral("sixpos"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), log,
                           QStringLiteral("--out"), out});
  QCOMPARE(r.exitCode, 2);
  // z up at the start; +x puts y up, and +y turns about the vertical y.
  QVERIFY2(r.err.contains(QStringLiteral("two-turns.csv: the log has no still pose with x up, x down, y down, z down "
                                         "(still poses found: y up, z up)")),
           qPrintable(r.err));
  QVERIFY(!QFile::exists(out));
}

void TestCli::exportWritesEveryFormatAndRefusesBadUse() {
  // Every format from a terms file (the formats themselves: test_calibration_export);
  // kalibr without the spec's noise, and a format that does not exist, are usage errors
  // that write nothing.
  const QString raw = path(QStringLiteral("raw.csv")), truth = path(QStringLiteral("t.json"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x"), QStringLiteral("--out"), raw, QStringLiteral("--truth"), truth})
               .exitCode,
           0);
  const QStringList common{QStringLiteral("--cal"), truth, QStringLiteral("--spec"), kPreset};
  for (const char* format : {"kalibr", "imutk", "imucal-json", "c-header"}) {
    const QString out = path(QStringLiteral("cal.") + QLatin1String(format));
    const Run r = runImucal(QStringList{QStringLiteral("export"), QStringLiteral("--format"), QLatin1String(format),
                                        QStringLiteral("--out"), out} + common);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("imucal export: ") + QLatin1String(format)), qPrintable(r.out));
  }
  QVERIFY(QFile::exists(path(QStringLiteral("cal.kalibr"))));
  QVERIFY(QFile::exists(path(QStringLiteral("cal_acc.imutk"))) && QFile::exists(path(QStringLiteral("cal_gyro.imutk"))));
  const QString none = path(QStringLiteral("none.yaml"));
  const Run noSpec = runImucal({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("kalibr"),
                                QStringLiteral("--cal"), truth, QStringLiteral("--out"), none});
  QCOMPARE(noSpec.exitCode, 2);
  QVERIFY2(noSpec.err.contains(QStringLiteral("--format kalibr needs --noise or --spec")), qPrintable(noSpec.err));
  const Run unknown = runImucal(QStringList{QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("csv"),
                                            QStringLiteral("--out"), none} + common);
  QCOMPARE(unknown.exitCode, 2);
  QVERIFY2(unknown.err.contains(QStringLiteral("is not one of kalibr, imutk, imucal-json, c-header")),
           qPrintable(unknown.err));
  QVERIFY(!QFile::exists(none));
}

void TestCli::noiseWritesTheFiguresAndKalibrsImuYaml() {
  // The first still of a simulated log: the noise file, Kalibr's own (flat) imu.yaml,
  // and the noise file taken by export's kalibr yaml (the figures: test_noise_json).
  const QString raw = path(QStringLiteral("raw.csv")), truth = path(QStringLiteral("t.json"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x"), QStringLiteral("--out"), raw, QStringLiteral("--truth"), truth})
               .exitCode,
           0);
  const QString noise = path(QStringLiteral("n.json")), yaml = path(QStringLiteral("imu.yaml"));
  const Run r = runImucal({QStringLiteral("noise"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), raw,
                           QStringLiteral("--first-still"), QStringLiteral("--out"), noise, QStringLiteral("--kalibr"),
                           yaml});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));
  QVERIFY2(r.out.contains(QStringLiteral("the model check's reading at 1 s")), qPrintable(r.out));
  QFile y(yaml);
  QVERIFY(y.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(y.readAll());
  QVERIFY2(text.contains(QStringLiteral("\ngyroscope_noise_density: ")) && !text.contains(QStringLiteral("imu0:")),
           qPrintable(text));
  const QString chain = path(QStringLiteral("chain.yaml"));
  const Run e = runImucal({QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("kalibr"),
                           QStringLiteral("--cal"), truth, QStringLiteral("--noise"), noise, QStringLiteral("--out"),
                           chain});
  QVERIFY2(e.exitCode == 0, qPrintable(e.err));
  QFile c(chain);
  QVERIFY(c.open(QIODevice::ReadOnly));
  QVERIFY(QString::fromUtf8(c.readAll()).contains(QStringLiteral("  update_rate: 100.0  # Hz\n")));
}

void TestCli::applyWithTheTruthGivesTheIdealSignals() {
  const QString raw = path(QStringLiteral("raw.csv")), truth = path(QStringLiteral("t.json")),
                corrected = path(QStringLiteral("corrected.csv"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x,-y,+z"), QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--no-noise"),
                      QStringLiteral("--out"), raw, QStringLiteral("--truth"), truth})
               .exitCode,
           0);
  const Run r = runImucal({QStringLiteral("apply"), QStringLiteral("--cal"), truth, QStringLiteral("--in"), raw,
                           QStringLiteral("--out"), corrected});
  QVERIFY2(r.exitCode == 0, qPrintable(r.err));

  const imucal::SensorSpec spec = imucal::io::readSensorSpec(kPreset.toStdString());
  const imucal::io::ImuLog log = imucal::io::readImuLog(corrected.toStdString(), spec);
  QVERIFY(!log.comments.empty());
  QVERIFY2(QString::fromStdString(log.comments.back()).startsWith(QStringLiteral("corrected by imucal apply with ") + truth),
           log.comments.back().c_str());
  const imucal::Trajectory trajectory =
      imucal::buildTrajectory(imucal::rotationsPath("+x,-y,+z", spec), spec, 7);
  double worstGyro = 0.0, worstAccel = 0.0;
  for (const imucal::ImuSample& s : log.samples) {
    const imucal::ImuSample ideal = imucal::idealImuSample(trajectory, s.t);
    worstGyro = std::max(worstGyro, (s.gyro - ideal.gyro).cwiseAbs().maxCoeff());
    worstAccel = std::max(worstAccel, (s.accel - ideal.accel).cwiseAbs().maxCoeff());
  }
  qInfo("worst difference from the ideal signals: %.2g rad/s, %.2g m/s^2 over %zu samples", worstGyro, worstAccel,
        log.samples.size());
  QVERIFY(worstGyro < 1e-9);
  QVERIFY(worstAccel < 1e-9);
}

void TestCli::applyRefusesABadCalibration_data() {
  QTest::addColumn<QString>("expected");
  QTest::newRow("missing term") << "terms.Kazz: missing term";
  QTest::newRow("edited compensation") << "compensation.gyro_bias_rad_s: does not agree with the terms";
  QTest::newRow("not SI") << "units: must be \"SI\"";
  QTest::newRow("ppm written as SI") << "terms.Kgxx.value: a scale factor or misalignment of 2000";
}

void TestCli::applyRefusesABadCalibration() {
  // A real result of `imucal calibrate`, spoiled one way per row.
  QFETCH(QString, expected);
  const QString raw = path(QStringLiteral("raw.csv")), out = path(QStringLiteral("corrected.csv"));
  QCOMPARE(runImucal({QStringLiteral("simulate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--rotations"),
                      QStringLiteral("+x"), QStringLiteral("--out"), raw, QStringLiteral("--truth"), path(QStringLiteral("t.json"))})
               .exitCode,
           0);
  QCOMPARE(runImucal({QStringLiteral("calibrate"), QStringLiteral("--spec"), kPreset, QStringLiteral("--log"), raw,
                      QStringLiteral("--out"), path(QStringLiteral("r.json"))})
               .exitCode,
           0);
  QFile file(path(QStringLiteral("r.json")));
  QVERIFY(file.open(QIODevice::ReadOnly));
  QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
  QJsonObject terms = root.value(QStringLiteral("terms")).toObject();
  const QString row = QString::fromLatin1(QTest::currentDataTag());
  if (row == QLatin1String("missing term")) {
    terms.remove(QStringLiteral("Kazz"));
  } else if (row == QLatin1String("edited compensation")) {
    QJsonObject compensation = root.value(QStringLiteral("compensation")).toObject();
    QJsonArray bias = compensation.value(QStringLiteral("gyro_bias_rad_s")).toArray();
    bias[0] = bias[0].toDouble() + 1e-4;
    compensation.insert(QStringLiteral("gyro_bias_rad_s"), bias);
    root.insert(QStringLiteral("compensation"), compensation);
  } else if (row == QLatin1String("not SI")) {
    root.insert(QStringLiteral("units"), QStringLiteral("display"));
  } else {
    QJsonObject kgxx = terms.value(QStringLiteral("Kgxx")).toObject();
    kgxx.insert(QStringLiteral("value"), 2000.0);
    terms.insert(QStringLiteral("Kgxx"), kgxx);
  }
  root.insert(QStringLiteral("terms"), terms);
  imucal::io::testing::writeFixture(path(QStringLiteral("bad.json")), QJsonDocument(root).toJson());
  const Run r = runImucal({QStringLiteral("apply"), QStringLiteral("--cal"), path(QStringLiteral("bad.json")),
                           QStringLiteral("--in"), raw, QStringLiteral("--out"), out});
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(QStringLiteral("bad.json:")) && r.err.contains(expected), qPrintable(r.err));
  QVERIFY(!QFile::exists(out));
}

// The inputs of issue 15 that the command line took, crashed on or ran without end with:
// each gives exit 2, names file, line, field and reason, and leaves the folder empty.
void TestCli::reproducersGiveExitTwoAndWriteNothing_data() {
  QTest::addColumn<QStringList>("arguments");  // "@in": the fixture, "@out": an output
  QTest::addColumn<QString>("fixtureName");
  QTest::addColumn<QByteArray>("fixture");
  QTest::addColumn<QString>("expected");
  const QString spec = QStringLiteral("--spec");
  const QStringList inspect = {QStringLiteral("inspect"), spec, kPreset, QStringLiteral("--log"), QStringLiteral("@in"),
                               QStringLiteral("--out"), QStringLiteral("@out")};
  const QStringList calibrate = {QStringLiteral("calibrate"), spec, kPreset, QStringLiteral("--log"),
                                 QStringLiteral("@in"), QStringLiteral("--out"), QStringLiteral("@out")};
  const QStringList analyze = {QStringLiteral("analyze"), spec, kPreset, QStringLiteral("--plan"), QStringLiteral("@in"),
                               QStringLiteral("--out"), QStringLiteral("@out")};
  const QStringList simulate = {QStringLiteral("simulate"), spec, kPreset, QStringLiteral("--plan"),
                                QStringLiteral("@in"), QStringLiteral("--out"), QStringLiteral("@out"),
                                QStringLiteral("--truth"), QStringLiteral("@out2")};
  QByteArray jump = "t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g\n";
  for (int i = 0; i < 20; ++i) jump += QByteArray::number(i * 0.01) + ",0,0,0,0,0,1\n";
  QByteArray overflow = jump;
  jump += "1e17,0,0,0,0,0,1\n";
  overflow += "0.2,0,0,0,0,0,1e308\n";
  const QString log = QStringLiteral("log.csv"), plan = QStringLiteral("plan.json");
  const auto step = [](const char* extra) -> QByteArray {
    return QByteArray("{\"steps\": [\n  {\"axis\": \"x\", \"sign\": 1, ") + extra + "}\n]}\n";
  };
  QTest::newRow("1: time jump of 1e17 s") << inspect << log << jump << "log.csv:22: t_s: out of range: '1e17'";
  QTest::newRow("2: 1e308 g, inspect") << inspect << log << overflow << "log.csv:22: az_g: out of range: '1e308'";
  QTest::newRow("2: 1e308 g, calibrate") << calibrate << log << overflow << "log.csv:22: az_g: out of range";
  QTest::newRow("3: angle 1e300, analyze") << analyze << plan << step("\"angle_deg\": 1e300")
                                           << "plan.json:2: steps[0].angle_deg: out of range";
  QTest::newRow("3: angle 1e300, simulate") << simulate << plan << step("\"angle_deg\": 1e300")
                                            << "plan.json:2: steps[0].angle_deg: out of range";
  QTest::newRow("3: dwell 1e9, analyze") << analyze << plan << step("\"angle_deg\": 90, \"dwell_s\": 1e9")
                                         << "plan.json:2: steps[0].dwell_s: out of range";
  QTest::newRow("3: dwell 1e9, simulate") << simulate << plan << step("\"angle_deg\": 90, \"dwell_s\": 1e9")
                                          << "plan.json:2: steps[0].dwell_s: out of range";
  QTest::newRow("3: rate 1e-300, analyze") << analyze << plan << step("\"angle_deg\": 90, \"rate_deg_s\": 1e-300")
                                           << "plan.json:2: steps[0].rate_deg_s: out of range";
  QTest::newRow("4: a header of 100,000 columns")
      << inspect << log << "t_s," + QByteArray("c,").repeated(100000) + "\n" << "log.csv:1: line longer than";
  QTest::newRow("6: duplicate key")
      << QStringList{QStringLiteral("analyze"), spec, QStringLiteral("@in"), QStringLiteral("--path"),
                     QStringLiteral("classic-19-position"), QStringLiteral("--out"), QStringLiteral("@out")}
      << QStringLiteral("spec.json") << QByteArray("{\n  \"sample_rate_hz\": 100,\n  \"sample_rate_hz\": 1e9\n}\n")
      << "spec.json:3: sample_rate_hz: duplicate key: it stands on line 2";
}

void TestCli::reproducersGiveExitTwoAndWriteNothing() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, fixtureName);
  QFETCH(QByteArray, fixture);
  QFETCH(QString, expected);
  imucal::io::testing::writeFixture(path(fixtureName), fixture);
  for (QString& a : arguments) {
    if (a == QLatin1String("@in")) a = path(fixtureName);
    if (a == QLatin1String("@out")) a = path(QStringLiteral("out.file"));
    if (a == QLatin1String("@out2")) a = path(QStringLiteral("out2.file"));
  }
  const Run r = runImucal(arguments);
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(expected), qPrintable(r.err));
  QCOMPARE(QDir(dir_->path()).entryList(QDir::Files | QDir::Hidden), QStringList{fixtureName});
}

// A bad --out is refused before the inputs are read: the log named here does not exist,
// so an error about it would mean that the work had begun.
void TestCli::outputPathsAreCheckedBeforeAnyWork_data() {
  QTest::addColumn<QString>("option");
  QTest::addColumn<QString>("value");  // "@dir": the test's folder
  QTest::addColumn<QString>("expected");
  QTest::newRow("empty --out") << "out" << "" << "imucal calibrate: --out: the file name is empty";
  QTest::newRow("empty --truth") << "truth" << "" << "imucal simulate: --truth: the file name is empty";
  QTest::newRow("missing folder") << "out" << "@dir/none/r.json" << "none/r.json: --out: the folder '";
  QTest::newRow("a folder") << "out" << "@dir" << ": --out: is a folder, not a file";
  QTest::newRow("unwritable folder") << "out" << "/proc/r.json" << "/proc/r.json: --out: cannot write in the folder '/proc'";
}

void TestCli::outputPathsAreCheckedBeforeAnyWork() {
  QFETCH(QString, option);
  QFETCH(QString, value);
  QFETCH(QString, expected);
  value.replace(QStringLiteral("@dir"), dir_->path());
  const QString missing = path(QStringLiteral("missing.csv"));
  const QStringList arguments =
      option == QLatin1String("truth")
          ? QStringList{QStringLiteral("simulate"), QStringLiteral("--spec"), missing, QStringLiteral("--rotations"),
                        QStringLiteral("+x"), QStringLiteral("--out"), path(QStringLiteral("s.csv")),
                        QStringLiteral("--truth"), value}
          : QStringList{QStringLiteral("calibrate"), QStringLiteral("--spec"), missing, QStringLiteral("--log"), missing,
                        QStringLiteral("--out"), value};
  const Run r = runImucal(arguments);
  QCOMPARE(r.exitCode, 2);
  QVERIFY2(r.err.contains(expected), qPrintable(r.err));
  QVERIFY2(!r.err.contains(QStringLiteral("missing.csv")), qPrintable(r.err));
  QVERIFY(QDir(dir_->path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
