// writeReportPdf from data in memory, as the workbench exports it: a plan without a
// prediction, a short run, no discrete result; the page count it returns is the file's;
// a path that cannot be written throws and leaves nothing.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "imucal/io/atomic_file.h"
#include "imucal/io/plan_steps_reader.h"
#include "imucal/model/units.h"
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

/// The text of a PDF (pdftotext), on one line.
QString pdfText(const QString& path) {
  QProcess pdftotext;
  pdftotext.start(QStringLiteral("pdftotext"), {path, QStringLiteral("-")});
  if (!pdftotext.waitForFinished(60000)) return {};
  // NFKC: the PDF's ligatures ("ﬀ") as their letters
  return QString::fromUtf8(pdftotext.readAllStandardOutput()).normalized(QString::NormalizationForm_KC).simplified();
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

  // What the log decided of each model option, and what the spec set itself (DESIGN.md
  // section 13), each with its evidence.
  void listsTheModelOptionsWithTheirEvidence() {
    report::ReportInput input = smallInput();
    input.stages.decisions = {
        {"filter.noise", "noise from the log", true, true, {}, "the first still period (60.0 s) measures ARW 0.6 deg/sqrt(h)"},
        {"hand_motion.hold_rate_deg_s", "rotation during holds", true, true, "0.0479 deg/s RMS per axis",
         "the accelerometers see the unit tilt within its 20 held poses beyond their noise"},
        {"gyro.g_sensitivity_deg_s_g", "g-sensitivity", true, false, {},
         "G f does not explain the pose means beyond a bias: -12 % held out"},
        {"filter.turn_closure_deg", "turn closure", false, false, {}, "the spec leaves it out"}};
    const QString path = dir_.filePath(QStringLiteral("options.pdf"));
    report::writeReportPdf(input, path);
    const QString text = pdfText(path);
    QVERIFY2(text.contains(QStringLiteral("Model options")), qPrintable(text.right(3000)));
    for (const QString& line :
         {QStringLiteral("Filter › Noise from the log: on (decided from the log)"),
          QStringLiteral("Hand motion › Rotation during holds: on, 0.0479 deg/s RMS per axis (decided from the log)"),
          QStringLiteral("the accelerometers see the unit tilt within its 20 held poses beyond their noise"),
          QStringLiteral("Gyroscope › g-sensitivity (1σ): off (decided from the log)"),
          QStringLiteral("Filter › Turn closure: off (from the spec) the spec leaves it out")})
      QVERIFY2(text.contains(line),
               qPrintable(line + QStringLiteral("\n in: ") + text.mid(text.indexOf(QStringLiteral("Model options")), 1000)));
  }

  void aResultNotAtItsFixedPointSaysSoFirst() {
    // The verdict of passes that reached no fixed point, with the last change, on page 1.
    report::ReportInput input = smallInput();
    input.stages.converged = false;
    input.stages.passes = 5;
    input.stages.lastChange = 0.299;
    const QString path = dir_.filePath(QStringLiteral("unconverged.pdf"));
    report::writeReportPdf(input, path);
    const QString text = pdfText(path);
    QVERIFY2(text.contains(QStringLiteral("Verdict: not converged; the filter passes reached no fixed point (the last "
                                          "moved a term by 0.30 σ)")),
             qPrintable(text.left(2000)));
    QVERIFY(text.contains(QStringLiteral("5 filter passes, no fixed point (the last moved a term by 0.30 σ)")));
  }

  // The noise page: each axis's figures in the spec's units with their interval, the
  // spec's beside them, which still it is; only where the input has a noise.
  void aNoisePageShowsTheFiguresBesideTheSpecs() {
    report::ReportInput input = smallInput();
    input.spec.gyro.arw = 0.3 * units::kDegPerSqrtHour;
    NoiseReport noise;
    noise.samples = 6000;
    noise.duration = 59.99;
    noise.sampleRate = 100.0;
    for (std::size_t ch = 0; ch < 6; ++ch) {
      const double unit = ch < 3 ? units::kDegPerSqrtHour : units::kMicroGPerSqrtHz;
      ChannelNoise& c = noise.channels[ch];
      c.white = {NoiseFigure::Status::Measured, (0.6 + 0.1 * double(ch)) * unit, 0.5 * unit, (0.7 + 0.1 * double(ch)) * unit,
                 0.3, 3.0};
      c.instability = {NoiseFigure::Status::UpperBound, 20.0 * (ch < 3 ? units::kDegPerHour : units::kMicroG), 0.0, 0.0,
                       10.0, 20.0};
      for (const double tau : {0.01, 0.1, 1.0, 10.0})
        c.curve.points.push_back({std::llround(100 * tau), tau, c.white.value / std::sqrt(tau),
                                  0.9 * c.white.value / std::sqrt(tau), 1.1 * c.white.value / std::sqrt(tau)});
    }
    input.noise = noise;
    input.noiseOf.stillPeriod = std::make_pair(1.5, 61.5);
    input.noiseSource = QStringLiteral("still-noise.json");
    const QString path = dir_.filePath(QStringLiteral("noise.pdf"));
    QCOMPARE(report::writeReportPdf(input, path), 8);  // writesAReportFromMemory's 7 and the noise page
    const QString text = pdfText(path);
    for (const QString& words :
         {QStringLiteral("Noise: still-noise.json"), QStringLiteral("the log's first still period, 1.5 s to 61.5 s"),
          // the group separator as the locale has it (Qt 6's C locale writes none)
          QStringLiteral("%1 samples, 60 s at 100 Hz").arg(input.locale.toString(qulonglong(6000))), QStringLiteral("ARW (°/√h)"), QStringLiteral("0.6 [0.5, 0.7]"),
          QStringLiteral("VRW (µg/√Hz)"), QStringLiteral("0.9 [0.5, 1]"), QStringLiteral("< 20"),
          QStringLiteral("[0.5, 0.9] < 20 – – 0.3 –")})  // the spec row: its ARW, no bias process
      QVERIFY2(text.contains(words.normalized(QString::NormalizationForm_KC)), qPrintable(words + QStringLiteral("\n in: ") +
                                                 text.mid(text.indexOf(QStringLiteral("The overlapping")), 1500)));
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
