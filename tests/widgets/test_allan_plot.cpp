// The Allan plot (widgets/allan_plot.h) draws what the noise figures say: each axis's
// curve in the spec's units, and the lines its figures were read from at their values
// (the white line through N at 1 s, the floor at 0.664 B), dashed where measured and
// dotted where a bound.
#include <QtTest>
#include <cmath>

#include "imucal/model/units.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/sim/trajectory.h"
#include "imucal/widgets/allan_plot.h"

using namespace imucal;

class TestAllanPlot : public QObject {
  Q_OBJECT
 private slots:
  void drawsTheCurvesAndTheirLines();
};

void TestAllanPlot::drawsTheCurvesAndTheirLines() {
  SensorSpec spec = SensorSpec::defaults();
  spec.gyro.arw = 0.3 * units::kDegPerSqrtHour;
  Trajectory still(siteOf(spec), levelAttitude(0.0));
  still.addStill(600.0);
  const std::vector<ImuSample> samples = ImuSimulator(still, spec, ErrorTerms{}, SimulationOptions{}).remaining();
  const NoiseReport report = noiseOfSamples(samples, 0, samples.size());
  widgets::AllanPlot gyro(0), accel(1);
  gyro.setReport(report);
  accel.setReport(report);
  for (int axis = 0; axis < 3; ++axis) {
    const ChannelNoise& c = report.channels[std::size_t(axis)];
    const QPolygonF curve = gyro.curve(axis);
    QCOMPARE(curve.size(), int(c.curve.points.size()));
    QCOMPARE(curve.front().y(), c.curve.points.front().adev / units::kDegPerHour);
    // The white line passes N / sqrt(tau): at its middle point too, in deg/h.
    const QPolygonF white = gyro.line(axis, 0);
    QCOMPARE(white.size(), 3);
    QVERIFY(std::abs(white[1].y() - c.white.value / std::sqrt(white[1].x()) / units::kDegPerHour) < 1e-9 * white[1].y());
    QVERIFY(c.white.measured() && !gyro.lineIsBound(axis, 0));
    const QPolygonF floor = gyro.line(axis, 1);
    QVERIFY(std::abs(floor[0].y() - kFlickerFloor * c.instability.value / units::kDegPerHour) < 1e-9 * floor[0].y());
    QCOMPARE(gyro.lineIsBound(axis, 1), !c.instability.measured());
    QVERIFY(accel.curve(axis).size() > 10);
    QCOMPARE(accel.curve(axis).front().y(), report.channels[std::size_t(3 + axis)].curve.points.front().adev / units::kMicroG);
  }
  // An empty report clears it.
  gyro.setReport(NoiseReport{});
  QVERIFY(gyro.curve(0).isEmpty() && gyro.line(0, 0).isEmpty());
}

QTEST_MAIN(TestAllanPlot)
#include "test_allan_plot.moc"
