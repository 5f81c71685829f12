// Replay of 5 minutes at 400 Hz (paper Table 3 hand calibration) through the filter:
// the structured block-form filter against the same filter with plain dense 30x30
// matrices. Prints one JSON object per line with the times, the ratio and the
// real-time factor.
#include <chrono>
#include <cstdio>

#include "imucal/calibration_filter.h"
#include "imucal/imu_simulator.h"
#include "imucal/io/sensor_spec_json.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

namespace {

double replay(const std::vector<ImuSample>& samples, const SensorSpec& spec, CalibrationFilter::Covariance mode,
              CalibrationRun& run) {
  const auto t0 = Clock::now();
  run = calibrateLog(samples, spec, mode);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main() {
  // Paper Table 3 (400 Hz, 30 deg/s, 90 s still, hand motion), with 5 s dwells.
  SensorSpec spec = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/mems-paper-table3.json");
  spec.plan.dwell = 5.0;
  // 15 turns of 3 s with 5 s dwells between the still periods: 300 s in all.
  const RotationSequence path = rotationsPath("+x,+y,-z,-x,+z,-y,+y,+x,-y,+z,-x,-z,+x,+y,+z", spec);
  const Trajectory trajectory = buildTrajectory(path, spec, 1);
  SimulationOptions options;
  const std::vector<ImuSample> samples = ImuSimulator(trajectory, spec, drawTrueErrors(spec, 1), options).remaining();
  const double logSeconds = samples.back().t - samples.front().t;

  CalibrationRun structured, dense;
  double best = 1e9, bestDense = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat) {  // best of three: the machine is shared
    best = std::min(best, replay(samples, spec, CalibrationFilter::Covariance::Structured, structured));
    bestDense = std::min(bestDense, replay(samples, spec, CalibrationFilter::Covariance::DenseReference, dense));
  }
  const double sigmaDifference =
      (structured.final.sigma.cwiseQuotient(dense.final.sigma) - TermVector::Ones()).cwiseAbs().maxCoeff();
  std::printf("{\"benchmark\": \"filter_replay_structured\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"real_time_factor\": %.0f, \"target_seconds\": 0.3}\n",
              logSeconds, samples.size(), best, logSeconds / best);
  std::printf("{\"benchmark\": \"filter_replay_dense_30x30\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"real_time_factor\": %.0f}\n",
              logSeconds, samples.size(), bestDense, logSeconds / bestDense);
  std::printf("{\"ratio\": \"dense / structured\", \"value\": %.2f, \"max_relative_sigma_difference\": %.2e}\n",
              bestDense / best, sigmaDifference);
  return 0;
}
