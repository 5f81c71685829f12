// ROS 1 bags through rosbag_storage (built where CMake found it, cmake/FindRosbagStorage.cmake).
#include "imucal/io/ros1_bag.h"

#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include <exception>
#include <utility>

#include "imucal/io/bag_imu_samples.h"
#include "imucal/io/input_error.h"
#include "imucal/io/ros_imu_message.h"

namespace imucal::io {

namespace {

/// An open bag: its topics, each once (a topic may have several connections, one per
/// publisher), with the type of its first connection.
class Ros1Bag {
 public:
  explicit Ros1Bag(const std::string& path) : path_(path) {
    guarded("", [&] {
      bag_.open(path, rosbag::bagmode::Read);
      rosbag::View all(bag_);
      for (const rosbag::ConnectionInfo* c : all.getConnections()) {
        bool known = false;
        for (const BagTopic& t : topics_) known = known || t.name == c->topic;
        if (!known) topics_.push_back({c->topic, c->datatype});
      }
    });
  }

  std::vector<BagTopic> imuTopics() const { return topicsOfType(topics_, kRos1ImuType); }

  ImuLog read(const SensorSpec& spec, const std::string& name) {
    const std::string topic = chooseImuTopic(path_, topics_, kRos1ImuType, name).name;
    BagImuSamples samples(path_, topic, decodeRos1Imu);
    std::vector<std::uint8_t> bytes;
    guarded("", [&] {
      rosbag::View view(bag_, rosbag::TopicQuery(topic));
      for (const rosbag::ConnectionInfo* c : view.getConnections()) requireImu(*c);
      for (auto m = view.begin(); m != view.end(); guarded(samples.nextPlace(), [&] { ++m; })) {
        guarded(samples.nextPlace(), [&] {
          const std::uint32_t size = m->size();
          samples.requireSize(size);
          bytes.resize(size);
          ros::serialization::OStream stream(bytes.data(), size);
          m->write(stream);
        });
        samples.add(bytes.data(), bytes.size());
      }
    });
    return samples.finish(spec, "ROS 1 bag", kRos1ImuType);
  }

 private:
  /// Runs `f`, turning rosbag's exceptions (ros::Exception, and what its libraries
  /// throw) into InputError at `where`.
  template <class F>
  void guarded(const std::string& where, F&& f) const {
    try {
      std::forward<F>(f)();
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path_, 0, where, std::string("not a ROS 1 bag, or a damaged one: rosbag: ") + e.what());
    }
  }

  /// Every connection of the chosen topic holds sensor_msgs/Imu of its one definition.
  void requireImu(const rosbag::ConnectionInfo& c) const {
    if (c.datatype != kRos1ImuType)
      throw InputError(path_, 0, "topic", c.topic + " has a connection of " + c.datatype + ", not " + kRos1ImuType);
    if (c.md5sum != kRos1ImuMd5 && c.md5sum != "*")
      throw InputError(path_, 0, "topic",
                       c.topic + "'s " + kRos1ImuType + " has MD5 sum " + c.md5sum + ", not " + kRos1ImuMd5 +
                           ": another definition of the message");
  }

  std::string path_;
  rosbag::Bag bag_;
  std::vector<BagTopic> topics_;
};

}  // namespace

std::vector<BagTopic> ros1BagImuTopics(const std::string& path) { return Ros1Bag(path).imuTopics(); }

ImuLog readRos1Bag(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  return Ros1Bag(path).read(spec, topic);
}

}  // namespace imucal::io
