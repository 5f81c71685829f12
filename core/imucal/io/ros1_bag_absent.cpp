// ROS 1 bags in a build without rosbag_storage (CMake did not find it): refused, saying
// how to read one.
#include "imucal/io/input_error.h"
#include "imucal/io/ros1_bag.h"

namespace imucal::io {

namespace {

[[noreturn]] void refuse(const std::string& path) {
  throw InputError(path, 0, "",
                   "a ROS 1 bag, and this build of imucal reads none: install librosbag-dev (Debian, Ubuntu) and "
                   "build imucal again, or turn the bag into a ROS 2 bag with `rosbags-convert`");
}

}  // namespace

std::vector<BagTopic> ros1BagImuTopics(const std::string& path) { refuse(path); }

ImuLog readRos1Bag(const std::string& path, const SensorSpec&, const std::string&) { refuse(path); }

}  // namespace imucal::io
