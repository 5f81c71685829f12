// libFuzzer target: the IMU log CSV reader. Accepted logs hold finite samples in time
// order, and write back (in the log's own units) to a log that reads as the same. The
// streaming reader (streamImuLog) accepts what the whole-file reader does, with the same
// samples, or refuses it too.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "fuzz_support.h"
#include "imucal/io/imu_log_csv.h"

using namespace imucal;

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
  std::vector<ImuSample> streamed;
  const bool streams = fuzz::accepts(in, [&] {
    io::streamImuLog(in, spec, [&streamed](const ImuSample& s) { streamed.push_back(s); });
  });
  const bool reads = fuzz::accepts(in, [&] { log = io::readImuLog(in, spec); });
  // Up to kStreamHeadSamples rows both readers take the rate and the unit from the same
  // samples; beyond, the streaming one from its head alone, and may judge them otherwise.
  const bool sameChecks = std::count(data, data + size, std::uint8_t('\n')) < std::ptrdiff_t(io::kStreamHeadSamples);
  fuzz::require(streams == reads || !sameChecks, reads ? "the streaming reader refuses a log the reader accepts"
                                                       : "the streaming reader accepts a log the reader refuses");
  if (!reads) return 0;
  fuzz::requireSoundLog(log);
  fuzz::require(!streams || streamed.size() == log.samples.size(), "the streamed log has other samples");
  for (std::size_t i = 0; streams && i < streamed.size(); ++i)
    fuzz::require(streamed[i].t == log.samples[i].t && streamed[i].gyro == log.samples[i].gyro &&
                      streamed[i].accel == log.samples[i].accel,
                  "a streamed sample differs");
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
