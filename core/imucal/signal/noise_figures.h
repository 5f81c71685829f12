#pragma once
// The noise figures of a still recording, read off its Allan deviation by the slope
// method of IEEE Std 952 (annex C), each with a 95 % interval from the equivalent
// degrees of freedom of its clusters (allan_curve.h):
//
//  * white noise N (ARW of a gyro, VRW of an accelerometer): the line of slope -1/2
//    fitted to the clusters of the decade around 1 s (1/sqrt(10) to sqrt(10) s), in
//    log-log with each cluster weighed by its degrees of freedom, read at 1 s; the
//    interval that of the cluster at 1 s (white-noise degrees of freedom). At 1 s it is
//    the reading of the model check and of filter.noise (still_noise.h).
//  * bias instability B: the flat minimum, sigma_floor = 0.664 B (sqrt(2 ln 2 / pi),
//    flicker noise): the lowest of the slope-0 lines fitted to the clusters within a
//    factor sqrt(2) of each cluster precise enough (flicker degrees of freedom of at
//    least 30, so not the noisy end of the curve), its interval that of its centre. It
//    is the unit's own floor where it lies above the white line beyond both intervals.
//  * rate random walk K: the line of slope +1/2 fitted to the clusters from three times
//    the floor's tau to the end (the last half decade where that is short), read at 3 s;
//    the unit's own where a cluster there lies above the floor beyond both intervals
//    (random-walk degrees of freedom, the interval that of the middle cluster).
//
// Where the curve does not show a term (a floor on the white line, no rise after it)
// the figure is an upper bound, the upper end of its line's interval: the Allan
// variance of a term is at most the curve's, whatever else adds to it.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/signal/allan_curve.h"

namespace imucal {

/// sqrt(2 ln 2 / pi): the Allan deviation of flicker noise over its bias instability.
inline constexpr double kFlickerFloor = 0.6642824702679332;

struct AllanPoint {
  long long m = 0;     ///< samples a cluster
  double tau = 0.0;    ///< s
  double adev = 0.0;   ///< the Allan deviation (the samples' unit)
  double lower = 0.0;  ///< its 95 % interval, with the degrees of freedom of the noise the
  double upper = 0.0;  ///< local slope shows (white below -1/4, random walk above +1/4)
};

struct AllanCurve {
  double samples = 0.0;  ///< samples in the recording
  std::vector<AllanPoint> points;
};

struct NoiseFigure {
  enum class Status { Measured, UpperBound, NotAvailable };
  Status status = Status::NotAvailable;
  double value = 0.0;  ///< the figure; for an upper bound, the bound
  double lower = 0.0;  ///< 95 % interval where measured
  double upper = 0.0;
  double tauFrom = 0.0, tauTo = 0.0;  ///< the clusters fitted (s)
  bool measured() const { return status == Status::Measured; }
};

struct ChannelNoise {
  AllanCurve curve;
  NoiseFigure white;        ///< N, the samples' unit times sqrt(s): rad/s/sqrt(Hz), m/s^2/sqrt(Hz)
  NoiseFigure instability;  ///< B, the samples' unit
  NoiseFigure randomWalk;   ///< K, the samples' unit per sqrt(s)
  double floorTau = 0.0;    ///< where the flat minimum is (s); 0 where the curve has none
};

/// The three figures of a curve (an estimate, or a closed form at the same clusters).
ChannelNoise noiseFigures(const AllanCurve& curve);

/// The point of a curve at cluster `m` from its Allan variance, with its interval.
AllanCurve allanCurve(const std::vector<long long>& clusters, const std::vector<double>& variances, double samples,
                      double sampleInterval);

/// A first-order Gauss-Markov bias (the spec's bias_instability and bias_correlation_s)
/// whose Allan deviation peaks at `floorAdev` at `floorTau`: the peak of
/// sigma^2 (T / tau)^2 (4 e^(-tau/T) - e^(-2 tau/T) + 2 tau / T - 3) is (0.6174 sigma)^2
/// at tau = 1.893 T.
struct GaussMarkov {
  double sigma = 0.0;
  double correlationTime = 0.0;
};
GaussMarkov gaussMarkovWithPeak(double floorAdev, double floorTau);
/// The Allan variance of that process at tau.
double gaussMarkovAllanVariance(const GaussMarkov& process, double tau);
/// The Allan deviation at that process's peak, 0.6174 sigma (the floor it shows).
double gaussMarkovPeakAdev(const GaussMarkov& process);

/// The noise of a still recording: gyro x, y, z, then accelerometer x, y, z (SI).
struct NoiseReport {
  std::size_t samples = 0;
  double duration = 0.0;    ///< s
  double sampleRate = 0.0;  ///< Hz, from the first and last time
  long long gaps = 0;       ///< steps longer than 1.5 sample intervals (uneven sampling)
  std::array<ChannelNoise, 6> channels;

  /// The white density of a sensor (0 gyro, 1 accelerometer), RMS over its axes as
  /// still_noise.h combines them; 0 where an axis has none.
  double whiteRms(int sensor) const;
};

/// The Allan deviation of every channel of a still recording, fed a sample at a time in
/// bounded memory: the first kRateSamples samples tell the rate (their median step) and
/// so the clusters at 1 s and 3 s; then every sample is added to the sums and dropped.
class NoiseAnalyzer {
 public:
  static constexpr std::size_t kRateSamples = 256;
  /// Clusters per decade of tau.
  static constexpr int kClustersPerDecade = 10;

  void push(const ImuSample& sample);
  /// The curves and figures of the samples pushed; NotAvailable figures for fewer than 3.
  NoiseReport finish();

 private:
  void start();

  std::vector<ImuSample> first_;  ///< until the rate is known
  std::optional<AllanAccumulator> accumulator_;  ///< once the rate is known
  double step_ = 0.0;             ///< the median step of the first samples (s)
  double firstTime_ = 0.0, lastTime_ = 0.0;
  std::size_t count_ = 0;
  long long gaps_ = 0;
};

/// The noise of samples [first, end) of a series (a NoiseAnalyzer fed them).
NoiseReport noiseOfSamples(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end);

}  // namespace imucal
