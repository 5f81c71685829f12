#pragma once
// A bag's topics and the choice of its Imu topic, the same for ROS 1 and ROS 2 bags
// (ros1_bag.h, ros2_bag.h): `--topic` names it, or the bag has only one.

#include <string>
#include <vector>

namespace imucal::io {

struct BagTopic {
  std::string name;
  std::string type;  ///< "sensor_msgs/msg/Imu" (ROS 2), "sensor_msgs/Imu" (ROS 1)
};

/// The topics of `topics` that hold `type`, in their order.
std::vector<BagTopic> topicsOfType(const std::vector<BagTopic>& topics, const std::string& type);

/// The topic to read among the bag's `topics`: `name`, or where `name` is empty the one
/// topic of `imuType`. Throws InputError (the bag `path`, field "topic") where the bag
/// has no topic of that type, has several and `name` is empty, or has no topic `name`
/// or it holds another type; each lists the bag's topics of `imuType`.
const BagTopic& chooseImuTopic(const std::string& path, const std::vector<BagTopic>& topics, const std::string& imuType,
                               const std::string& name);

}  // namespace imucal::io
