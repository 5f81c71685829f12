#pragma once
// The sensor_msgs/Imu messages of a ROS 1 bag (format 2.0, wiki.ros.org/Bags/Format/2.0:
// a file that begins "#ROSBAG V2.0\n", its messages in chunks, raw, bz2 or lz4, and
// their connections, each with a topic, a type and its MD5 sum). rosbag_storage reads
// the container (ros1_bag.cpp, where the build found it: Debian's librosbag-dev);
// ros_imu_message.h decodes the messages, their samples as bag_imu_samples.h says. The
// orientation and the covariances are ignored. A build without rosbag_storage tells a
// ROS 1 bag by its first line and refuses it (ros1_bag_absent.cpp).

#include <string>
#include <vector>

#include "imucal/io/bag_topics.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Whether the file at `path` begins as a ROS 1 bag ("#ROSBAG V2.0\n"). In every build.
bool isRos1Bag(const std::string& path);

/// The bag's topics that hold sensor_msgs/Imu, in the order of their connections.
/// Throws InputError (the file, the reason) where it is not a readable bag, and in a
/// build without rosbag_storage.
std::vector<BagTopic> ros1BagImuTopics(const std::string& path);

/// Reads the messages of `topic` (empty: the bag's one sensor_msgs/Imu topic) in the
/// order of their receive times, with readRos2Bag's checks and errors (ros2_bag.h):
/// "message N of TOPIC" and the reason for a message that does not decode, "topic"
/// and the bag's Imu topics for a topic missing, of another type or not given where
/// there are several, and "topic" for a connection of another MD5 sum (another
/// definition of sensor_msgs/Imu). rosbag_storage's errors (a damaged bag, an unknown
/// compression) are InputError naming the file. In a build without rosbag_storage it
/// throws InputError saying so.
ImuLog readRos1Bag(const std::string& path, const SensorSpec& spec, const std::string& topic);

}  // namespace imucal::io
