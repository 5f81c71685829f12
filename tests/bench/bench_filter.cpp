// Replay of 5 minutes at 400 Hz (paper Table 3 hand calibration) through the filter:
// the structured block-form filter against the same filter with plain dense 30x30
// matrices, and the whole calibration of a unit (unit_calibration.h: coarse stage where
// the spec needs it, then filter passes to the fixed point) against one pass, on that
// log and on a consumer unit's of the same length, and the 39-state filter (with the
// gyro's g-sensitivity) beside the 30-state one on that log. Each whole calibration is
// also made at full rate (every zero-motion update, the reference of issue 28) in the
// same run: its time and how far its estimates and sigmas are. Prints one JSON object
// per line with the times, the ratios and the real-time factor.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "imucal/filter/calibration_filter.h"
#include "imucal/calibration/unit_calibration.h"
#include "imucal/sim/imu_simulator.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/sensor_spec_json.h"
#include "imucal/model/units.h"
#include "../full_rate_reference.h"

using namespace imucal;
using Clock = std::chrono::steady_clock;

namespace {

double replay(const std::vector<ImuSample>& samples, const SensorSpec& spec, CalibrationFilter::Covariance mode,
              CalibrationRun& run) {
  const auto t0 = Clock::now();
  run = calibrateLog(samples, spec, mode);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

template <typename F>
double bestOfThree(F&& f) {
  double best = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat) {  // best of three: the machine is shared
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

/// The whole calibration beside one pass of the filter on the same log, and both at full
/// rate; returns the whole calibration's time (s).
double compareWithOnePass(const char* name, const std::vector<ImuSample>& samples, const SensorSpec& spec) {
  CalibrationRun once;
  UnitCalibration whole, reference;
  const SensorSpec fullRate = testing::fullRateSpec(spec);
  const double onePass = bestOfThree([&] { once = calibrateLog(samples, spec); });
  const double onePassFullRate = bestOfThree([&] { once = calibrateLog(samples, fullRate); });
  const double all = bestOfThree([&] { whole = calibrateUnit(samples, spec); });
  const double allFullRate = bestOfThree([&] { reference = calibrateUnit(samples, fullRate); });
  const testing::FullRateDifference d = testing::differenceFromFullRate(whole, reference);
  std::string changes;  // each pass's largest change, in sigmas
  for (const CalibrationPass& p : whole.passes)
    changes += (changes.empty() ? "\"" : ", \"") + std::string(kTermNames[std::size_t(p.largestTerm())]) + " " +
               std::to_string(p.largestChange()) + "\"";
  std::printf("{\"benchmark\": \"calibration_%s\", \"log_s\": %.1f, \"samples\": %zu, \"one_pass_seconds\": %.4f, "
              "\"whole_seconds\": %.4f, \"coarse_stage\": %s, \"passes\": %zu, \"largest_changes\": [%s], "
              "\"converged\": %s, \"set_aside\": %zu}\n",
              name, samples.back().t - samples.front().t, samples.size(), onePass, all,
              whole.coarse ? "true" : "false", whole.passes.size(), changes.c_str(), whole.converged ? "true" : "false",
              whole.run.setAside.size());
  std::printf("{\"ratio\": \"whole calibration / one pass (%s)\", \"value\": %.2f, \"target\": 3}\n", name,
              all / onePass);
  std::printf("{\"ratio\": \"full rate / still updates (%s)\", \"one_pass\": %.2f, \"whole\": %.2f, "
              "\"one_pass_seconds_full_rate\": %.4f, \"whole_seconds_full_rate\": %.4f, \"passes_full_rate\": %d, "
              "\"largest_estimate_difference_sigma\": %.4f, \"term\": \"%s\", \"largest_sigma_difference\": %.2e, "
              "\"sigma_term\": \"%s\", \"target\": \"0.1 sigma, 1e-3\"}\n",
              name, onePassFullRate / onePass, allFullRate / all, onePassFullRate, allFullRate, d.referencePasses,
              d.estimate, d.estimateTerm.c_str(), d.sigma, d.sigmaTerm.c_str());
  return all;
}

/// `imucal calibrate` as a user runs it (reading the CSV log, writing the result and
/// its history), on `samples` written to a temporary log: its wall time beside the
/// in-process calibration's `inProcess` seconds (issue 28: under 0.3 s for a 932 s,
/// 100 Hz, 19-position log).
void timeCommandLine(const char* name, const std::vector<ImuSample>& samples, const char* specPath,
                     double inProcess) {
  const std::string dir = std::filesystem::temp_directory_path() / "imucal-bench-filter";
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/" + name + ".csv", result = dir + "/" + name + ".json";
  io::writeImuLog(log, samples, {std::string("bench_filter: ") + name});
  const std::string command = std::string("\"") + IMUCAL_CLI + "\" calibrate --spec \"" + specPath + "\" --log \"" +
                              log + "\" --out \"" + result + "\" > /dev/null 2>&1";
  double best = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const auto t0 = Clock::now();
    const int status = std::system(command.c_str());
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    if (status != 0) std::fprintf(stderr, "bench_filter: %s exited with %d\n", command.c_str(), status);
  }
  if (!std::filesystem::exists(result)) {
    std::fprintf(stderr, "bench_filter: %s wrote no result\n", command.c_str());
    return;
  }
  std::printf("{\"benchmark\": \"imucal_calibrate_%s\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"result_bytes\": %ju, \"target_seconds\": 0.3}\n",
              name, samples.back().t - samples.front().t, samples.size(), best,
              std::uintmax_t(std::filesystem::file_size(result)));
  std::printf("{\"ratio\": \"imucal calibrate / in-process calibration (%s)\", \"value\": %.2f}\n", name,
              best / inProcess);
  std::filesystem::remove_all(dir);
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
  const int n = spec.termCount();
  const double sigmaDifference =
      (structured.final.sigma.head(n).cwiseQuotient(dense.final.sigma.head(n)).array() - 1.0).abs().maxCoeff();
  std::printf("{\"benchmark\": \"filter_replay_structured\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"real_time_factor\": %.0f, \"target_seconds\": 0.3}\n",
              logSeconds, samples.size(), best, logSeconds / best);
  std::printf("{\"benchmark\": \"filter_replay_dense_30x30\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"real_time_factor\": %.0f}\n",
              logSeconds, samples.size(), bestDense, logSeconds / bestDense);
  std::printf("{\"ratio\": \"dense / structured\", \"value\": %.2f, \"max_relative_sigma_difference\": %.2e}\n",
              bestDense / best, sigmaDifference);

  // The same log through the 39-state filter: the spec with g-sensitivity.
  SensorSpec withG = spec;
  withG.gyro.gSensitivity = 0.1 * units::kDegPerSecond / units::kG;
  CalibrationRun run39;
  double best39 = 1e9, best30 = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat) {
    best30 = std::min(best30, replay(samples, spec, CalibrationFilter::Covariance::Structured, structured));
    best39 = std::min(best39, replay(samples, withG, CalibrationFilter::Covariance::Structured, run39));
  }
  std::printf("{\"benchmark\": \"filter_replay_39_states\", \"log_s\": %.1f, \"samples\": %zu, \"seconds\": %.4f, "
              "\"real_time_factor\": %.0f}\n",
              logSeconds, samples.size(), best39, logSeconds / best39);
  std::printf("{\"ratio\": \"39 states / 30 states\", \"value\": %.2f, \"seconds_30\": %.4f}\n", best39 / best30,
              best30);

  compareWithOnePass("table3_400hz", samples, spec);
  // A consumer unit (raw errors of 10,000 deg/h, 100 mg, 2 %) along the same turns at
  // 400 Hz with the same dwells: the coarse stage, then the passes.
  SensorSpec consumer = io::readSensorSpec(IMUCAL_SOURCE_DIR "/resources/presets/consumer-mems-raw.json");
  consumer.sampleRate = spec.sampleRate;
  consumer.plan = spec.plan;
  const RotationSequence consumerPath = rotationsPath("+x,+y,-z,-x,+z,-y,+y,+x,-y,+z,-x,-z,+x,+y,+z", consumer);
  const std::vector<ImuSample> consumerSamples =
      ImuSimulator(buildTrajectory(consumerPath, consumer, 1), consumer, drawTrueErrors(consumer, 1), options).remaining();
  compareWithOnePass("consumer_400hz", consumerSamples, consumer);

  // The size of the log PSINS' sysclbtMEMS and imucal calibrate were timed on (issue 28):
  // 932 s at 100 Hz, 19 positions (classic-19-position; the consumer preset's stills
  // lengthened to 108 s at either end to reach its length).
  const char* consumerPath19 = IMUCAL_SOURCE_DIR "/resources/presets/consumer-mems-raw.json";
  SensorSpec consumer19 = io::readSensorSpec(consumerPath19);
  consumer19.plan.initialStill = consumer19.plan.finalStill = 108.0;
  const RotationSequence path19 = namedPath("classic-19-position", consumer19);
  const std::vector<ImuSample> samples19 =
      ImuSimulator(buildTrajectory(path19, consumer19, 1), consumer19, drawTrueErrors(consumer19, 1), options)
          .remaining();
  const double inProcess = compareWithOnePass("19_position_932s_100hz", samples19, consumer19);
  timeCommandLine("19_position_932s_100hz", samples19, consumerPath19, inProcess);
  return 0;
}
