// libFuzzer target: ROS 1's sensor_msgs/Imu decoding (decodeRos1Imu) and the checks
// of a bag's messages (bag_imu_samples.h), without a bag: rosbag_storage reads the
// container, and a build may have none. The input is the messages of one topic, apart
// at each kSeparator. Accepted messages are finite samples in time order.
#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "imucal/io/bag_imu_samples.h"

using namespace imucal;

namespace {

constexpr std::string_view kSeparator = "\xff\xfe\xfd\xfc";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string bag = "fuzz.bag";  // named in every InputError; never opened
  static const SensorSpec spec = SensorSpec::defaults();
  std::string_view input(reinterpret_cast<const char*>(data), size);
  io::ImuLog log;
  const bool accepted = fuzz::accepts(bag, [&] {
    io::BagImuSamples samples(bag, "/imu", io::decodeRos1Imu);
    for (;;) {
      const std::size_t end = input.find(kSeparator);
      const std::string_view message = input.substr(0, end);
      samples.add(reinterpret_cast<const std::uint8_t*>(message.data()), message.size());
      if (end == std::string_view::npos) break;
      input.remove_prefix(end + kSeparator.size());
    }
    log = samples.finish(spec, "ROS 1 bag", io::kRos1ImuType);
  });
  if (!accepted) return 0;
  fuzz::requireSoundLog(log);
  return 0;
}
