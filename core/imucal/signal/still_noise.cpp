#include "imucal/signal/still_noise.h"

#include <cmath>

#include "imucal/model/chi_square.h"
#include "imucal/signal/allan.h"
#include "imucal/signal/allan_curve.h"

namespace imucal {

namespace {

/// RMS over the axes of the Allan deviation at m samples of one sensor's samples [first, end).
double allanOverAxes(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end, double dt, int m,
                     bool gyro) {
  double sum = 0.0;
  std::vector<double> x;
  x.reserve(end - first);
  for (int axis = 0; axis < 3; ++axis) {
    x.clear();
    for (std::size_t k = first; k < end; ++k) x.push_back(gyro ? samples[k].gyro(axis) : samples[k].accel(axis));
    sum += std::pow(allanDeviation(x, dt, m), 2);
  }
  return std::sqrt(sum / 3.0);
}

}  // namespace

bool StillNoise::differs(double density, double spec) const {
  if (!measured || !(spec > 0.0)) return false;
  const double ratio = density * density / (spec * spec);
  return ratio < chiSquareQuantile(degreesOfFreedom, -kNormal995) / degreesOfFreedom ||
         ratio > chiSquareQuantile(degreesOfFreedom, kNormal995) / degreesOfFreedom;
}

StillNoise measureStillNoise(const std::vector<ImuSample>& samples, std::size_t first, std::size_t end) {
  StillNoise noise;
  if (end <= first + 2 || samples[end - 1].t - samples[first].t < 2.0) return noise;
  const double dt = (samples[end - 1].t - samples[first].t) / static_cast<double>(end - 1 - first);
  const int m = static_cast<int>(std::lround(1.0 / dt));
  noise.gyroDensity = allanOverAxes(samples, first, end, dt, m, true);
  noise.accelDensity = allanOverAxes(samples, first, end, dt, m, false);
  if (!std::isfinite(noise.gyroDensity) || !std::isfinite(noise.accelDensity)) return noise;
  noise.degreesOfFreedom = 3.0 * allanDegreesOfFreedom(AllanNoise::WhiteRate, double(end - first), double(m));
  noise.measured = noise.degreesOfFreedom > 1.0;
  return noise;
}

}  // namespace imucal
