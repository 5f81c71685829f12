#pragma once
// The overlapping Allan deviation of a still recording on log-spaced clusters, with its
// confidence bounds (IEEE Std 952; NIST SP 1065 for the estimator and its equivalent
// degrees of freedom), computed as the samples stream past in bounded memory.
//
// The estimator at cluster size m (tau = m dt) of samples x_k, from the running sums
// S_j = x_0 + ... + x_{j-1}:
//     AVAR(tau) = sum_k (S_{k+2m} - 2 S_{k+m} + S_k)^2 / (2 m^2 (count of k)).
// A cluster of at most kExactClusterLimit samples uses every k (the fully overlapping
// estimator, as allanDeviation() of allan.h). A larger one uses every 2^L-th k, with
// m a multiple of 2^L and m / 2^L <= kExactClusterLimit: the sums are kept at that
// stride, so each level holds 2 kExactClusterLimit + 1 of them however long the
// recording, and a level begins only when the recording reaches kExactClusterLimit of
// its strides (its sums so far are every other one of the level below). A term left out overlaps the terms kept beside it but for a fraction
// 2^L / m < 2 / kExactClusterLimit of its clusters, so the estimate and its degrees of
// freedom are those of the fully overlapping one to about that fraction.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace imucal {

/// Clusters of up to this many samples use every overlapping term.
inline constexpr long long kExactClusterLimit = 2048;

/// The noise whose degrees of freedom a cluster's interval takes (NIST SP 1065, table
/// 5, overlapping Allan variance): white noise on the rate (slope -1/2 of the
/// deviation), flicker (0) and random walk of the rate (+1/2).
enum class AllanNoise { WhiteRate, FlickerRate, RandomWalkRate };

/// Equivalent degrees of freedom of the overlapping Allan variance of `n` samples at
/// `m` samples a cluster, for the noise `type`.
double allanDegreesOfFreedom(AllanNoise type, double n, double m);

/// The two-sided interval of a deviation `adev` with `edf` degrees of freedom at
/// standard normal quantile `z` (kNormal975: 95 %): [lower, upper] with
/// adev^2 edf / chi^2 quantiles.
struct AllanInterval {
  double lower = 0.0;
  double upper = 0.0;
};
AllanInterval allanInterval(double adev, double edf, double z);

/// Cluster sizes `perDecade` to a decade from 1 up to `maxSize`, log-spaced, each a
/// multiple of the stride its size calls for (above); `include` (e.g. the sizes of
/// 1 s and 3 s) are added as they are when they are at most kExactClusterLimit.
std::vector<long long> logSpacedClusters(long long maxSize, int perDecade, const std::vector<long long>& include);

/// The Allan variance of several channels at once, fed a sample at a time.
class AllanAccumulator {
 public:
  /// `clusters`: sizes in samples, as logSpacedClusters() makes them (each a multiple
  /// of its stride), ascending.
  AllanAccumulator(int channels, std::vector<long long> clusters);

  /// One sample of every channel (`values` holds `channels` numbers).
  void push(const double* values);

  int channels() const { return channels_; }
  long long count() const { return count_; }
  const std::vector<long long>& clusters() const { return clusters_; }
  /// Whether cluster `c` has at least one term (2 m + 1 samples were pushed).
  bool hasTerms(std::size_t c) const;
  /// The Allan variance of `channel` at cluster `c` in the samples' units squared
  /// (tau does not enter: the running sums are of samples); NaN without terms.
  double variance(std::size_t c, int channel) const;
  /// The numbers it holds: the running sums of every level begun, and the sums of
  /// squares. It grows with the logarithm of the samples, not with their count.
  std::size_t heldValues() const;

 private:
  /// The running sums at one stride 2^level, newest last, in a ring.
  struct Level {
    long long stride = 1;
    std::vector<double> ring;      ///< (2 kExactClusterLimit + 1) * channels sums
    long long stored = 0;          ///< sums stored so far at this stride
    std::vector<std::size_t> members;  ///< the clusters this level serves
  };

  const double* sumAt(const Level& level, long long index) const;

  int channels_;
  std::vector<long long> clusters_;
  std::vector<Level> levels_;
  std::vector<double> sum_;      ///< S_count per channel, less offset_ each sample
  std::vector<double> offset_;   ///< the first sample per channel (precision)
  long long count_ = 0;
  std::vector<double> squares_;  ///< per cluster and channel
  std::vector<long long> terms_; ///< per cluster
};

}  // namespace imucal
