// Simulate and write one hour at 400 Hz; strapdown throughput with and without the
// coning and sculling corrections. Prints one JSON object per line.
#include <chrono>
#include <cstdio>
#include <string>

#include "imucal/sim/imu_simulator.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/signal/strapdown.h"
#include "imucal/model/units.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void report(const char* name, std::size_t count, double seconds, double sampleRate) {
  const double samples = static_cast<double>(count);
  std::printf("{\"benchmark\": \"%s\", \"samples\": %zu, \"seconds\": %.4f, \"samples_per_s\": %.0f, "
              "\"real_time_factor\": %.1f}\n",
              name, count, seconds, samples / seconds, samples / seconds / sampleRate);
}

double navigate(const std::vector<ImuSample>& samples, const NavState& start, Strapdown::Options options) {
  const auto t0 = Clock::now();
  Strapdown nav(start, options);
  for (std::size_t k = 1; k < samples.size(); ++k) nav.update(samples[k - 1], samples[k]);
  const double seconds = secondsSince(t0);
  if (!nav.state().q_nb.coeffs().allFinite()) std::printf("# diverged\n");
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "bench_simulate.csv";
  SensorSpec spec = SensorSpec::defaults();  // paper Table 3 rates, hand motion
  spec.sampleRate = 400.0;
  spec.plan.rotationRate = 30.0 * units::kDeg;
  spec.plan.dwell = 20.0;
  spec.handMotion.axisError = 3.0 * units::kDeg;
  spec.handMotion.rateUnevenness = 0.2;
  spec.handMotion.leverArm = Eigen::Vector3d(0.05, 0.03, 0.02);
  const char* cycle[] = {"+x", "+y", "-z", "-y", "+z", "-x"};
  std::string rotations;  // 140 turns of 3 s with 20 s dwells, then still to one hour
  for (int i = 0; i < 140; ++i) rotations += std::string(i ? "," : "") + cycle[i % 6];
  RotationSequence seq = rotationsPath(rotations, spec);
  seq.finalStill = 3600.0 - (seq.totalTime() - seq.finalStill);
  const Trajectory trajectory = buildTrajectory(seq, spec, 1);

  auto t0 = Clock::now();
  ImuSimulator simulator(trajectory, spec, drawTrueErrors(spec, 1), SimulationOptions{});
  const std::vector<ImuSample> samples = simulator.remaining();
  const double simulate = secondsSince(t0);
  report("simulate_1h_400hz", samples.size(), simulate, spec.sampleRate);

  t0 = Clock::now();
  io::writeImuLog(out, samples, {"bench_simulate"});
  const double write = secondsSince(t0);
  report("write_csv_1h_400hz", samples.size(), write, spec.sampleRate);

  NavState start;
  start.q_nb = trajectory.at(0.0).q_nb;
  start.position = trajectory.site();
  const double corrected = navigate(samples, start, {});
  const double plain = navigate(samples, start, {false, false});
  report("strapdown_coning_sculling", samples.size(), corrected, spec.sampleRate);
  report("strapdown_plain", samples.size(), plain, spec.sampleRate);
  std::printf("{\"ratio\": \"simulate_plus_write / simulate\", \"value\": %.2f}\n", (simulate + write) / simulate);
  std::printf("{\"ratio\": \"strapdown_coning_sculling / strapdown_plain\", \"value\": %.2f}\n", corrected / plain);
  return 0;
}
