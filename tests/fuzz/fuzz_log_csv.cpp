// libFuzzer target: the IMU log CSV reader. Accepted logs hold finite samples in time
// order, and write back (in the log's own units) to a log that reads as the same.
#include <cstdint>

#include "fuzz_support.h"
#include "imucal/io/imu_log_csv.h"

using namespace imucal;

namespace {

bool finite(const ImuSample& s) { return std::isfinite(s.t) && s.gyro.allFinite() && s.accel.allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string in = fuzz::scratchPath("log.csv"), out = fuzz::scratchPath("log-back.csv");
  // Counters and raw counts need the spec's rate and scale.
  static const SensorSpec spec = [] {
    SensorSpec s = SensorSpec::defaults();
    s.raw.gyroScale.setConstant(0.01 * units::kDegPerSecond);
    s.raw.accelScale.setConstant(1e-3 * units::kG);
    s.raw.accelOffset = Eigen::Vector3d(1, -2, 3);
    s.log.columns = {{"gyr_x", "gx_deg_s"}, {"n", "sample"}};
    return s;
  }();
  fuzz::writeInput(in, data, size);
  io::ImuLog log;
  if (!fuzz::accepts(in, [&] { log = io::readImuLog(in, spec); })) return 0;
  fuzz::require(!log.samples.empty() && log.sampleRate > 0.0 && std::isfinite(log.sampleRate), "no samples or rate");
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    fuzz::require(finite(log.samples[i]), "a sample that is not finite");
    fuzz::require(i == 0 || log.samples[i].t > log.samples[i - 1].t, "times out of order");
  }
  io::writeImuLog(out, log.samples, log.comments, log.units);
  io::ImuLog back;
  fuzz::require(fuzz::accepts(out, [&] { back = io::readImuLog(out, spec); }), "the log written back is refused");
  fuzz::require(back.samples.size() == log.samples.size() && back.comments == log.comments, "read back differs");
  for (std::size_t i = 0; i < log.samples.size(); ++i)
    for (int k = 0; k < 3; ++k)
      fuzz::require(back.samples[i].t == log.samples[i].t && fuzz::same(back.samples[i].gyro(k), log.samples[i].gyro(k)) &&
                        fuzz::same(back.samples[i].accel(k), log.samples[i].accel(k)),
                    "sample " + std::to_string(i) + " read back differs");
  return 0;
}
