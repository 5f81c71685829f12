#pragma once
// The sensor_msgs/msg/Imu messages of a ROS 2 bag as a log (rosbag2's SQLite storage,
// a `.db3` file, or the bag's folder holding one with its metadata.yaml). rosbag2's
// tables: topics(id, name, type, serialization_format, offered_qos_profiles) and
// messages(id, topic_id, timestamp, data); newer versions add schema and metadata,
// which are not read. The messages are CDR (ros_imu_message.h), their samples as
// bag_imu_samples.h says. The orientation and the covariances are ignored.

#include <string>
#include <vector>

#include "imucal/io/bag_topics.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Whether `path` is a ROS 2 bag: an SQLite file, or a folder with a metadata.yaml.
bool isRos2Bag(const std::string& path);

/// The bag's topics that hold sensor_msgs/msg/Imu, in the order of the bag. Throws
/// InputError (the file, the reason) where it is not a bag.
std::vector<BagTopic> bagImuTopics(const std::string& path);

/// Reads the messages of `topic` (empty: the bag's one sensor_msgs/msg/Imu topic), in
/// the order of their receive timestamps, and checks them as readImuLog checks rows
/// (times rising, finite values within limits, the rate, the accelerometer's unit) with
/// the same warnings (gaps, saturation), each naming the message's number in the topic.
/// Throws InputError naming the file, "message N of TOPIC" and the reason for a message
/// that does not decode (truncated, an unknown encapsulation), and the file and
/// "topic" where the topic is not in the bag, is no Imu, or is not given where the bag
/// has several: each lists the bag's Imu topics.
ImuLog readRos2Bag(const std::string& path, const SensorSpec& spec, const std::string& topic);

}  // namespace imucal::io
