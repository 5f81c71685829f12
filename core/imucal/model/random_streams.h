#pragma once
// Every random stream of the simulator has its own engine, seeded explicitly from the
// user's seed and the stream's identity, so that changing one stream (say, turning
// quantization on) never changes the numbers another stream draws.

#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace imucal {

enum class RandomStream : std::uint64_t {
  HandMotion = 1,
  GyroNoise = 2,
  AccelNoise = 3,
  GyroBiasDrift = 4,
  AccelBiasDrift = 5,
  TrueErrors = 6,
  HoldMotion = 7,   ///< the hand's rotation while it holds the unit
  TurnClosure = 8,  ///< the gyro's error beyond its noise in a hand's motion
  WarmUp = 9,       ///< the gyro bias's change while the unit warms up
  BadMoments = 10,  ///< the directions of a hand's bad moments (trajectory.h)
  GyroBiasWalk = 11,   ///< the random walk of the gyro bias
  AccelBiasWalk = 12,  ///< of the accelerometer bias
};

/// An engine for stream `id` of `seed` (SplitMix64 of the pair: nearby seeds give
/// unrelated streams).
inline std::mt19937_64 randomStream(std::uint64_t seed, RandomStream id) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(id);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return std::mt19937_64(z ^ (z >> 31));
}

/// A stream of standard normal draws with its own engine and its own distribution
/// state (a shared std::normal_distribution caches a value and would mix streams).
class NormalStream {
 public:
  NormalStream(std::uint64_t seed, RandomStream id) : engine_(randomStream(seed, id)) {}
  double draw() { return normal_(engine_); }
  /// Three independent draws times sigma.
  Eigen::Vector3d draw3(double sigma) {
    const double x = draw(), y = draw(), z = draw();
    return sigma * Eigen::Vector3d(x, y, z);
  }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace imucal
