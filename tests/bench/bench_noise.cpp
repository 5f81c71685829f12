// The Allan deviation and noise figures of one hour of a still unit at 400 Hz (six
// channels, signal/noise_figures.h), against reading the same hour from its CSV log:
// the noise should cost no more than the reading. Prints one JSON object per line, the
// last with the ratio.
#include <chrono>
#include <cstdio>
#include <string>

#include "imucal/io/imu_log_csv.h"
#include "imucal/model/units.h"
#include "imucal/signal/noise_figures.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/sim/trajectory.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "bench_noise.csv";
  SensorSpec spec = SensorSpec::defaults();
  spec.sampleRate = 400.0;
  spec.gyro.arw = 0.3 * units::kDegPerSqrtHour;
  spec.accel.vrw = 300.0 * units::kMicroGPerSqrtHz;
  Trajectory still(siteOf(spec), levelAttitude(0.0));
  still.addStill(3600.0);
  io::writeImuLog(path, ImuSimulator(still, spec, ErrorTerms{}, SimulationOptions{}).remaining(), {}, {});

  auto t0 = Clock::now();
  const io::ImuLog log = io::readImuLog(path, spec);
  const double read = secondsSince(t0);
  std::printf("{\"benchmark\": \"read_1h_400hz\", \"samples\": %zu, \"seconds\": %.4f}\n", log.samples.size(), read);

  t0 = Clock::now();
  NoiseAnalyzer analyzer;
  for (const ImuSample& s : log.samples) analyzer.push(s);
  const NoiseReport report = analyzer.finish();
  const double noise = secondsSince(t0);
  std::printf("{\"benchmark\": \"noise_1h_400hz\", \"samples\": %zu, \"seconds\": %.4f, \"arw_x_deg_sqrt_h\": %.4f}\n",
              report.samples, noise, report.channels[0].white.value / units::kDegPerSqrtHour);
  std::printf("{\"benchmark\": \"noise_over_read\", \"ratio\": %.3f}\n", noise / read);
  return 0;
}
