// The convergence plots and their data: buffer ranges, series adapters read by index
// (no copies), thinning, display units, curve counts, axis ranges after appends, the
// log axis, legend toggles, dash patterns within a group, rotation markers and their
// numbers, and coalesced replots.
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

std::vector<CalibrationSnapshot> syntheticRun(int count) {
  std::vector<CalibrationSnapshot> run;
  for (int k = 0; k < count; ++k) run.push_back(syntheticSnapshot(k));
  return run;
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
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotCurve), kTermCount);
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 1);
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
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 31);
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
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 4);
    plot.setRotationTimes({90.0});
    QCOMPARE(attachedItems(plot, QwtPlotItem::Rtti_PlotMarker), 2);
  }

  void appendsCoalesceIntoOneReplot() {
    SnapshotBuffer buffer;
    CountingPlot plot(buffer);
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isReplotPending(), 1000);  // the one its set-up asked for
    plot.replots = 0;
    for (int k = 0; k < 100; ++k) buffer.append(syntheticSnapshot(k));
    QVERIFY(plot.isReplotPending());
    QCOMPARE(plot.replots, 0);
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isReplotPending(), 1000);
    QCOMPARE(plot.replots, 1);  // a hundred appends, one replot
    QVERIFY(plot.axisScaleDiv(QwtPlot::xBottom).upperBound() >= 9.9);
    QTest::qWait(150);
    QCOMPARE(plot.replots, 1);  // and nothing more without new data
  }
};

QTEST_MAIN(TestConvergencePlot)
#include "test_convergence_plot.moc"
