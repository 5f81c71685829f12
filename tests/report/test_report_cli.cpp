// `imucal report` on a realistic session: the paper's Table 1 spec (with target degree
// 20, so that the greedy plan fills three plan pages) along its plan, simulated, calibrated, and a six-position session of the same unit for the
// comparison. The PDF is read back with poppler: every term with its estimate and sigma
// as the result file has them (at the printed precision), the page count the layout
// gives, vector plots (no raster image), bad input rejected with no PDF left, and a full
// disk that keeps the old report.
#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "imucal/calibration/first_still_noise.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/io/atomic_file.h"
#include "imucal/io/noise_json.h"
#include "../simulation_support.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/calibration_result_json.h"
#include "imucal/io/discrete_result_json.h"
#include "imucal/io/plan_json.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/io/terms_json.h"
#include "imucal/discrete/six_position.h"
#include "imucal/model/units.h"

using namespace imucal;

namespace {

const QString kPresetPath = QStringLiteral(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");

struct Output {
  int exitCode = -1;
  QString out, err;
};

Output run(const QString& program, const QStringList& arguments) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));  // numbers as QString::number writes them
  process.setProcessEnvironment(env);
  process.start(program, arguments);
  if (!process.waitForFinished(300000)) return {};
  return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
          QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

std::vector<ImuSample> simulate(const RotationSequence& path, const SensorSpec& spec, const ErrorTerms& truth,
                                std::uint64_t seed) {
  return testing::simulateSession(spec, path, truth, seed);
}

/// A value as the report prints it: the display unit, three decimals.
QString printed(int term, double si) {
  return QString::number(units::fromSi(si, termDisplayUnit(term)), 'f', 3);
}

}  // namespace

class TestReportCli : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString spec_, plan_, result_, truth_, discrete_, report_, noise_;
  double gyroWhite_ = 0.0;  ///< the noise file's ARW of gyro x (deg/sqrt(h))
  std::size_t steps_ = 0;

  QString path(const QString& name) const { return dir_.filePath(name); }

  QStringList reportArguments(const QString& out, bool withDiscrete) const {
    QStringList arguments = {QStringLiteral("report"),   QStringLiteral("--spec"),  spec_,
                             QStringLiteral("--plan"),   plan_,                     QStringLiteral("--result"),
                             result_,                    QStringLiteral("--truth"), truth_,
                             QStringLiteral("--out"),    out};
    if (withDiscrete) arguments << QStringLiteral("--discrete") << discrete_;
    return arguments;
  }

  /// 1 title + plan pages (12 steps each) + result + 3 estimate pages + comparison + notes.
  int expectedPages(bool withDiscrete) const {
    const int planPages = std::max<int>(1, int((steps_ + 11) / 12));
    return 1 + planPages + 1 + 3 + (withDiscrete ? 1 : 0) + 1;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    SensorSpec spec = io::readSensorSpec(kPresetPath.toStdString());
    spec.plan.targetObservability = 20.0;
    spec_ = path(QStringLiteral("spec.json"));
    io::writeSensorSpec(spec_.toStdString(), spec);
    const Plan plan = planPath(spec);
    steps_ = plan.steps.size();
    QVERIFY(steps_ > 2 * 12);  // three plan pages
    const ErrorTerms truth = drawTrueErrors(spec, 11);
    const std::vector<ImuSample> samples = simulate(plan.sequence, spec, truth, 11);
    const UnitCalibration calibration = calibrateUnit(samples, spec);
    QVERIFY(!calibration.run.failed);
    const SixPositionResult sixpos =
        sixPositionCalibration(simulate(namedPath("six-position-hand", spec), spec, truth, 12), spec);

    plan_ = path(QStringLiteral("plan.json"));
    result_ = path(QStringLiteral("result.json"));
    truth_ = path(QStringLiteral("truth.json"));
    discrete_ = path(QStringLiteral("discrete.json"));
    report_ = path(QStringLiteral("report.pdf"));
    io::writePlanFile(plan_.toStdString(), plan, "greedy");
    io::writeCalibrationResult(result_.toStdString(), calibration, spec, "simulated.csv");
    io::TermsFile truthFile;
    truthFile.value = truth.toVector();
    io::writeTermsFile(truth_.toStdString(), truthFile);
    io::writeDiscreteResult(discrete_.toStdString(), sixpos, spec, "simulated-six-position.csv");
    const StillPeriodNoise still = firstStillNoise(samples, spec);
    noise_ = path(QStringLiteral("noise.json"));
    gyroWhite_ = still.report.channels[0].white.value / units::kDegPerSqrtHour;
    io::writeFileAtomically(noise_.toStdString(),
                            io::noiseReportJson(still.report, {"simulated.csv", spec.name,
                                                               std::make_pair(still.still.startTime, still.still.endTime)})
                                .toStdString());

    const Output output = run(QStringLiteral(IMUCAL_CLI_PATH), reportArguments(report_, true));
    QVERIFY2(output.exitCode == 0, qPrintable(output.err));
    QVERIFY(QFile::exists(report_));
  }

  void textHoldsEveryTermAsTheResultFileHasIt() {
    const Output text = run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), report_, QStringLiteral("-")});
    QCOMPARE(text.exitCode, 0);
    const io::TermsFile result = io::readTermsFile(result_.toStdString());
    const QJsonObject observability = result.extra.value(QStringLiteral("observability")).toObject();
    for (int i = 0; i < kBaseTermCount; ++i) {
      const QString name = io::termKey(i);
      // The first row of the term is the result table's: term, unit, estimate, sigma, observability.
      const QRegularExpression row(QStringLiteral("^\\s*%1\\s+\\S+\\s+(\\S+)\\s+(\\S+)\\s+(\\S+)").arg(name),
                                   QRegularExpression::MultilineOption);
      const QRegularExpressionMatch match = row.match(text.out);
      QVERIFY2(match.hasMatch(), qPrintable(name));
      QCOMPARE(match.captured(1), printed(i, result.value(i)));
      QCOMPARE(match.captured(2), printed(i, (*result.sigma)(i)));
      QCOMPARE(match.captured(3), QString::number(observability.value(name).toDouble(), 'f', 1));
    }
    QVERIFY(text.out.contains(QStringLiteral("Comparison with the six-position calibration")));
    QVERIFY(text.out.contains(QStringLiteral("Assumptions and warnings")));
    QVERIFY(text.out.contains(QStringLiteral("page 1 of %1").arg(expectedPages(true))));
  }

  void warningsAreCountedAlikeOnEveryPage() {
    // Page 1's count of warnings is the number of WARNING lines the last page prints
    // (it counted the filter's alone, and said 0 beside the report's own warning), and
    // a spec value whose 0 means "none" is written so.
    const Output text = run(QStringLiteral("pdftotext"), {report_, QStringLiteral("-")});
    QCOMPARE(text.exitCode, 0);
    const QRegularExpressionMatch count =
        QRegularExpression(QStringLiteral("(\\d+) warnings and (\\d+) errors")).match(text.out);
    QVERIFY2(count.hasMatch(), qPrintable(text.out.left(2000)));
    QCOMPARE(count.captured(1).toInt(), int(text.out.count(QStringLiteral("WARNING:"))));
    // A simulated unit without hand motion turns as turning_sigma_factor 1 models: no
    // warning of it (the default preset's own report carried one).
    QVERIFY(!text.out.contains(QStringLiteral("no noise inflation while turning")));
    QVERIFY(text.out.contains(QStringLiteral("Bias instability none")));
    QVERIFY(!text.out.contains(QStringLiteral("Bias instability 0")));
  }

  void pageCountIsTheLayouts() {
    const Output info = run(QStringLiteral("pdfinfo"), {report_});
    QCOMPARE(info.exitCode, 0);
    const QRegularExpressionMatch pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info.out);
    QVERIFY(pages.hasMatch());
    QCOMPARE(pages.captured(1).toInt(), expectedPages(true));
    QVERIFY(info.out.contains(QStringLiteral("A4")) || info.out.contains(QStringLiteral("595.276 x 841.89")) ||
            info.out.contains(QStringLiteral("595 x 842")));
  }

  void plotsAndCubesAreVectorGraphics() {
    const Output images = run(QStringLiteral("pdfimages"), {QStringLiteral("-list"), report_});
    QCOMPARE(images.exitCode, 0);
    // A header of two lines and no image.
    QCOMPARE(images.out.trimmed().split(QLatin1Char('\n')).size(), 2);
  }

  void withoutADiscreteResultThereIsNoComparison() {
    const QString out = path(QStringLiteral("no-discrete.pdf"));
    const Output output = run(QStringLiteral(IMUCAL_CLI_PATH), reportArguments(out, false));
    QVERIFY2(output.exitCode == 0, qPrintable(output.err));
    QVERIFY(output.out.contains(QStringLiteral("%1 pages").arg(expectedPages(false))));
    const Output text = run(QStringLiteral("pdftotext"), {out, QStringLiteral("-")});
    QVERIFY(!text.out.contains(QStringLiteral("Comparison with the six-position calibration")));
  }

  void aNoiseFileAddsTheNoisePage() {
    const QString out = path(QStringLiteral("noise.pdf"));
    const Output output =
        run(QStringLiteral(IMUCAL_CLI_PATH), reportArguments(out, false) << QStringLiteral("--noise") << noise_);
    QVERIFY2(output.exitCode == 0, qPrintable(output.err));
    QVERIFY2(output.out.contains(QStringLiteral("%1 pages").arg(expectedPages(false) + 1)), qPrintable(output.out));
    const Output text = run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), out, QStringLiteral("-")});
    QVERIFY2(text.out.contains(QStringLiteral("The overlapping Allan deviation of the log's")),
             qPrintable(text.out.mid(text.out.lastIndexOf(QStringLiteral("Noise")), 600)));
    // The gyro's x row: its white noise as the file has it, at three digits.
    const QRegularExpression row(QStringLiteral("^\\s*x\\s+(\\S+) \\[(\\S+), (\\S+)\\]"),
                                 QRegularExpression::MultilineOption);
    const QRegularExpressionMatch match = row.match(text.out);
    QVERIFY2(match.hasMatch(), qPrintable(text.out.mid(text.out.indexOf(QStringLiteral("Gyro")), 800)));
    QCOMPARE(match.captured(1), QString::number(gyroWhite_, 'g', 3));
    // The page sets "fl" and "fi" of the path as ligatures (one in 25 temporary folders has
    // them), which pdftotext gives as U+FB02 and U+FB01: compared in compatibility form.
    const QString plain = text.out.normalized(QString::NormalizationForm_KC);
    QVERIFY2(plain.contains(QStringLiteral("Noise: %1").arg(noise_)),
             qPrintable(QStringLiteral("no \"Noise: %1\" in: %2")
                            .arg(noise_, plain.mid(plain.indexOf(QStringLiteral("Result")), 400))));

    // A file that is no noise file: refused, naming it, and no PDF.
    const QString bad = path(QStringLiteral("bad-noise.pdf"));
    const Output refused =
        run(QStringLiteral(IMUCAL_CLI_PATH), reportArguments(bad, false) << QStringLiteral("--noise") << result_);
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(result_ + QStringLiteral(":")) && refused.err.contains(QStringLiteral("generator")),
             qPrintable(refused.err));
    QVERIFY(!QFile::exists(bad));
  }

  void badInputExitsTwoAndLeavesNoPdf_data() {
    QTest::addColumn<QString>("mangle");  // what is wrong
    QTest::addColumn<QString>("expected");
    QTest::newRow("missing --result") << QString() << QStringLiteral("--result");
    QTest::newRow("malformed result") << QStringLiteral("history") << QStringLiteral("bad-result.json:");
  }

  void badInputExitsTwoAndLeavesNoPdf() {
    QFETCH(QString, mangle);
    QFETCH(QString, expected);
    const QString out = path(QStringLiteral("bad.pdf"));
    QStringList arguments = reportArguments(out, false);
    if (mangle.isEmpty()) {
      arguments.removeAt(arguments.indexOf(QStringLiteral("--result")) + 1);
      arguments.removeOne(QStringLiteral("--result"));
    } else {
      QFile file(result_);
      QVERIFY(file.open(QIODevice::ReadOnly));
      QByteArray text = file.readAll();
      text.replace("\"sigma\":{\"Bgx\":[", "\"sigma\":{\"Bgx\":[1,");  // one value too many
      const QString bad = path(QStringLiteral("bad-result.json"));
      QFile badFile(bad);
      QVERIFY(badFile.open(QIODevice::WriteOnly));
      badFile.write(text);
      badFile.close();
      arguments[arguments.indexOf(result_)] = bad;
    }
    const Output output = run(QStringLiteral(IMUCAL_CLI_PATH), arguments);
    QCOMPARE(output.exitCode, 2);
    QVERIFY2(output.err.contains(expected), qPrintable(output.err));
    if (!mangle.isEmpty())  // file:line: field: reason
      QVERIFY2(QRegularExpression(QStringLiteral("bad-result\\.json:\\d+: history\\.sigma\\.Bgx: "))
                   .match(output.err)
                   .hasMatch(),
               qPrintable(output.err));
    QVERIFY(!QFile::exists(out));
    QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("bad.pdf*")}).size(), 0);  // no temporary left
  }

  void aFullDiskKeepsTheOldReport() {
    // The PDF is painted in memory and written through the checked writer: a disk that
    // takes 100 kB of its 0.5 MB is exit 1, and the old report stays. QPdfWriter wrote a
    // file without its trailer and said "7 pages -> r.pdf" with exit 0.
    const QString out = path(QStringLiteral("full.pdf"));
    QFile old(out);
    QVERIFY(old.open(QIODevice::WriteOnly) && old.write("the old report\n") > 0);
    old.close();
    const Output output =
        run(QStringLiteral("/bin/sh"), QStringList{QStringLiteral("-c"),
                                                   QStringLiteral("trap '' XFSZ; exec prlimit --fsize=100000 -- \"$0\" \"$@\""),
                                                   QStringLiteral(IMUCAL_CLI_PATH)} +
                                           reportArguments(out, true));
    QCOMPARE(output.exitCode, 1);
    QVERIFY2(output.err.contains(QStringLiteral("cannot write %1: file too large").arg(out)), qPrintable(output.err));
    QVERIFY(!output.out.contains(QStringLiteral("pages ->")));
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("the old report\n"));
  }

  /// The pages as pictures, for people to look at; each must hold something.
  void pagesRenderToPictures() {
    QDir pages(QStringLiteral(IMUCAL_REPORT_PAGES_DIR));
    QVERIFY(pages.removeRecursively() || !pages.exists());
    QVERIFY(QDir().mkpath(pages.path()));
    const Output output = run(QStringLiteral("pdftoppm"),
                              {QStringLiteral("-r"), QStringLiteral("60"), QStringLiteral("-png"), report_,
                               pages.filePath(QStringLiteral("page"))});
    QCOMPARE(output.exitCode, 0);
    const QStringList files = pages.entryList({QStringLiteral("page*.png")}, QDir::Files, QDir::Name);
    QCOMPARE(files.size(), expectedPages(true));
    for (const QString& name : files) {
      const QImage image(pages.filePath(name));
      QVERIFY2(!image.isNull(), qPrintable(name));
      int inked = 0;
      for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) inked += qGray(image.pixel(x, y)) < 200 ? 1 : 0;
      QVERIFY2(inked > 200, qPrintable(name));
    }
  }
};

QTEST_GUILESS_MAIN(TestReportCli)
#include "test_report_cli.moc"
