#include "imucal/signal/noise_figures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "imucal/model/chi_square.h"

namespace imucal {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kNone = std::size_t(-1);
/// The decade of tau around 1 s where the white line is fitted.
const double kWhiteFrom = 1.0 / std::sqrt(10.0), kWhiteTo = std::sqrt(10.0);
/// The flat minimum's fit reaches this factor either side of it.
const double kFloorHalfWidth = std::sqrt(2.0);
/// The least flicker degrees of freedom of a cluster the floor may be at: its 95 %
/// interval within about -20 % and +30 %, so that the lowest of the noisy clusters at the
/// end of a curve is not taken for a floor.
constexpr double kFloorMinEdf = 30.0;
/// The random walk is fitted from this many times the floor's tau.
constexpr double kWalkStart = 3.0;
/// Where the white and random-walk lines are read (s).
constexpr double kWhiteTau = 1.0, kWalkTau = 3.0;

/// The noise the local slope of the curve at point i shows.
AllanNoise localNoise(const std::vector<double>& logTau, const std::vector<double>& logAdev, std::size_t i) {
  const std::size_t n = logTau.size();
  if (n < 2) return AllanNoise::WhiteRate;
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < n ? i + 1 : n - 1;
  const double slope = (logAdev[b] - logAdev[a]) / (logTau[b] - logTau[a]);
  if (slope < -0.25) return AllanNoise::WhiteRate;
  if (slope > 0.25) return AllanNoise::RandomWalkRate;
  return AllanNoise::FlickerRate;
}

/// The line of `slope` through the points [first, last] of `curve`, weighed by their
/// degrees of freedom for `noise`: its log value at tau = 1 s.
double fixedSlopeFit(const AllanCurve& curve, std::size_t first, std::size_t last, double slope, AllanNoise noise) {
  double sum = 0.0, weights = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    const AllanPoint& p = curve.points[i];
    const double w = std::max(allanDegreesOfFreedom(noise, curve.samples, double(p.m)), 1e-6);
    sum += w * (std::log(p.adev) - slope * std::log(p.tau));
    weights += w;
  }
  return sum / weights;
}

/// The line of `slope` fitted over the points [first, last] as a figure: `scale` times
/// its value at `readTau`, with the 95 % interval of `edf` degrees of freedom. Measured,
/// or where `measured` is false the interval's upper end as an upper bound.
NoiseFigure lineFigure(const AllanCurve& curve, std::size_t first, std::size_t last, double slope, AllanNoise noise,
                       double readTau, double scale, double edf, bool measured) {
  NoiseFigure f;
  const double value = std::exp(fixedSlopeFit(curve, first, last, slope, noise) + slope * std::log(readTau)) * scale;
  const AllanInterval interval = allanInterval(value, edf, kNormal975);
  f.status = measured ? NoiseFigure::Status::Measured : NoiseFigure::Status::UpperBound;
  f.value = measured ? value : interval.upper;
  f.lower = measured ? interval.lower : 0.0;
  f.upper = interval.upper;
  f.tauFrom = curve.points[first].tau;
  f.tauTo = curve.points[last].tau;
  return f;
}

/// The index of the point nearest `tau` (in log) among [first, last].
std::size_t nearest(const AllanCurve& curve, std::size_t first, std::size_t last, double tau) {
  std::size_t best = first;
  for (std::size_t i = first; i <= last; ++i)
    if (std::abs(std::log(curve.points[i].tau / tau)) < std::abs(std::log(curve.points[best].tau / tau))) best = i;
  return best;
}

/// The points with tau in [from, to]: [first, last], false where there is none.
bool pointsWithin(const AllanCurve& curve, double from, double to, std::size_t& first, std::size_t& last) {
  bool any = false;
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    if (curve.points[i].tau < from * (1.0 - 1e-9) || curve.points[i].tau > to * (1.0 + 1e-9)) continue;
    if (!any) first = i;
    last = i;
    any = true;
  }
  return any;
}

NoiseFigure whiteFigure(const AllanCurve& curve) {
  std::size_t first = 0, last = 0;
  if (!pointsWithin(curve, kWhiteFrom * kWhiteTau, kWhiteTo * kWhiteTau, first, last)) {
    // A recording too short for 0.32 s: the line through what there is, if it is short of 1 s.
    if (curve.points.empty() || curve.points.front().tau > kWhiteTo) return {};
    first = 0;
    last = curve.points.size() - 1;
  }
  const std::size_t centre = nearest(curve, first, last, kWhiteTau);
  return lineFigure(curve, first, last, -0.5, AllanNoise::WhiteRate, kWhiteTau, 1.0,
                    allanDegreesOfFreedom(AllanNoise::WhiteRate, curve.samples, double(curve.points[centre].m)), true);
}

/// The slope-0 line over the points within kFloorHalfWidth of point i: its log value.
double floorFit(const AllanCurve& curve, std::size_t i) {
  std::size_t first = i, last = i;
  pointsWithin(curve, curve.points[i].tau / kFloorHalfWidth, curve.points[i].tau * kFloorHalfWidth, first, last);
  return fixedSlopeFit(curve, first, last, 0.0, AllanNoise::FlickerRate);
}

}  // namespace

AllanCurve allanCurve(const std::vector<long long>& clusters, const std::vector<double>& variances, double samples,
                      double sampleInterval) {
  AllanCurve curve;
  curve.samples = samples;
  std::vector<double> logTau, logAdev;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (!(variances[c] > 0.0) || !std::isfinite(variances[c])) continue;
    AllanPoint p;
    p.m = clusters[c];
    p.tau = double(p.m) * sampleInterval;
    p.adev = std::sqrt(variances[c]);
    curve.points.push_back(p);
    logTau.push_back(std::log(p.tau));
    logAdev.push_back(std::log(p.adev));
  }
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    AllanPoint& p = curve.points[i];
    const AllanInterval interval =
        allanInterval(p.adev, allanDegreesOfFreedom(localNoise(logTau, logAdev, i), samples, double(p.m)), kNormal975);
    p.lower = interval.lower;
    p.upper = interval.upper;
  }
  return curve;
}

ChannelNoise noiseFigures(const AllanCurve& curve) {
  ChannelNoise noise;
  noise.curve = curve;
  const std::vector<AllanPoint>& p = curve.points;
  if (p.size() < 2) return noise;
  noise.white = whiteFigure(curve);

  // The floor: the lowest of the slope-0 fits around the points precise enough to hold one.
  std::size_t floor = kNone;
  double floorLog = kInfinity;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (allanDegreesOfFreedom(AllanNoise::FlickerRate, curve.samples, double(p[i].m)) < kFloorMinEdf) continue;
    const double value = floorFit(curve, i);
    if (value < floorLog) floorLog = value, floor = i;
  }
  if (floor == kNone) return noise;
  std::size_t first = floor, last = floor;
  pointsWithin(curve, p[floor].tau / kFloorHalfWidth, p[floor].tau * kFloorHalfWidth, first, last);
  const double floorEdf = allanDegreesOfFreedom(AllanNoise::FlickerRate, curve.samples, double(p[floor].m));
  const AllanInterval floorInterval = allanInterval(std::exp(floorLog), floorEdf, kNormal975);
  // A floor of its own where the curve there lies above the white line beyond both intervals.
  const bool flat = noise.white.measured() && floorInterval.lower > noise.white.upper / std::sqrt(p[floor].tau);
  noise.instability = lineFigure(curve, first, last, 0.0, AllanNoise::FlickerRate, 1.0, 1.0 / kFlickerFloor, floorEdf, flat);
  if (flat) noise.floorTau = p[floor].tau;

  // The random walk beyond the floor, where the curve rises above it beyond both intervals.
  if (!pointsWithin(curve, kWalkStart * p[floor].tau, kInfinity, first, last) || last == first)
    pointsWithin(curve, p.back().tau / kWhiteTo, kInfinity, first, last);
  bool rises = false;
  for (std::size_t i = first; i <= last; ++i) rises = rises || p[i].lower > floorInterval.upper;
  const std::size_t middle = nearest(curve, first, last, std::sqrt(p[first].tau * p[last].tau));
  noise.randomWalk = lineFigure(curve, first, last, 0.5, AllanNoise::RandomWalkRate, kWalkTau, 1.0,
                                allanDegreesOfFreedom(AllanNoise::RandomWalkRate, curve.samples, double(p[middle].m)),
                                rises);
  return noise;
}

namespace {

/// (4 e^-x - e^-2x + 2x - 3) / x^2: a Gauss-Markov process's Allan variance over its
/// variance at tau = x T.
double gaussMarkovShape(double x) {
  if (x < 1e-4) return 2.0 * x / 3.0;  // the series' first term: the bracket is 2x^3/3 - x^4/2 ...
  return (4.0 * std::exp(-x) - std::exp(-2.0 * x) + 2.0 * x - 3.0) / (x * x);
}

/// The shape's maximum and where it is (golden-section search; it has one peak).
struct Peak {
  double x = 0.0, value = 0.0;
};
const Peak& gaussMarkovPeak() {
  static const Peak peak = [] {
    double a = 0.5, b = 5.0;
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 200; ++k) {
      const double c = b - r * (b - a), d = a + r * (b - a);
      if (gaussMarkovShape(c) > gaussMarkovShape(d))
        b = d;
      else
        a = c;
    }
    return Peak{(a + b) / 2.0, gaussMarkovShape((a + b) / 2.0)};
  }();
  return peak;
}

}  // namespace

GaussMarkov gaussMarkovWithPeak(double floorAdev, double floorTau) {
  const Peak& peak = gaussMarkovPeak();
  return {floorAdev / std::sqrt(peak.value), floorTau / peak.x};
}

double gaussMarkovAllanVariance(const GaussMarkov& process, double tau) {
  return process.sigma * process.sigma * gaussMarkovShape(tau / process.correlationTime);
}

double gaussMarkovPeakAdev(const GaussMarkov& process) {
  return process.sigma * std::sqrt(gaussMarkovPeak().value);
}

double NoiseReport::whiteRms(int sensor) const {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const NoiseFigure& f = channels[std::size_t(3 * sensor + axis)].white;
    if (!f.measured()) return 0.0;
    sum += f.value * f.value;
  }
  return std::sqrt(sum / 3.0);
}

void NoiseAnalyzer::push(const ImuSample& sample) {
  if (count_ == 0) firstTime_ = sample.t;
  else if (accumulator_ && sample.t - lastTime_ > 1.5 * step_)
    ++gaps_;
  lastTime_ = sample.t;
  ++count_;
  if (!accumulator_) {
    first_.push_back(sample);
    if (first_.size() >= kRateSamples) start();
    return;
  }
  const double values[6] = {sample.gyro.x(), sample.gyro.y(), sample.gyro.z(),
                            sample.accel.x(), sample.accel.y(), sample.accel.z()};
  accumulator_->push(values);
}

void NoiseAnalyzer::start() {
  std::vector<double> steps;
  for (std::size_t k = 1; k < first_.size(); ++k) steps.push_back(first_[k].t - first_[k - 1].t);
  std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
  step_ = steps[steps.size() / 2];
  for (double s : steps)
    if (s > 1.5 * step_) ++gaps_;
  const double rate = 1.0 / step_;
  accumulator_.emplace(6, logSpacedClusters(1LL << 40, kClustersPerDecade,
                                            {std::llround(kWhiteTau * rate), std::llround(kWalkTau * rate)}));
  std::vector<ImuSample> samples;
  samples.swap(first_);
  for (const ImuSample& s : samples) {
    const double values[6] = {s.gyro.x(), s.gyro.y(), s.gyro.z(), s.accel.x(), s.accel.y(), s.accel.z()};
    accumulator_->push(values);
  }
}

NoiseReport NoiseAnalyzer::finish() {
  NoiseReport report;
  report.samples = count_;
  if (count_ < 3) return report;
  if (!accumulator_) start();
  report.duration = lastTime_ - firstTime_;
  const double dt = report.duration / double(count_ - 1);
  report.sampleRate = 1.0 / dt;
  report.gaps = gaps_;
  const std::vector<long long>& clusters = accumulator_->clusters();
  for (int ch = 0; ch < 6; ++ch) {
    std::vector<double> variances(clusters.size());
    for (std::size_t c = 0; c < clusters.size(); ++c) variances[c] = accumulator_->variance(c, ch);
    report.channels[std::size_t(ch)] = noiseFigures(allanCurve(clusters, variances, double(count_), dt));
  }
  return report;
}

NoiseReport noiseOfSamples(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end) {
  NoiseAnalyzer analyzer;
  for (std::size_t k = first; k < end; ++k) analyzer.push(samples[k]);
  return analyzer.finish();
}

}  // namespace imucal
