#include "imucal/io/imu_log_file.h"

#include "imucal/io/input_error.h"
#include "imucal/io/ros2_bag.h"

namespace imucal::io {

ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  if (isRos2Bag(path)) return readRos2Bag(path, spec, topic);
  if (!topic.empty())
    throw InputError(path, 0, "topic", "a topic chooses the messages of a ROS 2 bag; this is a CSV log");
  return readImuLog(path, spec);
}

}  // namespace imucal::io
