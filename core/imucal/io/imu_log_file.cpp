#include "imucal/io/imu_log_file.h"

#include <optional>

#include "imucal/io/input_error.h"
#include "imucal/io/ros1_bag.h"
#include "imucal/io/ros2_bag.h"

namespace imucal::io {

namespace {

/// The bag at `path` read whole, or none where it is a CSV log (refused with a topic).
std::optional<ImuLog> readBag(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  if (isRos2Bag(path)) return readRos2Bag(path, spec, topic);
  if (isRos1Bag(path)) return readRos1Bag(path, spec, topic);
  if (!topic.empty()) throw InputError(path, 0, "topic", "a topic chooses the messages of a ROS bag; this is a CSV log");
  return std::nullopt;
}

}  // namespace

ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  if (std::optional<ImuLog> bag = readBag(path, spec, topic)) return std::move(*bag);
  return readImuLog(path, spec);
}

ImuLog streamImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic,
                        const SampleVisitor& visit) {
  std::optional<ImuLog> bag = readBag(path, spec, topic);
  if (!bag) return streamImuLog(path, spec, visit);
  for (const ImuSample& s : bag->samples) visit(s);
  bag->samples = {};
  return std::move(*bag);
}

std::vector<BagTopic> imuLogTopics(const std::string& path) {
  if (isRos2Bag(path)) return bagImuTopics(path);
  if (isRos1Bag(path)) return ros1BagImuTopics(path);
  return {};
}

}  // namespace imucal::io
