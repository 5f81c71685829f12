#include "imucal/io/imu_log_file.h"

#include "imucal/io/input_error.h"
#include "imucal/io/ros2_bag.h"

namespace imucal::io {

namespace {

void refuseTopicOfCsv(const std::string& path, const std::string& topic) {
  if (!topic.empty())
    throw InputError(path, 0, "topic", "a topic chooses the messages of a ROS 2 bag; this is a CSV log");
}

}  // namespace

ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  if (isRos2Bag(path)) return readRos2Bag(path, spec, topic);
  refuseTopicOfCsv(path, topic);
  return readImuLog(path, spec);
}

ImuLog streamImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic,
                        const SampleVisitor& visit) {
  if (isRos2Bag(path)) {
    ImuLog log = readRos2Bag(path, spec, topic);
    for (const ImuSample& s : log.samples) visit(s);
    log.samples = {};
    return log;
  }
  refuseTopicOfCsv(path, topic);
  return streamImuLog(path, spec, visit);
}

}  // namespace imucal::io
