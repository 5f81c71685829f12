// The result file of `imucal calibrate` read back into a CalibrationRun: the numbers
// come back as written (the history at 7 significant digits), and a malformed file is
// rejected with its line and field.

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "imucal/io/calibration_result_json.h"
#include "imucal/io/calibration_result_reader.h"
#include "imucal/io/terms_json.h"
#include "test_support.h"

using namespace imucal;
using namespace imucal::io;

namespace {

/// A run with values of every magnitude a result holds, not rounded to anything.
CalibrationRun sampleRun() {
  CalibrationRun run;
  for (int k = 0; k < 5; ++k) {
    CalibrationSnapshot s;
    s.t = 10.0 + 0.1 * k + 1e-9 / 3.0;
    for (int i = 0; i < kBaseTermCount; ++i) {
      s.estimate(i) = (i % 2 ? -1.0 : 1.0) * (1.0 + i) * 1.234567891e-5 * (k + 1) / 3.0;
      s.sigma(i) = 2.0e-4 / (k + 1.0 + i / 7.0);
      s.observability(i) = 1.0 + (k + 1) * (i + 1) / 3.0;
    }
    run.history.push_back(s);
  }
  run.final = run.history.back();
  run.final.t = run.history.back().t;
  run.final.estimate(4) = -2.0 / 3.0 * 1e-3;  // the final differs from the last history entry
  run.events = {{10.0, FilterEvent::Severity::Info, "t = 10.0 s: levelled; heading 0.00 deg from the spec"},
                {42.5, FilterEvent::Severity::Warning, "t = 42.5 s: the unit moved while it should be still"}};
  run.turns = {{60.0, 90.25}, {100.0 / 3.0 + 100.0, 160.0}};
  return run;
}

/// Seven significant digits, as the writer keeps the history.
double seven(double value) { return QByteArray::number(value, 'g', 7).toDouble(); }

QByteArray readAll(const std::string& path) {
  QFile file(QString::fromStdString(path));
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// The 1-based line of `text` holding `part`.
int lineHolding(const QByteArray& text, const QByteArray& part) {
  return 1 + int(text.left(text.indexOf(part)).count('\n'));
}

}  // namespace

class TestCalibrationResultReader : public QObject {
  Q_OBJECT

 private:
  testing::FixtureFolder dir_;
  std::string written_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    written_ = dir_.path(QStringLiteral("result.json"));
    UnitCalibration calibration;
    calibration.run = sampleRun();
    calibration.passes.resize(2);
    calibration.passes.back().change(7) = -0.04;
    calibration.converged = true;
    calibration.check.inflation = 2.5;
    calibration.check.findings = {"the still poses do not fit the calibrated model"};
    writeCalibrationResult(written_, calibration, SensorSpec::defaults(), "session/log.csv");
  }

  void readsBackWhatWasWritten() {
    const CalibrationRun expected = sampleRun();
    const CalibrationResultFile file = readCalibrationResult(written_);
    const CalibrationRun& run = file.run;
    QCOMPARE(file.logPath, std::string("session/log.csv"));
    QCOMPARE(file.specName, SensorSpec::defaults().name);
    QVERIFY(!run.failed);
    for (int i = 0; i < kBaseTermCount; ++i) {
      QCOMPARE(run.final.estimate(i), expected.final.estimate(i));
      QCOMPARE(run.final.sigma(i), expected.final.sigma(i));
      QCOMPARE(run.final.observability(i), expected.final.observability(i));
    }
    QCOMPARE(run.final.t, seven(expected.history.back().t));
    QCOMPARE(run.history.size(), expected.history.size());
    for (std::size_t k = 0; k < run.history.size(); ++k) {
      QCOMPARE(run.history[k].t, seven(expected.history[k].t));
      for (int i = 0; i < kBaseTermCount; ++i) {
        QCOMPARE(run.history[k].estimate(i), seven(expected.history[k].estimate(i)));
        QCOMPARE(run.history[k].sigma(i), seven(expected.history[k].sigma(i)));
        QCOMPARE(run.history[k].observability(i), seven(expected.history[k].observability(i)));
      }
    }
    QCOMPARE(run.events.size(), expected.events.size());
    for (std::size_t k = 0; k < run.events.size(); ++k) {
      QCOMPARE(run.events[k].t, expected.events[k].t);
      QVERIFY(run.events[k].severity == expected.events[k].severity);
      QCOMPARE(run.events[k].message, expected.events[k].message);
    }
    QVERIFY(run.turns == expected.turns);
    // The stages and the model check.
    QCOMPARE(file.stages.passes, 2);
    QCOMPARE(file.stages.lastChange, 0.04);
    QVERIFY(file.stages.converged);
    QCOMPARE(file.stages.coarse, std::string("not needed"));
    QCOMPARE(file.stages.inflation, 2.5);
    QVERIFY(file.stages.mismatch());
    QCOMPARE(file.stages.findings.size(), std::size_t(1));
  }

  // The status judges each term at its inflated sigma (resultStatus), as the workbench,
  // the report and the command line do: a degree of 11 at an inflation of 2.5 stands for
  // 4.4, below Table 1's target of 10.
  void theStatusJudgesEachTermAtItsInflatedSigma() {
    const QJsonObject status =
        QJsonDocument::fromJson(readAll(written_)).object().value(QStringLiteral("status")).toObject();
    const CalibrationRun run = sampleRun();
    const double target = SensorSpec::defaults().plan.targetObservability;
    int belowOnlyInflated = 0;
    for (int i = 0; i < kBaseTermCount; ++i) {
      const double o = run.final.observability(i);
      const char* expected = o < kNotObservableBelow ? "not_observable" : o / 2.5 >= target ? "at_target" : "below_target";
      QVERIFY2(status.value(QLatin1String(expected)).toArray().contains(termKey(i)),
               qPrintable(QStringLiteral("%1 (degree %2) is not %3").arg(termKey(i)).arg(o).arg(QLatin1String(expected))));
      QCOMPARE(resultStatus(o, 2.5, target) == TermStatus::BelowTarget, QByteArray(expected) == "below_target");
      belowOnlyInflated += o >= target && o / 2.5 < target ? 1 : 0;
    }
    QVERIFY(belowOnlyInflated >= 5);  // the case the inflation decides
  }

  void aFileWithoutStagesReadsAsOnePass() {
    QJsonObject root = QJsonDocument::fromJson(readAll(written_)).object();
    root.remove(QStringLiteral("stages"));
    root.remove(QStringLiteral("model_check"));
    const std::string old = dir_.write(QStringLiteral("old.json"), QJsonDocument(root).toJson());
    const CalibrationResultFile file = readCalibrationResult(old);
    QCOMPARE(file.stages.passes, 1);
    QVERIFY(!file.stages.mismatch());
  }

  void anInflationBelowOneIsRefused() {
    QByteArray text = readAll(written_);
    text.replace("\"sigma_inflation\":2.5", "\"sigma_inflation\":0.5");  // in model_check
    const std::string path = dir_.write(QStringLiteral("deflated.json"), text);
    IMUCAL_VERIFY_INPUT_ERROR(readCalibrationResult(path), lineHolding(text, "\"model_check\""),
                              "model_check.sigma_inflation", "at least 1");
  }

  void anErrorEventMarksTheRunFailed() {
    QByteArray text = readAll(written_);
    text.replace("\"severity\":\"warning\"", "\"severity\":\"error\"");
    QVERIFY(readCalibrationResult(dir_.write(QStringLiteral("failed.json"), text)).run.failed);
  }

  void rejectsMalformedResults_data() {
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<int>("line");  // -1: the line of `to`
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("unknown severity") << QByteArray("\"severity\":\"warning\"") << QByteArray("\"severity\":\"loud\"") << -1
                                      << QStringLiteral("events[1].severity") << QStringLiteral("\"info\", \"warning\"");
    QTest::newRow("turn backwards") << QByteArray("[60,90.25]") << QByteArray("[60,50]") << -1
                                    << QStringLiteral("turns[0]") << QStringLiteral("ends before it starts");
    QTest::newRow("turn not a pair") << QByteArray("[60,90.25]") << QByteArray("[60]") << -1
                                     << QStringLiteral("turns[0]") << QStringLiteral("[start_s, end_s]");
    QTest::newRow("history column too short") << QByteArray("\"sigma\":{\"Bgx\":[") << QByteArray("\"sigma\":{\"Bgx\":[1,") << -1
                                              << QStringLiteral("history.sigma.Bgx") << QStringLiteral("6 values where t_s has 5");
    QTest::newRow("history value not a number") << QByteArray("\"t_s\":[") << QByteArray("\"t_s\":[\"x\",") << -1
                                                << QStringLiteral("history.t_s[0]") << QStringLiteral("must be a number");
    QTest::newRow("observability missing a term") << QByteArray("\"observability\": {\"Bax\"")
                                                  << QByteArray("\"observability\": {\"Bax_\"") << -1
                                                  << QStringLiteral("observability.Bax") << QStringLiteral("missing");
    QTest::newRow("no events") << QByteArray("\"events\":") << QByteArray("\"events_\":") << 0
                               << QStringLiteral("events") << QStringLiteral("missing");
  }

  void rejectsMalformedResults() {
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(int, line);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    QByteArray text = readAll(written_);
    QVERIFY2(text.contains(from), from.constData());
    text.replace(text.indexOf(from), from.size(), to);
    const std::string path = dir_.write(QStringLiteral("bad.json"), text);
    IMUCAL_VERIFY_INPUT_ERROR(readCalibrationResult(path), line < 0 ? lineHolding(text, to) : line, field, reason);
  }

  void rejectsAResultWithoutSigmas() {
    TermsFile terms;
    const std::string path = dir_.path(QStringLiteral("no-sigma.json"));
    writeTermsFile(path, terms);
    IMUCAL_VERIFY_INPUT_ERROR(readCalibrationResult(path), lineHolding(readAll(path), "\"Bgx\""),
                              "terms.Bgx.sigma", "every term's sigma");
  }
};

QTEST_GUILESS_MAIN(TestCalibrationResultReader)
#include "test_calibration_result_reader.moc"
