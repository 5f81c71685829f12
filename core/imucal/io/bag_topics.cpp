#include "imucal/io/bag_topics.h"

#include "imucal/io/input_error.h"

namespace imucal::io {

namespace {

/// "/imu (sensor_msgs/msg/Imu), /tf (tf2_msgs/msg/TFMessage)", or "none".
std::string listOf(const std::vector<BagTopic>& topics, bool withTypes) {
  std::string list;
  for (const BagTopic& t : topics)
    list += (list.empty() ? "" : ", ") + t.name + (withTypes ? " (" + t.type + ")" : "");
  return list.empty() ? "none" : list;
}

[[noreturn]] void fail(const std::string& path, const std::string& reason) { throw InputError(path, 0, "topic", reason); }

}  // namespace

std::vector<BagTopic> topicsOfType(const std::vector<BagTopic>& topics, const std::string& type) {
  std::vector<BagTopic> ofType;
  for (const BagTopic& t : topics)
    if (t.type == type) ofType.push_back(t);
  return ofType;
}

const BagTopic& chooseImuTopic(const std::string& path, const std::vector<BagTopic>& topics, const std::string& imuType,
                               const std::string& name) {
  const std::vector<BagTopic> imu = topicsOfType(topics, imuType);
  const std::string imuList = "the bag's " + imuType + " topics: " + listOf(imu, false);
  if (imu.empty()) fail(path, "no " + imuType + " topic; the bag's topics: " + listOf(topics, true));
  if (name.empty() && imu.size() > 1) fail(path, "choose one with --topic: " + imuList);
  const std::string& wanted = name.empty() ? imu.front().name : name;
  for (const BagTopic& t : topics) {
    if (t.name != wanted) continue;
    if (t.type != imuType) fail(path, wanted + " holds " + t.type + ", not " + imuType + "; " + imuList);
    return t;
  }
  fail(path, "no topic " + wanted + " in the bag; " + imuList);
}

}  // namespace imucal::io
