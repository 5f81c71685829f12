#include "imucal/signal/allan_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "imucal/model/chi_square.h"

namespace imucal {

namespace {

/// The stride a cluster of `m` samples is computed at: 1 up to kExactClusterLimit, else
/// the smallest power of two that brings m / stride within it.
long long strideFor(long long m) {
  long long stride = 1;
  while (m > kExactClusterLimit * stride) stride *= 2;
  return stride;
}

constexpr long long kRing = 2 * kExactClusterLimit + 1;

}  // namespace

double allanDegreesOfFreedom(AllanNoise type, double n, double m) {
  switch (type) {
    case AllanNoise::WhiteRate:
      return (3.0 * (n - 1.0) / (2.0 * m) - 2.0 * (n - 2.0) / n) * 4.0 * m * m / (4.0 * m * m + 5.0);
    case AllanNoise::FlickerRate:
      return m < 1.5 ? 2.0 * (n - 2.0) / (2.3 * n - 4.9) : 5.0 * n * n / (4.0 * m * (n + 3.0 * m));
    case AllanNoise::RandomWalkRate:
      return (n - 2.0) / m * ((n - 1.0) * (n - 1.0) - 3.0 * m * (n - 1.0) + 4.0 * m * m) / ((n - 3.0) * (n - 3.0));
  }
  return 0.0;
}

AllanInterval allanInterval(double adev, double edf, double z) {
  if (!(edf > 0.0) || !std::isfinite(adev)) return {0.0, std::numeric_limits<double>::infinity()};
  const double high = chiSquareQuantile(edf, z), low = chiSquareQuantile(edf, -z);
  AllanInterval interval;
  interval.lower = adev * std::sqrt(edf / high);
  // Wilson-Hilferty's lower quantile reaches 0 at a few degrees of freedom: no upper bound then.
  interval.upper = low > 0.0 ? adev * std::sqrt(edf / low) : std::numeric_limits<double>::infinity();
  return interval;
}

std::vector<long long> logSpacedClusters(long long maxSize, int perDecade, const std::vector<long long>& include) {
  std::vector<long long> sizes;
  for (int k = 0;; ++k) {
    const double size = std::round(std::pow(10.0, double(k) / perDecade));
    if (size > double(maxSize)) break;
    const long long m = static_cast<long long>(size);
    const long long stride = strideFor(m);
    sizes.push_back(std::max(stride, (m + stride / 2) / stride * stride));
  }
  for (long long m : include)
    if (m >= 1 && m <= maxSize) {
      const long long stride = strideFor(m);
      sizes.push_back(std::max(stride, (m + stride / 2) / stride * stride));
    }
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  while (!sizes.empty() && sizes.back() > maxSize) sizes.pop_back();
  return sizes;
}

AllanAccumulator::AllanAccumulator(int channels, std::vector<long long> clusters)
    : channels_(channels),
      clusters_(std::move(clusters)),
      sum_(static_cast<std::size_t>(channels), 0.0),
      offset_(static_cast<std::size_t>(channels), 0.0),
      squares_(clusters_.size() * static_cast<std::size_t>(channels), 0.0),
      terms_(clusters_.size(), 0) {
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const long long m = clusters_[c];
    const long long stride = strideFor(m);
    if (m % stride != 0 || (c > 0 && m <= clusters_[c - 1]))
      throw std::invalid_argument("Allan clusters must ascend, each a multiple of its stride");
    while (levels_.empty() || levels_.back().stride < stride) {
      Level level;
      level.stride = levels_.empty() ? 1 : levels_.back().stride * 2;
      levels_.push_back(std::move(level));
    }
    levels_.back().members.push_back(c);
  }
}

const double* AllanAccumulator::sumAt(const Level& level, long long index) const {
  return level.ring.data() + static_cast<std::size_t>(index % kRing) * static_cast<std::size_t>(channels_);
}

void AllanAccumulator::push(const double* values) {
  const auto channels = static_cast<std::size_t>(channels_);
  if (count_ == 0)
    for (std::size_t ch = 0; ch < channels; ++ch) offset_[ch] = values[ch];
  for (std::size_t ch = 0; ch < channels; ++ch) sum_[ch] += values[ch] - offset_[ch];
  ++count_;
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    if (count_ % level.stride != 0) break;  // strides double: none further divides either
    long long index = 0;
    if (!level.ring.empty()) {
      index = level.stored++;
      std::copy(sum_.begin(), sum_.end(), level.ring.begin() + static_cast<std::ptrdiff_t>((index % kRing) * channels_));
    } else if (l == 0) {
      level.ring.assign(static_cast<std::size_t>(kRing) * channels, 0.0);  // S_0 = 0 at index 0
      std::copy(sum_.begin(), sum_.end(), level.ring.begin() + static_cast<std::ptrdiff_t>(channels_));
      index = 1;
      level.stored = 2;
    } else if (count_ == kExactClusterLimit * level.stride) {
      // Begun when its first cluster is half way to a term: every other sum of the level
      // below, whose ring still reaches back to S_0, is this level's so far.
      const Level& below = levels_[l - 1];
      level.ring.assign(static_cast<std::size_t>(kRing) * channels, 0.0);
      for (long long i = 0; i <= kExactClusterLimit; ++i)
        std::copy(sumAt(below, 2 * i), sumAt(below, 2 * i) + channels_,
                  level.ring.begin() + static_cast<std::ptrdiff_t>(i * channels_));
      index = kExactClusterLimit;
      level.stored = kExactClusterLimit + 1;
    } else {
      break;  // not needed yet, nor any level above it
    }
    const double* now = sumAt(level, index);
    for (std::size_t c : level.members) {
      const long long m = clusters_[c] / level.stride;
      if (index < 2 * m) break;  // members ascend: no larger one has a term yet
      const double* middle = sumAt(level, index - m);
      const double* first = sumAt(level, index - 2 * m);
      double* squares = &squares_[c * channels];
      for (std::size_t ch = 0; ch < channels; ++ch) {
        const double d = now[ch] - 2.0 * middle[ch] + first[ch];
        squares[ch] += d * d;
      }
      ++terms_[c];
    }
  }
}

bool AllanAccumulator::hasTerms(std::size_t c) const { return terms_[c] > 0; }

double AllanAccumulator::variance(std::size_t c, int channel) const {
  if (terms_[c] == 0) return std::numeric_limits<double>::quiet_NaN();
  const double m = static_cast<double>(clusters_[c]);
  return squares_[c * static_cast<std::size_t>(channels_) + static_cast<std::size_t>(channel)] /
         (2.0 * m * m * static_cast<double>(terms_[c]));
}

std::size_t AllanAccumulator::heldValues() const {
  std::size_t values = sum_.size() + offset_.size() + squares_.size();
  for (const Level& level : levels_) values += level.ring.size();
  return values;
}

}  // namespace imucal
