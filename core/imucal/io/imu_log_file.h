#pragma once
// A log from any file that imucal reads: a ROS 2 bag (ros2_bag.h), told by its
// content, else the CSV of imu_log_csv.h (with a header line, the spec's log.header,
// or MotionCal's "Raw:" records).

#include <string>

#include "imucal/io/imu_log_csv.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Reads the log at `path`; `topic` chooses a bag's sensor_msgs/msg/Imu topic (empty:
/// its only one). Throws InputError as the reader of that form does, and for a topic
/// given with a CSV log.
ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic = {});

/// The same a sample at a time (streamImuLog): a CSV log in bounded memory; a bag is
/// read whole, then its samples visited.
ImuLog streamImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic,
                        const SampleVisitor& visit);

}  // namespace imucal::io
