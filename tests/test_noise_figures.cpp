// The Allan deviation on log-spaced clusters and the noise figures read off it
// (signal/allan_curve.h, signal/noise_figures.h): the streamed estimator against the
// full one, its memory, its degrees of freedom against the scatter over seeds, and each
// figure of simulated stills within its interval over seeds, the truth being the same
// reading of the closed-form Allan variance of white noise, a random walk and a
// Gauss-Markov bias.
#include <QTest>
#include <cmath>
#include <random>

#include "heavy_test.h"
#include "imucal/model/units.h"
#include "imucal/signal/allan.h"
#include "imucal/signal/allan_curve.h"
#include "imucal/signal/noise_figures.h"
#include "imucal/signal/still_noise.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/sim/trajectory.h"

using namespace imucal;

namespace {

std::vector<double> whiteSeries(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = normal(engine);
  return x;
}

/// The closed-form Allan variance of one axis of the simulator's noise at m samples of
/// dt: white noise of density n (n^2 / tau), a random walk of k a sqrt(s) in steps of
/// k sqrt(dt) (k^2 dt (2 m^2 + 1) / (6 m)), and a stationary Gauss-Markov bias of sigma
/// s and correlation time T, (s T / tau)^2 (4 e^(-tau/T) - e^(-2 tau/T) + 2 tau/T - 3).
struct ClosedForm {
  double white = 0.0, walk = 0.0, markovSigma = 0.0, markovTime = 100.0;
  double variance(double m, double dt) const {
    const double tau = m * dt, x = tau / markovTime;
    double v = white * white / tau + walk * walk * dt * (2.0 * m * m + 1.0) / (6.0 * m);
    if (markovSigma > 0.0)
      v += std::pow(markovSigma / x, 2) * (4.0 * std::exp(-x) - std::exp(-2.0 * x) + 2.0 * x - 3.0);
    return v;
  }
};

/// A still unit along `seconds` of `spec`.
std::vector<ImuSample> simulateStill(const SensorSpec& spec, double seconds, std::uint64_t seed) {
  Trajectory still(siteOf(spec), levelAttitude(spec.site.heading));
  still.addStill(seconds);
  SimulationOptions options;
  options.seed = seed;
  options.quantization = false;
  return ImuSimulator(still, spec, ErrorTerms{}, options).remaining();
}

/// How often each figure held its truth over the runs (and was measured at all).
struct Tally {
  int runs = 0;
  int inside[3] = {0, 0, 0};
  int measured[3] = {0, 0, 0};
};

const char* kFigureNames[3] = {"white", "bias instability", "random walk"};

/// Whether estimate `e` holds truth `t` (the same reading of the closed form; `parameter`
/// the term's own size where the closed form shows no figure): inside the interval
/// where measured, at most the bound where it is an upper bound.
bool holds(const NoiseFigure& e, const NoiseFigure& t, double parameter) {
  if (e.measured()) return t.measured() && t.value >= e.lower && t.value <= e.upper;
  if (e.status == NoiseFigure::Status::UpperBound) return (t.measured() ? t.value : parameter) <= e.value;
  return false;
}

}  // namespace

class TestNoiseFigures : public QObject {
  Q_OBJECT

 private slots:
  void accumulatorMatchesTheFullEstimator();
  void memoryGrowsWithTheLogarithmOfTheSamples();
  void whiteDegreesOfFreedomMatchTheScatterOverSeeds();
  void gaussMarkovPeakIsTheKnownOne();
  void stillNoiseReadsTheSameOneSecondPoint();
  void figuresWithinTheirIntervalsOverSeeds_data();
  void figuresWithinTheirIntervalsOverSeeds();
  void shortRecordingGivesWhiteNoiseOnly();
};

void TestNoiseFigures::accumulatorMatchesTheFullEstimator() {
  const std::vector<double> x = whiteSeries(40000, 1.0, 7);
  const std::vector<long long> clusters = logSpacedClusters(19999, 10, {100, 300});
  QVERIFY(std::find(clusters.begin(), clusters.end(), 100) != clusters.end());
  AllanAccumulator accumulator(1, clusters);
  for (double v : x) accumulator.push(&v);
  int strided = 0;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const double full = std::pow(allanDeviation(x, 0.01, int(clusters[c])), 2);
    const double streamed = accumulator.variance(c, 0);
    // Exact up to kExactClusterLimit; beyond, every 2^L-th term of a nearly equal sum.
    const double tolerance = clusters[c] <= kExactClusterLimit ? 1e-10 : 0.05;
    strided += clusters[c] > kExactClusterLimit ? 1 : 0;
    QVERIFY2(std::abs(streamed / full - 1.0) < tolerance,
             qPrintable(QStringLiteral("m %1: %2 against %3").arg(clusters[c]).arg(streamed).arg(full)));
  }
  QVERIFY(strided >= 8);
}

void TestNoiseFigures::memoryGrowsWithTheLogarithmOfTheSamples() {
  // An hour at 400 Hz, six channels: the sums kept stay within what the levels need.
  AllanAccumulator accumulator(6, logSpacedClusters(1LL << 40, 10, {400, 1200}));
  const double values[6] = {0.1, -0.2, 0.3, 9.8, 0.01, 0.02};
  std::size_t afterMinute = 0;
  for (long long k = 0; k < 400LL * 3600; ++k) {
    accumulator.push(values);
    if (k == 400 * 60) afterMinute = accumulator.heldValues();
  }
  const std::size_t ring = (2 * kExactClusterLimit + 1) * 6;
  // Levels of stride 1 .. 2^10 serve clusters up to 1.4e6 samples: 11 rings at most.
  QVERIFY2(accumulator.heldValues() < 12 * ring, qPrintable(QString::number(accumulator.heldValues())));
  // From a minute to an hour (60 times the samples) it grows by six rings (about log2 60).
  QVERIFY2(accumulator.heldValues() <= afterMinute + 6 * ring,
           qPrintable(QStringLiteral("%1 after a minute, %2 after an hour").arg(afterMinute).arg(accumulator.heldValues())));
}

void TestNoiseFigures::whiteDegreesOfFreedomMatchTheScatterOverSeeds() {
  // var(AVAR estimate) / AVAR^2 = 2 / edf for a chi-square of edf degrees of freedom.
  const int seeds = 400;
  const std::size_t n = 2000;
  const std::vector<long long> clusters = {5, 50, 200};
  std::vector<double> sum(3, 0.0), sumSq(3, 0.0);
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<double> x = whiteSeries(n, 1.0, std::uint64_t(seed));
    AllanAccumulator accumulator(1, clusters);
    for (double v : x) accumulator.push(&v);
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = accumulator.variance(c, 0) * double(clusters[c]);  // truth 1
      sum[c] += v;
      sumSq[c] += v * v;
    }
  }
  for (std::size_t c = 0; c < 3; ++c) {
    const double mean = sum[c] / seeds, variance = sumSq[c] / seeds - mean * mean;
    const double measured = 2.0 * mean * mean / variance;
    const double edf = allanDegreesOfFreedom(AllanNoise::WhiteRate, double(n), double(clusters[c]));
    qInfo("m %lld: edf %.1f, from the scatter %.1f", clusters[c], edf, measured);
    // The scatter's own relative error over 400 seeds is about sqrt(2 / 400) = 7 %.
    QVERIFY2(std::abs(measured / edf - 1.0) < 0.25, qPrintable(QStringLiteral("%1 against %2").arg(measured).arg(edf)));
    QVERIFY2(std::abs(mean - 1.0) < 3.0 * std::sqrt(2.0 / edf / seeds), qPrintable(QString::number(mean)));
  }
}

void TestNoiseFigures::gaussMarkovPeakIsTheKnownOne() {
  // A first-order Gauss-Markov process peaks at 0.618 sigma at tau = 1.89 T (IEEE Std 952
  // annex C): the closed form's maximum, 0.61736 at 1.8926, found apart from the code.
  const GaussMarkov process = gaussMarkovWithPeak(0.61736, 1.8926);
  QVERIFY2(std::abs(process.sigma - 1.0) < 1e-4, qPrintable(QString::number(process.sigma)));
  QVERIFY2(std::abs(process.correlationTime - 1.0) < 1e-3, qPrintable(QString::number(process.correlationTime)));
  const ClosedForm closed{0.0, 0.0, 2.0, 50.0};
  for (double tau : {0.5, 10.0, 94.6, 500.0})
    QVERIFY(std::abs(gaussMarkovAllanVariance({2.0, 50.0}, tau) / closed.variance(tau, 1.0) - 1.0) < 1e-9);
}

void TestNoiseFigures::stillNoiseReadsTheSameOneSecondPoint() {
  // The model check's reading (still_noise.h) is the point of the curve at 1 s; the
  // white line through the decade around it agrees within its interval.
  SensorSpec spec = SensorSpec::defaults();
  const std::vector<ImuSample> samples = simulateStill(spec, 60.0, 3);
  NoiseAnalyzer analyzer;
  for (const ImuSample& s : samples) analyzer.push(s);
  const NoiseReport report = analyzer.finish();
  const StillNoise still = measureStillNoise(samples, 0, samples.size());
  double atOneSecond = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const ChannelNoise& gyro = report.channels[std::size_t(axis)];
    for (const AllanPoint& p : gyro.curve.points)
      if (p.m == 100) atOneSecond += p.adev * p.adev / 3.0;
    QVERIFY(gyro.white.measured());
    QVERIFY(still.gyroDensity >= gyro.white.lower && still.gyroDensity <= gyro.white.upper);
  }
  QVERIFY2(std::abs(std::sqrt(atOneSecond) / still.gyroDensity - 1.0) < 1e-9,
           qPrintable(QStringLiteral("%1 against %2").arg(std::sqrt(atOneSecond)).arg(still.gyroDensity)));
  QCOMPARE(report.samples, samples.size());
  QVERIFY(std::abs(report.sampleRate - 100.0) < 1e-6);
  QCOMPARE(report.gaps, 0LL);
}

void TestNoiseFigures::figuresWithinTheirIntervalsOverSeeds_data() {
  QTest::addColumn<double>("gyroWalk");     // deg/h/sqrt(h)
  QTest::addColumn<double>("accelWalk");    // ug/sqrt(s)
  QTest::addColumn<double>("gyroMarkov");   // deg/h
  QTest::addColumn<double>("accelMarkov");  // ug
  QTest::addColumn<double>("seconds");
  // Table 1's white noise (0.25 deg/sqrt(h), 100 ug/sqrt(Hz)); the random walks cross it
  // at 10 s, the Gauss-Markov biases (T = 100 s) peak at three times the white line.
  QTest::newRow("white noise") << 0.0 << 0.0 << 0.0 << 0.0 << 1800.0;
  QTest::newRow("white noise and a random walk") << 156.0 << 17.3 << 0.0 << 0.0 << 3600.0;
  QTest::newRow("white noise and a Gauss-Markov bias") << 0.0 << 0.0 << 5.0 << 50.0 << 3600.0;
}

void TestNoiseFigures::figuresWithinTheirIntervalsOverSeeds() {
  IMUCAL_HEAVY_TEST();
  QFETCH(double, gyroWalk);
  QFETCH(double, accelWalk);
  QFETCH(double, gyroMarkov);
  QFETCH(double, accelMarkov);
  QFETCH(double, seconds);
  SensorSpec spec = SensorSpec::defaults();
  spec.simulation.gyroRandomWalk = gyroWalk * units::kDegPerHour / 60.0;
  spec.simulation.accelRandomWalk = accelWalk * units::kMicroG;
  spec.gyro.biasInstability = gyroMarkov * units::kDegPerHour;
  spec.accel.biasInstability = accelMarkov * units::kMicroG;
  spec.gyro.biasCorrelationTime = spec.accel.biasCorrelationTime = 100.0;
  const ClosedForm closed[2] = {
      {spec.gyro.arw, spec.simulation.gyroRandomWalk, spec.gyro.biasInstability, 100.0},
      {spec.accel.vrw, spec.simulation.accelRandomWalk, spec.accel.biasInstability, 100.0}};
  const int seeds = 20;
  Tally tally;
  for (int seed = 1; seed <= seeds; ++seed) {
    NoiseAnalyzer analyzer;
    for (const ImuSample& s : simulateStill(spec, seconds, std::uint64_t(seed))) analyzer.push(s);
    const NoiseReport report = analyzer.finish();
    const double dt = 1.0 / report.sampleRate;
    for (std::size_t ch = 0; ch < 6; ++ch) {
      const ChannelNoise& estimate = report.channels[ch];
      const ClosedForm& form = closed[ch / 3];
      std::vector<long long> clusters;
      std::vector<double> variances;
      for (const AllanPoint& p : estimate.curve.points) {
        clusters.push_back(p.m);
        variances.push_back(form.variance(double(p.m), dt));
      }
      const ChannelNoise truth = noiseFigures(allanCurve(clusters, variances, double(report.samples), dt));
      const NoiseFigure* e[3] = {&estimate.white, &estimate.instability, &estimate.randomWalk};
      const NoiseFigure* t[3] = {&truth.white, &truth.instability, &truth.randomWalk};
      const double parameter[3] = {form.white, 0.0, form.walk};
      ++tally.runs;
      for (int k = 0; k < 3; ++k) {
        tally.inside[k] += holds(*e[k], *t[k], parameter[k]) ? 1 : 0;
        tally.measured[k] += e[k]->measured() ? 1 : 0;
        if (!holds(*e[k], *t[k], parameter[k]))
          qInfo("seed %d channel %zu %s: %s %.4g [%.4g, %.4g], truth %.4g%s", seed, ch, kFigureNames[k],
                e[k]->measured() ? "measured" : "bound", e[k]->value, e[k]->lower, e[k]->upper, t[k]->value,
                t[k]->measured() ? "" : " (a bound)");
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    qInfo("%s: held on %d of %d channel-seeds, measured on %d", kFigureNames[k], tally.inside[k], tally.runs,
          tally.measured[k]);
    QVERIFY2(tally.inside[k] >= 0.9 * tally.runs, kFigureNames[k]);
  }
  // Each term is measured where the process has it, and not where it has not.
  QCOMPARE(tally.measured[0], tally.runs);
  const bool markov = gyroMarkov > 0.0, walk = gyroWalk > 0.0;
  QVERIFY2(markov || walk ? tally.measured[1] >= 0.9 * tally.runs : tally.measured[1] <= 0.1 * tally.runs,
           qPrintable(QString::number(tally.measured[1])));
  QVERIFY2(walk ? tally.measured[2] >= 0.9 * tally.runs : tally.measured[2] <= 0.1 * tally.runs,
           qPrintable(QString::number(tally.measured[2])));
}

void TestNoiseFigures::shortRecordingGivesWhiteNoiseOnly() {
  // A 10 s still, as the first still period of a session: the white line only, the
  // other two bounds above their (absent) truth.
  const std::vector<ImuSample> samples = simulateStill(SensorSpec::defaults(), 10.0, 5);
  NoiseAnalyzer analyzer;
  for (const ImuSample& s : samples) analyzer.push(s);
  const NoiseReport report = analyzer.finish();
  for (const ChannelNoise& c : report.channels) {
    QVERIFY(c.white.measured());
    QVERIFY(!c.instability.measured());
    QVERIFY(!c.randomWalk.measured());
    QVERIFY(c.curve.points.back().tau <= 5.0);
  }
  const double arw = SensorSpec::defaults().gyro.arw;
  for (int axis = 0; axis < 3; ++axis) {
    const NoiseFigure& white = report.channels[std::size_t(axis)].white;
    QVERIFY2(arw >= white.lower && arw <= white.upper,
             qPrintable(QStringLiteral("%1 [%2, %3]").arg(white.value).arg(white.lower).arg(white.upper)));
  }
  // Three samples are too few for a curve.
  NoiseAnalyzer tiny;
  for (std::size_t k = 0; k < 2; ++k) tiny.push(samples[k]);
  QVERIFY(!tiny.finish().channels[0].white.measured());
}

QTEST_GUILESS_MAIN(TestNoiseFigures)
#include "test_noise_figures.moc"
