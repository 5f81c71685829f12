// writeReportPdf from data in memory, as the workbench exports it: a plan without a
// prediction, a short run, no discrete result; the page count it returns is the file's;
// a path that cannot be written throws and leaves nothing.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/io/atomic_file.h"
#include "imucal/io/plan_steps_reader.h"
#include "report/report_writer.h"

using namespace imucal;

namespace {

report::ReportInput smallInput() {
  report::ReportInput input;
  input.spec = SensorSpec::defaults();
  input.plan.sequence = rotationsPath("+x,+y,-z", input.spec);
  double start = input.plan.sequence.initialStill;
  for (const Turn& turn : input.plan.sequence.turns) {
    PlannedStep step;
    step.turn = turn;
    step.start = start;
    input.plan.steps.push_back(step);
    start += turn.duration() + turn.dwell;
  }
  input.plan.totalTime = input.plan.sequence.totalTime();
  input.planPredicted = false;
  for (int k = 0; k <= 100; ++k) {
    CalibrationSnapshot s;
    s.t = k;
    s.sigma = input.spec.termPriorSigma() / (1.0 + 0.1 * k);
    s.observability = TermVector::Constant(1.0 + 0.1 * k);
    s.observability(7) = 1.2;  // one term the run leaves unobservable
    input.run.history.push_back(s);
  }
  input.run.final = input.run.history.back();
  input.run.events = {{0.0, FilterEvent::Severity::Info, "t = 0.00 s: levelled"},
                      {50.0, FilterEvent::Severity::Warning, "t = 50.00 s: zero-velocity assumption violated"}};
  input.date = QDateTime(QDate(2024, 5, 1), QTime(9, 30));
  return input;
}

}  // namespace

class TestReportWriter : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void writesAReportFromMemory() {
    const QString path = dir_.filePath(QStringLiteral("memory.pdf"));
    const int pages = report::writeReportPdf(smallInput(), path);
    // title, one plan page, result, three estimate pages, notes; no comparison
    QCOMPARE(pages, 7);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QVERIFY(bytes.startsWith("%PDF"));
    QCOMPARE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r") + bytes.count("/Type /Page "), pages);
  }

  void anUnwritablePathThrowsAndLeavesNothing() {
    const QString folder = dir_.filePath(QStringLiteral("missing-folder"));
    const QString path = folder + QStringLiteral("/report.pdf");
    bool thrown = false;
    try {
      report::writeReportPdf(smallInput(), path);
    } catch (const io::WriteError& e) {
      thrown = true;
      QCOMPARE(QString::fromStdString(e.path()), path);
      QCOMPARE(QString::fromStdString(e.what()), QStringLiteral("cannot write %1: no such file or directory").arg(path));
    }
    QVERIFY(thrown);
    QVERIFY(!QDir(folder).exists());
  }
};

QTEST_MAIN(TestReportWriter)
#include "test_report_writer.moc"
