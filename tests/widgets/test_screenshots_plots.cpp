// Pictures to look at: the cube at a few attitudes (with the turn arrow and the
// instruction) and the convergence plots of a real simulated calibration (paper Table 1
// spec, the classic 19-position path), written as PNGs to the build folder, and one
// plot as a PDF to show that the report gets vector graphics. Checks that each file
// exists and is not blank.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSet>
#include <QtTest>

#include "imucal/filter/calibration_filter.h"
#include "imucal/filter/covariance_analysis.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/observability_plot.h"

using namespace imucal;
using namespace imucal::widgets;

namespace {

QString screenshotPath(const QString& name) { return QStringLiteral(IMUCAL_SCREENSHOT_DIR "/") + name; }

/// Not blank: many colours, and a fair share of pixels that are not the background.
void verifyNotBlank(const QString& path) {
  QImage image(path);
  QVERIFY2(!image.isNull(), qPrintable(path));
  QSet<QRgb> colours;
  int painted = 0;
  const QRgb background = image.pixel(0, 0);
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      colours.insert(image.pixel(x, y));
      if (image.pixel(x, y) != background) ++painted;
    }
  QVERIFY2(colours.size() > 20, qPrintable(path));
  QVERIFY2(painted > image.width() * image.height() / 4 / 50, qPrintable(path));  // > 2 %
}

void saveCube(const QString& name, const CubeScene& scene) {
  QImage image(480, 520, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    paintCube(painter, QRectF(image.rect()), scene);
  }
  QVERIFY(image.save(screenshotPath(name)));
  verifyNotBlank(screenshotPath(name));
}

void savePlot(const QString& name, ConvergencePlot& plot, const QSize& size) {
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    plot.renderTo(&painter, QRectF(image.rect()));
  }
  QVERIFY(image.save(screenshotPath(name)));
  verifyNotBlank(screenshotPath(name));
}

}  // namespace

class TestScreenshotsPlots : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(QDir().mkpath(QStringLiteral(IMUCAL_SCREENSHOT_DIR))); }

  void cubePictures() {
    CubeScene scene;
    scene.attitude = levelAttitude(0.0);
    scene.nextTurn = TurnArrow{{1, 1}, 90.0 * units::kDeg};
    scene.instruction = QStringLiteral("Step 1 of 18: rotate +90\u00B0 about +y");
    saveCube(QStringLiteral("cube-level-next-plus-y.png"), scene);

    for (const Quaternion& q : faceAttitudes(0.0))
      if (downAxis(q) == SignedAxis{0, -1}) scene.attitude = q;
    scene.nextTurn = TurnArrow{{2, -1}, 90.0 * units::kDeg};
    scene.instruction = QStringLiteral("Hold still 23 s");
    saveCube(QStringLiteral("cube-minus-x-down-next-minus-z.png"), scene);

    // Half-way through a turn about +x, as an animation frame shows it.
    scene.attitude = levelAttitude(0.0) * Quaternion(Eigen::AngleAxisd(45.0 * units::kDeg, Eigen::Vector3d::UnitX()));
    scene.nextTurn = TurnArrow{{0, 1}, 90.0 * units::kDeg};
    scene.instruction = QStringLiteral("Rotate +90\u00B0 about +x");
    saveCube(QStringLiteral("cube-turning-about-plus-x.png"), scene);

    scene.attitude = faceAttitudes(0.0)[13];
    scene.nextTurn = TurnArrow{{1, -1}, 180.0 * units::kDeg};
    scene.instruction = QStringLiteral("Wrong face: expected +z down");
    saveCube(QStringLiteral("cube-face-13-next-minus-y-180.png"), scene);

    // The unit with x up, at each of the four headings a face-aligned attitude has: the
    // x arrow leaves the top face, whose name it must not cover.
    int k = 0;
    for (const Quaternion& q : faceAttitudes(0.0))
      if (downAxis(q) == SignedAxis{0, -1}) {
        CubeScene up;
        up.attitude = q;
        saveCube(QStringLiteral("cube-x-up-%1.png").arg(k++), up);
      }

    // The Ferraris session's start: x up, tilted by its accelerometer's 4 deg.
    CubeScene tilted;
    tilted.attitude = faceAttitudes(0.0)[0];
    for (const Quaternion& q : faceAttitudes(0.0))
      if (downAxis(q) == SignedAxis{0, -1}) tilted.attitude = q;
    tilted.attitude = tilted.attitude * Quaternion(Eigen::AngleAxisd(4.0 * units::kDeg, Eigen::Vector3d(0.0, 1.0, 1.0).normalized()));
    saveCube(QStringLiteral("cube-x-up-tilted.png"), tilted);

    // Live, half-way through a quarter turn about +y: the outline of where it ends, with
    // the axes that turn dashed (the outline alone is the cube's own silhouette).
    scene.attitude = levelAttitude(0.0) * Quaternion(Eigen::AngleAxisd(45.0 * units::kDeg, Eigen::Vector3d::UnitY()));
    scene.nextTurn = TurnArrow{{1, 1}, 90.0 * units::kDeg};
    scene.outline = attitudeAfterTurn(levelAttitude(0.0), {1, 1}, 90.0 * units::kDeg);
    scene.progress = TurnProgress{45.0 * units::kDeg, 90.0 * units::kDeg, 3.1 * units::kDeg, 3.0 * units::kDeg};
    scene.instruction.clear();
    saveCube(QStringLiteral("cube-live-half-way-plus-y.png"), scene);
  }

  void plotsOfASimulatedCalibration() {
    const SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table1.json");
    const RotationSequence path = namedPath("classic-19-position", spec);
    const Trajectory trajectory = buildTrajectory(path, spec, 7);
    const ErrorTerms truth = drawTrueErrors(spec, 7);
    const std::vector<ImuSample> samples = ImuSimulator(trajectory, spec, truth, SimulationOptions{}).remaining();
    const CalibrationRun run = calibrateLog(samples, spec);
    QVERIFY(!run.failed);
    QVERIFY(run.history.size() > 1000);

    SnapshotBuffer buffer;
    buffer.append(run.history);
    std::vector<double> rotations;
    for (const auto& turn : run.turns) rotations.push_back(turn.first);
    QCOMPARE(rotations.size(), path.turns.size());

    const ObservabilityCurve predicted = predictedObservability(path, spec);
    ObservabilityPlot observability(buffer);
    observability.setTarget(spec.plan.targetObservability);
    observability.setRotationTimes(rotations);
    observability.setPrediction(predicted.times, predicted.degrees);
    savePlot(QStringLiteral("observability.png"), observability, QSize(1100, 700));
    QCOMPARE(observability.emphasisedTerms().size(), std::size_t(ObservabilityPlot::kEmphasised));
    QVERIFY(observability.summaryText().contains(QStringLiteral(" of 21 at target, weakest ")));
    // Half-way through the run, as the live plot shows it, and zoomed into it.
    SnapshotBuffer half;
    half.append(std::vector<CalibrationSnapshot>(run.history.begin(), run.history.begin() + run.history.size() / 2));
    ObservabilityPlot live(half);
    live.setTarget(spec.plan.targetObservability);
    live.setRotationTimes(rotations);
    live.setPrediction(predicted.times, predicted.degrees);
    savePlot(QStringLiteral("observability-half-way.png"), live, QSize(1100, 700));
    live.zoomTo(QRectF(QPointF(300.0, 1.0), QPointF(700.0, 30.0)));
    savePlot(QStringLiteral("observability-half-way-zoomed.png"), live, QSize(1100, 700));

    for (const TermGroup group : kTermGroups) {
      EstimatePlot plot(buffer, group);
      plot.setTruth(truth.toVector());
      plot.setRotationTimes(rotations);
      savePlot(QStringLiteral("estimates-%1.png").arg(static_cast<int>(group)), plot, QSize(900, 520));
    }

    // Vector output: a PDF page with two plots, drawn as paths, no raster image in it.
    const QString pdfPath = screenshotPath(QStringLiteral("plots.pdf"));
    {
      QPdfWriter pdf(pdfPath);
      pdf.setPageSize(QPageSize(QPageSize::A4));
      pdf.setResolution(300);
      QPainter painter(&pdf);
      const QRectF page(0, 0, pdf.width(), pdf.height());
      observability.renderTo(&painter, QRectF(page.x(), page.y(), page.width(), 0.48 * page.height()));
      EstimatePlot gyroBias(buffer, TermGroup::GyroBias);
      gyroBias.setTruth(truth.toVector());
      gyroBias.setRotationTimes(rotations);
      gyroBias.renderTo(&painter, QRectF(page.x(), 0.52 * page.height(), page.width(), 0.48 * page.height()));
    }
    QFile pdfFile(pdfPath);
    QVERIFY(pdfFile.open(QIODevice::ReadOnly));
    const QByteArray pdfBytes = pdfFile.readAll();
    QVERIFY(pdfBytes.startsWith("%PDF"));
    QVERIFY(pdfBytes.size() > 10000);
    QVERIFY2(!pdfBytes.contains("/Subtype /Image"), "the plots went into the PDF as a raster image");
  }
};

QTEST_MAIN(TestScreenshotsPlots)
#include "test_screenshots_plots.moc"
