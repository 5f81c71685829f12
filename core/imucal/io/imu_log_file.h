#pragma once
// A log from any file that imucal reads: a ROS 2 bag (ros2_bag.h) or a ROS 1 bag
// (ros1_bag.h), told by their content, else the CSV of imu_log_csv.h (with a header
// line, the spec's log.header, or MotionCal's "Raw:" records).

#include <string>
#include <vector>

#include "imucal/io/bag_topics.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Reads the log at `path`; `topic` chooses a bag's Imu topic (empty: its only one).
/// Throws InputError as the reader of that form does, and for a topic given with a CSV
/// log.
ImuLog readImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic = {});

/// The same a sample at a time (streamImuLog): a CSV log in bounded memory; a bag is
/// read whole, then its samples visited.
ImuLog streamImuLogFile(const std::string& path, const SensorSpec& spec, const std::string& topic,
                        const SampleVisitor& visit);

/// The Imu topics of the bag at `path` (of either ROS), none for a CSV log. Throws
/// InputError as the bag's reader does.
std::vector<BagTopic> imuLogTopics(const std::string& path);

}  // namespace imucal::io
