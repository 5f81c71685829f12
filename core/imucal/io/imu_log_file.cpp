#include "imucal/io/imu_log_file.h"

#include "imucal/io/input_error.h"
#include "imucal/io/ros1_bag.h"
#include "imucal/io/ros2_bag.h"

namespace imucal::io {

ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  if (isRos2Bag(path)) return readRos2Bag(path, spec, topic);
  if (isRos1Bag(path)) return readRos1Bag(path, spec, topic);
  if (!topic.empty()) throw InputError(path, 0, "topic", "a topic chooses the messages of a ROS bag; this is a CSV log");
  return readImuLog(path, spec);
}

std::vector<BagTopic> imuLogTopics(const std::string& path) {
  if (isRos2Bag(path)) return bagImuTopics(path);
  if (isRos1Bag(path)) return ros1BagImuTopics(path);
  return {};
}

}  // namespace imucal::io
