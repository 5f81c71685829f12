// The Allan deviation and noise figures of one hour of a still unit at 400 Hz (six
// channels, signal/noise_figures.h), against reading the same hour from its CSV log:
// the noise should cost no more than the reading. Then `imucal noise`'s way, the log
// streamed into the analyzer (io::streamImuLog), against reading it whole first: its
// time, and the peak memory of each (Linux's VmHWM, reset between them). Prints one
// JSON object per line, the ratios last.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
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

/// Starts a new peak of the resident memory (proc(5), clear_refs "5"); false where the
/// kernel does not offer it.
bool resetPeakMemory() {
  std::ofstream clear("/proc/self/clear_refs");
  return static_cast<bool>(clear << "5" << std::flush);
}

/// The peak resident memory since the last reset, MB (VmHWM of /proc/self/status).
double peakMemoryMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0.0;
}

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

  // The log read whole, then its samples analysed; the log is let go before the peaks.
  auto t0 = Clock::now();
  std::optional<io::ImuLog> log = io::readImuLog(path, spec);
  const double read = secondsSince(t0);
  std::printf("{\"benchmark\": \"read_1h_400hz\", \"samples\": %zu, \"seconds\": %.4f}\n", log->samples.size(), read);

  t0 = Clock::now();
  NoiseAnalyzer analyzer;
  for (const ImuSample& s : log->samples) analyzer.push(s);
  const NoiseReport report = analyzer.finish();
  const double noise = secondsSince(t0);
  std::printf("{\"benchmark\": \"noise_1h_400hz\", \"samples\": %zu, \"seconds\": %.4f, \"arw_x_deg_sqrt_h\": %.4f}\n",
              report.samples, noise, report.channels[0].white.value / units::kDegPerSqrtHour);
  log.reset();

  // imucal noise: streamed, against read whole then analysed; each with its own peak.
  const bool peaks = resetPeakMemory();
  t0 = Clock::now();
  NoiseAnalyzer streamed;
  io::streamImuLog(path, spec, [&streamed](const ImuSample& s) { streamed.push(s); });
  const NoiseReport streamedReport = streamed.finish();
  const double streamSeconds = secondsSince(t0);
  const double streamPeak = peakMemoryMb();
  std::printf("{\"benchmark\": \"streamed_noise_1h_400hz\", \"samples\": %zu, \"seconds\": %.4f, \"peak_mb\": %.1f, "
              "\"same_arw\": %s}\n",
              streamedReport.samples, streamSeconds, streamPeak,
              streamedReport.channels[0].white.value == report.channels[0].white.value ? "true" : "false");
  resetPeakMemory();
  t0 = Clock::now();
  {
    const io::ImuLog whole = io::readImuLog(path, spec);
    NoiseAnalyzer wholeAnalyzer;
    for (const ImuSample& s : whole.samples) wholeAnalyzer.push(s);
    wholeAnalyzer.finish();
  }
  const double wholeSeconds = secondsSince(t0);
  const double wholePeak = peakMemoryMb();
  std::printf("{\"benchmark\": \"whole_read_noise_1h_400hz\", \"seconds\": %.4f, \"peak_mb\": %.1f}\n", wholeSeconds,
              wholePeak);
  std::printf("{\"benchmark\": \"noise_over_read\", \"ratio\": %.3f}\n", noise / read);
  std::printf("{\"benchmark\": \"streamed_over_whole\", \"time_ratio\": %.3f, \"peak_ratio\": %s}\n",
              streamSeconds / wholeSeconds, peaks ? std::to_string(streamPeak / wholePeak).c_str() : "null");
  return 0;
}
