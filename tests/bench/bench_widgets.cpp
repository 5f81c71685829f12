// Live plotting at the workbench's worst case: 21 observability curves fed at 400 Hz
// for ten simulated minutes, replotted at 10 Hz (offscreen). Compares, in one run,
// the plot as shipped (series adapters over the snapshot buffer, thinned to the canvas)
// with the same adapters drawing every point, and with copying every whole series into
// the curves (setSamples with a QVector) before each replot. Also the cube view's paint
// time per animation frame. Prints one JSON object per line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_engine.h>

#include "imucal/model/units.h"
#include "imucal/widgets/cube_painter.h"
#include "imucal/widgets/observability_plot.h"
#include "imucal/widgets/turn_animation.h"

using namespace imucal;
using namespace imucal::widgets;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kRate = 400.0;       // Hz, snapshots appended
constexpr double kDuration = 600.0;   // s, simulated
constexpr int kSamplesPerReplot = 40; // 400 Hz / 10 Hz
constexpr int kComparisonEvery = 100; // replots between the costly comparison replots
const QSize kPlotSize(1000, 600);

/// A snapshot of a synthetic run: degrees growing in steps at "rotations", estimates
/// settling with a little noise, sigmas shrinking.
CalibrationSnapshot syntheticSnapshot(std::size_t k) {
  CalibrationSnapshot s;
  s.t = static_cast<double>(k) / kRate;
  const double rotations = std::floor(s.t / 40.0);
  for (int term = 0; term < kBaseTermCount; ++term) {
    const double degree = 1.0 + (term % 7 + 1) * rotations * (1.0 + 0.1 * std::sin(0.01 * s.t + term));
    s.observability(term) = degree;
    s.sigma(term) = termDisplayUnit(term).toSi * 20.0 / degree;
    s.estimate(term) = termDisplayUnit(term).toSi * (10.0 + term + std::sin(3.0 * s.t + term) / degree);
  }
  return s;
}

struct Timing {
  double sum = 0.0, worst = 0.0;
  int count = 0;
  void add(double seconds) {
    sum += seconds;
    worst = std::max(worst, seconds);
    ++count;
  }
  double meanMs() const { return count ? 1e3 * sum / count : 0.0; }
  double worstMs() const { return 1e3 * worst; }
};

template <typename F>
double timed(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// A bare QwtPlot with 21 curves on a log axis, like ObservabilityPlot without the legend.
struct BarePlot {
  QwtPlot plot;
  std::vector<QwtPlotCurve*> curves;
  BarePlot() {
    plot.setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
    plot.setCanvasBackground(Qt::white);
    for (int term = 0; term < kBaseTermCount; ++term) {
      auto* curve = new QwtPlotCurve;
      curve->setPen(QColor::fromHsv(term * 17, 200, 200), 1.5);
      curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
      curve->attach(&plot);
      curves.push_back(curve);
    }
  }
};

void showForTiming(QwtPlot& plot) {
  // Paint inside replot(), not later from the event loop, so that the time is the paint's.
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot.canvas()))
    canvas->setPaintAttribute(QwtPlotCanvas::ImmediatePaint, true);
  plot.resize(kPlotSize);
  plot.show();
}

void printTiming(const char* name, const Timing& t, std::size_t points) {
  std::printf("{\"benchmark\": \"%s\", \"curves\": %d, \"points_per_curve_at_end\": %zu, \"replots\": %d, "
              "\"mean_ms\": %.3f, \"worst_ms\": %.3f}\n",
              name, kBaseTermCount, points, t.count, t.meanMs(), t.worstMs());
}

void benchCube() {
  QImage image(600, 640, QImage::Format_ARGB32_Premultiplied);
  const TurnAnimation animation(levelAttitude(0.0), {1, 1}, 90.0 * units::kDeg, 10.0);
  CubeScene scene;
  scene.nextTurn = TurnArrow{{1, 1}, 90.0 * units::kDeg};
  scene.instruction = QStringLiteral("rotate +90\u00B0 about +y");
  Timing t;
  const int frames = 600;  // ten seconds at 60 frames per second
  for (int frame = 0; frame < frames; ++frame) {
    scene.attitude = animation.attitudeAt(frame / 60.0);
    image.fill(Qt::white);
    t.add(timed([&] {
      QPainter painter(&image);
      paintCube(painter, QRectF(image.rect()), scene);
    }));
  }
  std::printf("{\"benchmark\": \"cube_paint\", \"image\": \"600x640\", \"frames\": %d, \"mean_ms\": %.3f, "
              "\"worst_ms\": %.3f, \"frame_budget_ms\": 16.7}\n",
              t.count, t.meanMs(), t.worstMs());
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);

  SnapshotBuffer buffer;
  ObservabilityPlot shipped(buffer);
  showForTiming(shipped);

  BarePlot adapterFull, copying;
  showForTiming(adapterFull.plot);
  showForTiming(copying.plot);
  const PointBudget everyPoint{std::numeric_limits<std::size_t>::max()};
  for (int term = 0; term < kBaseTermCount; ++term)
    adapterFull.curves[term]->setData(
        new TermCurveSeries(buffer, term, TermCurveSeries::Quantity::Observability, everyPoint));

  Timing shippedAll, shippedCompared, fullCompared, copyCompared;
  const auto total = static_cast<std::size_t>(kRate * kDuration);
  int tick = 0;
  for (std::size_t k = 0; k < total; ++k) {
    buffer.append(syntheticSnapshot(k));
    if ((k + 1) % kSamplesPerReplot != 0) continue;
    const double shippedSeconds = timed([&] { shipped.replot(); });
    shippedAll.add(shippedSeconds);
    if (++tick % kComparisonEvery != 0) continue;
    shippedCompared.add(shippedSeconds);
    copyCompared.add(timed([&] {
      for (int term = 0; term < kBaseTermCount; ++term) {
        QVector<QPointF> points(static_cast<int>(buffer.size()));
        for (std::size_t i = 0; i < buffer.size(); ++i)
          points[static_cast<int>(i)] = QPointF(buffer.time(i), buffer.observability(term, i));
        copying.curves[term]->setSamples(points);
      }
      copying.plot.replot();
    }));
    fullCompared.add(timed([&] { adapterFull.plot.replot(); }));
  }

  printTiming("plot_replot_adapter_thinned (as shipped)", shippedAll, buffer.size());
  printTiming("plot_replot_adapter_thinned (comparison ticks)", shippedCompared, buffer.size());
  printTiming("plot_replot_adapter_every_point", fullCompared, buffer.size());
  printTiming("plot_replot_copy_whole_series", copyCompared, buffer.size());
  std::printf("{\"ratio\": \"copy_whole_series / adapter_every_point\", \"value\": %.2f}\n",
              copyCompared.meanMs() / fullCompared.meanMs());
  std::printf("{\"ratio\": \"copy_whole_series / adapter_thinned\", \"value\": %.2f}\n",
              copyCompared.meanMs() / shippedCompared.meanMs());
  benchCube();
  return 0;
}
