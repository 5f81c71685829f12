// The convergence plots and their data: buffer ranges, series adapters read by index
// (no copies), thinning, display units, curve counts, axis ranges after appends, the
// log axis, legend toggles, dash patterns within a group, rotation markers and their
// numbers, and coalesced replots; the observability plot's weakest five, end labels,
// count and prediction; the readout under the cursor, zoom and pan.
#include <QApplication>
#include <QMouseEvent>
#include <QPen>
#include <QSet>
#include <QSignalSpy>
#include <QtTest>

#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>

#include "imucal/model/units.h"
#include "imucal/widgets/display_text.h"
#include "imucal/widgets/end_labels.h"
#include "imucal/widgets/estimate_plot.h"
#include "imucal/widgets/observability_plot.h"
#include "imucal/widgets/snapshot_series.h"

using namespace imucal;
using namespace imucal::widgets;

namespace {

/// Snapshot k of a synthetic run: t = k / 10 s; Bgx estimate going to 20 deg/h with a
/// shrinking sigma; degrees growing from 1 at term-dependent rates.
CalibrationSnapshot syntheticSnapshot(int k) {
  CalibrationSnapshot s;
  s.t = 0.1 * k;
  for (int term = 0; term < kBaseTermCount; ++term) {
    const double scale = termDisplayUnit(term).toSi;
    s.estimate(term) = (term + 1) * scale * (1.0 - std::exp(-0.05 * k));
    s.sigma(term) = 5.0 * scale / std::sqrt(1.0 + k);
    s.observability(term) = 1.0 + 0.01 * (term + 1) * k;
  }
  s.estimate(0) = 20.0 * units::kDegPerHour;
  return s;
}

/// Snapshot k of a run whose degrees stay at `degrees` (t = k / 10 s).
CalibrationSnapshot flatSnapshot(int k, const TermVector& degrees) {
  CalibrationSnapshot s = syntheticSnapshot(k);
  s.observability = degrees;
  return s;
}

/// Degrees 20 + term, except the five weakest: Kgzy 2, Kazz 3, Bay 4, Kgxx 5, Kaxx 6.
TermVector fiveWeakDegrees() {
  TermVector degrees;
  for (int term = 0; term < kTermCount; ++term) degrees(term) = 20.0 + term;
  degrees(11) = 2.0;
  degrees(20) = 3.0;
  degrees(4) = 4.0;
  degrees(6) = 5.0;
  degrees(15) = 6.0;
  return degrees;
}

std::vector<CalibrationSnapshot> syntheticRun(int count) {
  std::vector<CalibrationSnapshot> run;
  for (int k = 0; k < count; ++k) run.push_back(syntheticSnapshot(k));
  return run;
}

/// A mouse event on the plot's canvas, as a user's hand makes it.
void sendMouse(ConvergencePlot& plot, QEvent::Type type, const QPoint& position, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(type, position, plot.canvas()->mapToGlobal(position), button, buttons, modifiers);
  QApplication::sendEvent(plot.canvas(), &event);
}

void drag(ConvergencePlot& plot, const QPoint& from, const QPoint& to, Qt::KeyboardModifiers modifiers) {
  sendMouse(plot, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
  sendMouse(plot, QEvent::MouseMove, (from + to) / 2, Qt::NoButton, Qt::LeftButton, modifiers);
  sendMouse(plot, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, modifiers);
  sendMouse(plot, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
}

/// The canvas pixel of a point in plot coordinates.
QPoint canvasPixel(const QwtPlot& plot, const QPointF& point) {
  return QPoint(qRound(plot.canvasMap(QwtPlot::xBottom).transform(point.x())),
                qRound(plot.canvasMap(QwtPlot::yLeft).transform(point.y())));
}

bool sameInterval(const QwtScaleDiv& axis, double lower, double upper) {
  return std::abs(axis.lowerBound() - lower) < 1e-9 && std::abs(axis.upperBound() - upper) < 1e-9;
}

int attachedItems(const QwtPlot& plot, int rtti) {
  int n = 0;
  for (const QwtPlotItem* item : plot.itemList())
    if (item->rtti() == rtti) ++n;
  return n;
}

/// What tells a pen apart in grey: its dash pattern (empty when solid).
QVector<qreal> dashOf(const QPen& pen) { return pen.style() == Qt::SolidLine ? QVector<qreal>() : pen.dashPattern(); }

QwtLegendLabel* legendLabel(ConvergencePlot& plot, const QwtPlotItem* item) {
  auto* legend = qobject_cast<QwtLegend*>(plot.legend());
  return legend ? qobject_cast<QwtLegendLabel*>(legend->legendWidget(plot.itemToInfo(const_cast<QwtPlotItem*>(item))))
                : nullptr;
}

/// Counts its replots.
class CountingPlot : public ObservabilityPlot {
 public:
  using ObservabilityPlot::ObservabilityPlot;
  void replot() override {
    ++replots;
    ObservabilityPlot::replot();
  }
  int replots = 0;
};

}  // namespace

class TestConvergencePlot : public QObject {
  Q_OBJECT

 private slots:
  void bufferKeepsColumnsAndRanges() {
    SnapshotBuffer buffer;
    QSignalSpy appended(&buffer, &SnapshotBuffer::appended);
    buffer.append(syntheticRun(50));
    QCOMPARE(appended.count(), 1);
    buffer.append(syntheticSnapshot(50));
    QCOMPARE(appended.count(), 2);
    QCOMPARE(buffer.size(), std::size_t(51));
    QCOMPARE(buffer.time(50), 5.0);
    QCOMPARE(buffer.timeRange().min, 0.0);
    QCOMPARE(buffer.timeRange().max, 5.0);
    QCOMPARE(buffer.observabilityRange(20).min, 1.0);
    QCOMPARE(buffer.observabilityRange(20).max, 1.0 + 0.21 * 50);
    const CalibrationSnapshot first = syntheticSnapshot(0);
    QCOMPARE(buffer.bandRange(3).min, first.estimate(3) - first.sigma(3));
    buffer.clear();
    QCOMPARE(buffer.size(), std::size_t(0));
    QVERIFY(buffer.timeRange().isEmpty());
  }

  void adaptersReadTheBufferAsItGrows() {
    SnapshotBuffer buffer;
    PointBudget budget;
    const TermCurveSeries estimate(buffer, 0, TermCurveSeries::Quantity::Estimate, budget);
    const TermBandSeries band(buffer, 0, budget);
    QCOMPARE(estimate.size(), size_t(0));
    QVERIFY(estimate.boundingRect().width() < 0.0);  // nothing for autoscaling
    buffer.append(syntheticRun(30));
    QCOMPARE(estimate.size(), size_t(30));
    buffer.append(syntheticSnapshot(30));
    QCOMPARE(estimate.size(), size_t(31));  // the same adapter sees the append
    QCOMPARE(band.size(), size_t(31));
    QCOMPARE(estimate.sample(30).x(), 3.0);
  }

  void estimatesAreInDisplayUnits() {
    SnapshotBuffer buffer;
    PointBudget budget;
    buffer.append(syntheticSnapshot(4));
    const TermCurveSeries bgx(buffer, 0, TermCurveSeries::Quantity::Estimate, budget);
    QVERIFY(std::abs(bgx.sample(0).y() - 20.0) < 1e-12);  // 20 deg/h stored in rad/s
    const TermBandSeries band(buffer, 0, budget);
    const double sigmaDegH = 5.0 / std::sqrt(5.0);
    QVERIFY(std::abs(band.sample(0).interval.minValue() - (20.0 - sigmaDegH)) < 1e-12);
    QVERIFY(std::abs(band.sample(0).interval.maxValue() - (20.0 + sigmaDegH)) < 1e-12);
    // a scale factor in ppm, a degree left as it is
    const TermCurveSeries kgxx(buffer, 6, TermCurveSeries::Quantity::Estimate, budget);
    QVERIFY(std::abs(kgxx.sample(0).y() - 7.0 * (1.0 - std::exp(-0.2))) < 1e-9);
    const TermCurveSeries degree(buffer, 6, TermCurveSeries::Quantity::Observability, budget);
    QCOMPARE(degree.sample(0).y(), 1.0 + 0.07 * 4);
  }

  void thinningKeepsStablePointsAndTheLast() {
    const Thinning small(10, 100);
    QCOMPARE(small.size(), std::size_t(10));
    QCOMPARE(small.index(9), std::size_t(9));
    const Thinning large(100001, 1000);
    QVERIFY(large.size() <= 1001);
    QCOMPARE(large.stride(), std::size_t(128));  // a power of two
    QCOMPARE(large.index(1), std::size_t(128));
    QCOMPARE(large.index(large.size() - 1), std::size_t(100000));
    // Growing by one keeps the stride, hence the points already drawn.
    QCOMPARE(Thinning(100002, 1000).stride(), large.stride());
    SnapshotBuffer buffer;
    PointBudget budget{100};
    buffer.append(syntheticRun(1000));
    const TermCurveSeries series(buffer, 2, TermCurveSeries::Quantity::Observability, budget);
    QVERIFY(series.size() <= 101);
    QCOMPARE(series.sample(series.size() - 1).x(), buffer.time(999));
  }

  void observabilityPlotHasAllTermsAndTheTarget() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotCurve), 2 * kTermCount);  // achieved and predicted
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 2);  // the target, the ring on the weakest
    QVERIFY(plot.legend() == nullptr);  // the end labels name the curves
    QCOMPARE(plot.targetMarker()->yValue(), 10.0);
    QCOMPARE(plot.terms().size(), std::size_t(kTermCount));
    // The G curves show only for a model with g-sensitivity.
    QVERIFY(plot.curve(kBaseTermCount - 1)->isVisible() && !plot.curve(kGSensitivityOffset)->isVisible());
    plot.setTermCount(kTermCount);
    QVERIFY(plot.curve(kTermCount - 1)->isVisible());
    QVERIFY(dynamic_cast<const QwtLogScaleEngine*>(plot.axisScaleEngine(QwtPlot::yLeft)) != nullptr);
  }

  void logAxisCoversTheDegreesAfterAppends() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.resize(800, 500);
    buffer.append(syntheticRun(200));
    plot.replot();
    QCOMPARE(plot.curve(20)->dataSize(), size_t(200));
    const QwtScaleDiv& y = plot.axisScaleDiv(QwtPlot::yLeft);
    const double maxDegree = 1.0 + 0.21 * 199;
    QVERIFY(y.lowerBound() <= 1.0 && y.lowerBound() > 0.0);
    QVERIFY2(y.upperBound() >= maxDegree, qPrintable(QString::number(y.upperBound())));
    const QwtScaleDiv& x = plot.axisScaleDiv(QwtPlot::xBottom);
    QVERIFY(x.lowerBound() <= 0.0 && x.upperBound() >= 19.9);
    // more data: the axis follows
    for (int k = 200; k < 400; ++k) buffer.append(syntheticSnapshot(k));
    plot.replot();
    QCOMPARE(plot.curve(20)->dataSize(), size_t(400));
    QVERIFY(plot.axisScaleDiv(QwtPlot::yLeft).upperBound() >= 1.0 + 0.21 * 399);
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 39.9);
  }

  void targetStaysOnTheAxis() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    buffer.append(syntheticRun(5));  // degrees up to 1.84, below the target
    plot.setTarget(30.0);
    plot.replot();
    QVERIFY(plot.axisScaleDiv(QwtPlot::yLeft).upperBound() >= 30.0);
  }

  void weakestFiveInColourTheRestFaded() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.replot();
    QCOMPARE(plot.weakestTerm(), -1);  // no data, nothing to rank
    QVERIFY(plot.emphasisedTerms().empty() && plot.summaryText().isEmpty());
    for (int k = 0; k < 50; ++k) buffer.append(flatSnapshot(k, fiveWeakDegrees()));
    plot.setTarget(3.5);  // all but Kgzy (2) and Kazz (3) reach it
    plot.replot();
    QCOMPARE(plot.termsAtTarget(), 19);
    QCOMPARE(plot.weakestTerm(), 11);
    QCOMPARE(plot.summaryText(), QStringLiteral("19 of 21 at target, weakest Kgzy ") + significantText(2.0, 3));
    QCOMPARE(plot.title().text(), QStringLiteral("Observability degree: ") + plot.summaryText());  // shown there
    QCOMPARE(plot.emphasisedTerms(), (std::vector<int>{4, 6, 11, 15, 20}));
    int thick = 0;
    QSet<QRgb> colours;
    for (int term = 0; term < kBaseTermCount; ++term) {
      const QPen pen = plot.curve(term)->pen();
      const bool emphasised = pen.widthF() > 2.0;
      thick += emphasised ? 1 : 0;
      if (emphasised) colours.insert(pen.color().rgb());
      else QCOMPARE(pen.color(), QColor(190, 190, 190));
      QVERIFY(pen.style() == Qt::SolidLine);
    }
    QCOMPARE(thick, 5);
    QCOMPARE(colours.size(), 5);  // five colours for the five

    // Targets of their own (a sigma target): Kgzy needs only 1.5 and Bay (4) exactly its
    // 4, so both count; Kazz (3) still falls short of its 4.
    TermVector own = TermVector::Constant(4.0);
    own(11) = 1.5;
    plot.setTermTargets(own);
    plot.replot();
    QCOMPARE(plot.termsAtTarget(), 20);
    plot.setTermTargets(TermVector::Constant(3.5));
    plot.replot();
    QCOMPARE(plot.termsAtTarget(), 19);

    // The G terms count only in a model that has them.
    plot.setTermCount(kTermCount);
    plot.replot();
    QCOMPARE(plot.summaryText(), QStringLiteral("28 of 30 at target, weakest Kgzy ") + significantText(2.0, 3));
  }

  void weakestFollowsTheLatestSnapshot() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    buffer.append(flatSnapshot(0, fiveWeakDegrees()));
    TermVector later = fiveWeakDegrees();
    later(11) = 50.0;  // Kgzy catches up: Kazz is the weakest now, Bgx among the five
    later(0) = 7.0;
    buffer.append(flatSnapshot(1, later));
    plot.replot();
    QCOMPARE(plot.weakestTerm(), 20);
    QCOMPARE(plot.emphasisedTerms(), (std::vector<int>{0, 4, 6, 15, 20}));
    QCOMPARE(plot.termsAtTarget(), 16);  // target 10: Bgx, Bay, Kgxx, Kaxx, Kazz below it
    QCOMPARE(plot.weakestMarker()->value(), QPointF(0.1, 3.0));
    QVERIFY(plot.weakestMarker()->isVisible());
  }

  void endLabelsSitAtTheCurveEnds() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.resize(800, 500);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    TermVector crowded = fiveWeakDegrees();  // the five ending within 2 % of each other
    for (const int term : {4, 6, 11, 15, 20}) crowded(term) = 2.0 + 0.01 * term;
    for (int k = 0; k < 100; ++k) buffer.append(flatSnapshot(k, crowded));
    plot.replot();
    const std::vector<EndLabel>& labels = plot.endLabels()->labels();
    QCOMPARE(labels.size(), std::size_t(5));
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const int term = plot.emphasisedTerms()[i];
      QCOMPARE(labels[i].text, termName(term));
      QCOMPARE(labels[i].point, plot.curve(term)->data()->sample(plot.curve(term)->dataSize() - 1));
      QCOMPARE(labels[i].point, QPointF(9.9, crowded(term)));
      QCOMPARE(labels[i].colour, plot.curve(term)->pen().color());
    }
    // There is room right of the ends, and the labels stand apart, inside the canvas.
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 9.9 * 1.07);
    const QRectF canvasRect = plot.canvas()->contentsRect();
    const std::vector<QRectF> rects = plot.endLabels()->placements(
        plot.canvasMap(QwtPlot::xBottom), plot.canvasMap(QwtPlot::yLeft), canvasRect, plot.canvas()->font());
    for (std::size_t i = 0; i < rects.size(); ++i) {
      QVERIFY(rects[i].left() > canvasPixel(plot, labels[i].point).x());
      QVERIFY(rects[i].top() >= canvasRect.top() && rects[i].bottom() <= canvasRect.bottom());
      for (std::size_t j = 0; j < i; ++j) QVERIFY2(!rects[i].intersects(rects[j]), qPrintable(labels[i].text));
    }
    // At the right edge of the canvas, left of the point.
    plot.zoomTo(QRectF(QPointF(0.0, 1.5), QPointF(9.9, 60.0)));
    const std::vector<QRectF> edge = plot.endLabels()->placements(
        plot.canvasMap(QwtPlot::xBottom), plot.canvasMap(QwtPlot::yLeft), canvasRect, plot.canvas()->font());
    for (std::size_t i = 0; i < edge.size(); ++i) QVERIFY(edge[i].right() < canvasPixel(plot, labels[i].point).x());
  }

  void predictionIsDashedBesideTheAchieved() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    TermVector start = TermVector::Ones(), end = fiveWeakDegrees();
    end(11) = 80.0;  // the plan expects Kgzy to come good; Bgx to stay weak
    end(0) = 1.5;
    plot.setPrediction({0.0, 60.0, 200.0}, {start, 0.5 * (start + end), end});
    plot.replot();
    QCOMPARE(plot.predictedCurve(11)->dataSize(), size_t(3));
    QCOMPARE(plot.predictedCurve(11)->data()->sample(1), QPointF(60.0, 40.5));
    QCOMPARE(plot.predictedCurve(11)->data()->sample(2), QPointF(200.0, 80.0));
    // Before the run: the weakest of the prediction's end, labelled there.
    QCOMPARE(plot.weakestTerm(), 0);
    QCOMPARE(plot.emphasisedTerms(), (std::vector<int>{0, 4, 6, 15, 20}));
    QVERIFY(plot.summaryText().isEmpty());  // nothing achieved yet
    QCOMPARE(plot.endLabels()->labels().front().point, QPointF(200.0, 1.5));
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 200.0);

    for (int k = 0; k < 50; ++k) buffer.append(flatSnapshot(k, fiveWeakDegrees()));
    plot.replot();
    for (const int term : plot.emphasisedTerms()) {
      const QPen achieved = plot.curve(term)->pen(), predicted = plot.predictedCurve(term)->pen();
      QVERIFY(plot.predictedCurve(term)->isVisible());
      QCOMPARE(predicted.color(), achieved.color());
      QCOMPARE(predicted.style(), Qt::CustomDashLine);
      QVERIFY(predicted.widthF() < achieved.widthF());
    }
    QVERIFY(!plot.predictedCurve(1)->isVisible());  // a faded term's prediction is left out
    // Hiding a term hides its prediction too.
    plot.setTermVisible(11, false);
    plot.replot();
    QVERIFY(!plot.predictedCurve(11)->isVisible() && !plot.curve(11)->isVisible());
    plot.clearPrediction();
    plot.replot();
    QCOMPARE(plot.predictedCurve(4)->dataSize(), size_t(0));
    QVERIFY(!plot.predictedCurve(4)->isVisible());
  }

  void readoutNamesTheNearestTerm() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.resize(800, 500);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    for (int k = 0; k < 100; ++k) buffer.append(flatSnapshot(k, fiveWeakDegrees()));
    plot.replot();
    const QString onKgzy = plot.readoutAt(canvasPixel(plot, QPointF(5.0, 2.0)));
    // the value where the cursor is: 2 within a pixel
    QVERIFY2(onKgzy.startsWith(QStringLiteral("Kgzy: 5.0 s, 2.0")) ||
                 onKgzy.startsWith(QStringLiteral("Kgzy: 5.0 s, 1.9")),
             qPrintable(onKgzy));
    const QString onKazz = plot.readoutAt(canvasPixel(plot, QPointF(2.0, 3.0)) + QPoint(0, 4));  // a little below
    QVERIFY2(onKazz.startsWith(QStringLiteral("Kazz: 2.0 s, ")), qPrintable(onKazz));
    // Far from every curve: time and value only.
    const QPoint empty = canvasPixel(plot, QPointF(5.0, 10.0));
    QCOMPARE(plot.readoutAt(empty),
             QStringLiteral("%1 s, %2")
                 .arg(fixedText(plot.invTransform(QwtPlot::xBottom, empty.x()), 1),
                      significantText(plot.invTransform(QwtPlot::yLeft, empty.y()), 3)));

    // An estimate plot says its unit.
    EstimatePlot biases(buffer, TermGroup::GyroBias);
    biases.resize(800, 500);
    biases.show();
    QVERIFY(QTest::qWaitForWindowExposed(&biases));
    biases.replot();
    const QString onBgx = biases.readoutAt(canvasPixel(biases, QPointF(5.0, 20.0)));
    QVERIFY2(onBgx.startsWith(QStringLiteral("Bgx: 5.0 s, ")) && onBgx.endsWith(QStringLiteral(" \u00B0/h")),
             qPrintable(onBgx));
  }

  void zoomStaysWhileSnapshotsArrive() {
    SnapshotBuffer buffer;
    CountingPlot plot(buffer);
    plot.resize(800, 500);
    buffer.append(syntheticRun(100));
    plot.replot();
    QVERIFY(!plot.isZoomed());
    plot.zoomTo(QRectF(QPointF(2.0, 1.5), QPointF(6.0, 3.0)));
    QVERIFY(plot.isZoomed());
    QVERIFY(sameInterval(plot.axisScaleDiv(QwtPlot::xBottom), 2.0, 6.0));
    QVERIFY(sameInterval(plot.axisScaleDiv(QwtPlot::yLeft), 1.5, 3.0));
    for (int k = 100; k < 400; ++k) buffer.append(syntheticSnapshot(k));
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isReplotPending(), 5000);  // the live replot
    QVERIFY(sameInterval(plot.axisScaleDiv(QwtPlot::xBottom), 2.0, 6.0));
    QVERIFY(sameInterval(plot.axisScaleDiv(QwtPlot::yLeft), 1.5, 3.0));
    QCOMPARE(plot.curve(20)->dataSize(), size_t(400));  // the data went in all the same
    plot.resetZoom();
    QVERIFY(!plot.isZoomed());
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 39.9);
    QVERIFY(plot.axisScaleDiv(QwtPlot::yLeft).upperBound() >= 1.0 + 0.21 * 399);
    // and follows the data again
    for (int k = 400; k < 600; ++k) buffer.append(syntheticSnapshot(k));
    plot.replot();
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 59.9);
    // A new session forgets the zoom.
    plot.zoomTo(QRectF(QPointF(2.0, 1.5), QPointF(6.0, 3.0)));
    buffer.clear();
    plot.replot();
    QVERIFY(!plot.isZoomed());
  }

  void mouseZoomsPansAndResets() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.resize(800, 500);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    buffer.append(syntheticRun(200));
    plot.replot();
    // A drag zooms into its rectangle.
    const QPoint from(200, 100), to(500, 300);
    const double t0 = plot.invTransform(QwtPlot::xBottom, from.x()), t1 = plot.invTransform(QwtPlot::xBottom, to.x());
    drag(plot, from, to, Qt::NoModifier);
    QVERIFY(plot.isZoomed());
    const QwtScaleDiv zoomed = plot.axisScaleDiv(QwtPlot::xBottom);
    QVERIFY2(std::abs(zoomed.lowerBound() - t0) < 0.1 && std::abs(zoomed.upperBound() - t1) < 0.1,
             qPrintable(QStringLiteral("%1 %2").arg(zoomed.lowerBound()).arg(zoomed.upperBound())));
    // A right click: the whole run again.
    sendMouse(plot, QEvent::MouseButtonPress, to, Qt::RightButton, Qt::RightButton);
    sendMouse(plot, QEvent::MouseButtonRelease, to, Qt::RightButton, Qt::NoButton);
    QVERIFY(!plot.isZoomed());
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 19.9);
    // Shift + drag pans: the interval moves, its width stays.
    const QwtScaleDiv before = plot.axisScaleDiv(QwtPlot::xBottom);
    drag(plot, QPoint(400, 200), QPoint(300, 200), Qt::ShiftModifier);
    const QwtScaleDiv panned = plot.axisScaleDiv(QwtPlot::xBottom);
    QVERIFY(plot.isZoomed());
    QVERIFY(panned.lowerBound() > before.lowerBound());
    QVERIFY(std::abs(panned.range() - before.range()) < 1e-6 * before.range());
    // A double-click: the whole run again, from a pan too.
    QTest::mouseDClick(plot.canvas(), Qt::LeftButton, Qt::NoModifier, QPoint(400, 200));
    QVERIFY(!plot.isZoomed());
  }

  void groupPlotHasEstimatesBandsAndTruth() {
    SnapshotBuffer buffer;
    EstimatePlot plot(buffer, TermGroup::GyroBias);
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotCurve), 3);
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotIntervalCurve), 3);
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 3);  // truth lines
    QVERIFY(!plot.truthMarker(0)->isVisible());
    TermVector truth = TermVector::Zero();
    truth(0) = 35.0 * units::kDegPerHour;
    plot.setTruth(truth);
    QVERIFY(plot.truthMarker(0)->isVisible());
    QVERIFY(std::abs(plot.truthMarker(0)->yValue() - 35.0) < 1e-12);
    buffer.append(syntheticRun(100));
    plot.replot();
    QCOMPARE(plot.sigmaBand(2)->dataSize(), size_t(100));
    const QwtScaleDiv& y = plot.axisScaleDiv(QwtPlot::yLeft);
    QVERIFY(y.upperBound() >= 35.0);  // the truth is on the axis
    QVERIFY(y.lowerBound() <= -5.0);  // and the first band: 0 -/+ 5 deg/h

    QCOMPARE(EstimatePlot(buffer, TermGroup::GyroNonOrthogonality).terms().size(), std::size_t(6));
    QCOMPARE(EstimatePlot(buffer, TermGroup::AccelNonOrthogonality).terms().size(), std::size_t(3));
    QCOMPARE(EstimatePlot(buffer, TermGroup::AccelScaleFactor).terms(), (std::vector<int>{15, 18, 20}));
  }

  void legendClickHidesATerm() {
    SnapshotBuffer buffer;
    EstimatePlot plot(buffer, TermGroup::AccelBias);
    plot.setTruth(TermVector::Ones());
    plot.show();
    QwtLegendLabel* label = legendLabel(plot, plot.estimateCurve(1));
    QVERIFY(label != nullptr);
    QVERIFY(label->isChecked());
    QTest::mouseClick(label, Qt::LeftButton);
    QVERIFY(!label->isChecked());
    QVERIFY(!plot.isTermVisible(4));
    QVERIFY(!plot.estimateCurve(1)->isVisible());
    QVERIFY(!plot.sigmaBand(1)->isVisible());
    QVERIFY(!plot.truthMarker(1)->isVisible());
    QVERIFY(plot.estimateCurve(0)->isVisible());
    QTest::mouseClick(label, Qt::LeftButton);
    QVERIFY(plot.isTermVisible(4) && plot.truthMarker(1)->isVisible());
    // and from code, with the legend following
    plot.setTermVisible(5, false);
    QVERIFY(!legendLabel(plot, plot.estimateCurve(2))->isChecked());
  }

  void termsOfAGroupHaveTheirOwnPen() {
    SnapshotBuffer buffer;
    for (const TermGroup group : kTermGroups) {
      EstimatePlot plot(buffer, group);
      const int count = static_cast<int>(plot.terms().size());
      for (int i = 0; i < count; ++i) {
        const QVector<qreal> dash = dashOf(plot.estimateCurve(i)->pen());
        // The band: a translucent fill in the estimate's colour, without edges (dashed
        // edges made the report heavy, bench_report).
        QCOMPARE(plot.sigmaBand(i)->pen().style(), Qt::NoPen);
        QCOMPARE(plot.sigmaBand(i)->brush().color().rgb(), plot.estimateCurve(i)->pen().color().rgb());
        QVERIFY(plot.sigmaBand(i)->brush().color().alpha() < 255);
        QVERIFY(!dashOf(plot.truthMarker(i)->linePen()).isEmpty());  // the truth: thin and dashed
        QVERIFY(plot.truthMarker(i)->linePen().widthF() < plot.estimateCurve(i)->pen().widthF());
        // Five dashes and six colours: the nine G terms differ in one or the other.
        for (int j = 0; j < i; ++j)
          QVERIFY2(dashOf(plot.estimateCurve(j)->pen()) != dash ||
                       plot.estimateCurve(j)->pen().color() != plot.estimateCurve(i)->pen().color(),
                   qPrintable(plot.title().text()));
      }
    }
  }

  void rotationNumbersThinOutOnANarrowPlot() {
    SnapshotBuffer buffer;
    buffer.append(syntheticRun(6000));  // 0 .. 600 s
    std::vector<double> times;
    for (int k = 0; k < 30; ++k) times.push_back(10.0 + 19.0 * k);
    ObservabilityPlot plot(buffer);
    plot.setRotationTimes(times);
    plot.resize(320, 240);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    const std::vector<int> narrow = plot.numberedRotations();
    QCOMPARE(plot.rotationMarkerCount(), std::size_t(30));  // every marker stays
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 32);
    QVERIFY2(!narrow.empty() && narrow.size() < 30, qPrintable(QString::number(narrow.size())));
    const int step = narrow.front();
    for (std::size_t k = 0; k < narrow.size(); ++k) QCOMPARE(narrow[k], step * static_cast<int>(k + 1));
    // Side by side they fit: each number ends before the next one starts.
    const QwtScaleMap x = plot.canvasMap(QwtPlot::xBottom);
    const QFontMetricsF metrics(QwtText(QStringLiteral("1")).font());
    for (std::size_t k = 1; k < narrow.size(); ++k)
      QVERIFY(x.transform(times[std::size_t(narrow[k] - 1)]) - x.transform(times[std::size_t(narrow[k - 1] - 1)]) >
              metrics.horizontalAdvance(QString::number(narrow[k - 1])));

    plot.resize(2400, 240);  // wide enough for all thirty
    QTRY_COMPARE(plot.numberedRotations().size(), std::size_t(30));
  }

  void rotationMarkersAreVerticalLines() {
    SnapshotBuffer buffer;
    ObservabilityPlot plot(buffer);
    plot.setRotationTimes({60.0, 120.0, 180.0});
    QCOMPARE(plot.rotationMarkerCount(), std::size_t(3));
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 5);
    plot.setRotationTimes({90.0});
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 3);
  }

  void appendsCoalesceIntoOneReplot() {
    SnapshotBuffer buffer;
    CountingPlot plot(buffer);
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isReplotPending(), 5000);  // the one its set-up asked for
    plot.replots = 0;
    for (int k = 0; k < 100; ++k) buffer.append(syntheticSnapshot(k));
    QVERIFY(plot.isReplotPending());
    QCOMPARE(plot.replots, 0);
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isReplotPending(), 5000);
    QCOMPARE(plot.replots, 1);  // a hundred appends, one replot
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 9.9);
    QTest::qWait(150);
    QCOMPARE(plot.replots, 1);  // and nothing more without new data
  }
};

QTEST_MAIN(TestConvergencePlot)
#include "test_convergence_plot.moc"
