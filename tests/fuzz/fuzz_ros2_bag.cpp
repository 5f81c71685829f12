// libFuzzer target: the ROS 2 bag reader and its CDR decoding of sensor_msgs/msg/Imu.
// The input is the messages of one Imu topic, apart at each kSeparator; each input
// becomes a bag of rosbag2's tables. Accepted bags hold finite samples in time order.
#include <sqlite3.h>

#include <cstdint>
#include <string_view>

#include "fuzz_support.h"
#include "imucal/io/ros2_bag.h"

using namespace imucal;

namespace {

constexpr std::string_view kSeparator = "\xff\xfe\xfd\xfc";

void writeBag(const std::string& path, std::string_view input) {
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT, "
               "offered_qos_profiles TEXT);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER, data BLOB);"
               "INSERT INTO topics VALUES(1, '/imu', 'sensor_msgs/msg/Imu', 'cdr', '');",
               nullptr, nullptr, nullptr);
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(1, ?1, ?2)", -1, &insert, nullptr);
  for (std::int64_t k = 0;; ++k) {
    const std::size_t end = input.find(kSeparator);
    const std::string_view message = input.substr(0, end);
    sqlite3_bind_int64(insert, 1, k);
    sqlite3_bind_blob(insert, 2, message.data(), static_cast<int>(message.size()), SQLITE_TRANSIENT);
    sqlite3_step(insert);
    sqlite3_reset(insert);
    if (end == std::string_view::npos) break;
    input.remove_prefix(end + kSeparator.size());
  }
  sqlite3_finalize(insert);
  sqlite3_close(db);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string bag = fuzz::scratchPath("bag.db3");
  static const SensorSpec spec = SensorSpec::defaults();
  writeBag(bag, std::string_view(reinterpret_cast<const char*>(data), size));
  io::ImuLog log;
  if (!fuzz::accepts(bag, [&] { log = io::readRos2Bag(bag, spec, "/imu"); })) return 0;
  fuzz::requireSoundLog(log);
  return 0;
}
