#pragma once
// The samples of a bag's Imu topic, message by message, with the checks of every log
// reader (imu_log_checks.h), the same for ROS 1 and ROS 2 bags (ros1_bag.h, ros2_bag.h).
//
// A sample's time is its message's header stamp, from the first message's (the bag's
// receive timestamps are not used); its rate and accelerometer are the message's
// angular_velocity (rad/s) and linear_acceleration (m/s^2).

#include <cstddef>
#include <cstdint>
#include <string>

#include "imucal/io/imu_log_checks.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/io/ros_imu_message.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

class BagImuSamples {
 public:
  /// Decodes one message's bytes (ros_imu_message.h): the reason it is none, or empty.
  using Decoder = std::string (*)(const std::uint8_t* data, std::size_t size, RosImuMessage& message);

  /// The messages of `topic` in the bag at `path`, decoded by `decode`.
  BagImuSamples(std::string path, std::string topic, Decoder decode);

  /// Throws InputError for the next message where it has more than
  /// limits::kBagMessageBytes bytes (add checks it too; a reader that must copy the
  /// bytes first checks before).
  void requireSize(std::size_t size) const;

  /// The next message, in the order of the bag's receive timestamps. Throws InputError
  /// naming the file, "message N of TOPIC" and the reason where it is too large, does
  /// not decode, has a value that is not finite or beyond limits, or a stamp that does
  /// not come after the one before.
  void add(const std::uint8_t* data, std::size_t size);

  /// The log of the messages added, with its rate and warnings (gaps, saturation), and
  /// a comment naming `bag` ("ROS 2 bag"), the topic and `type`. Throws InputError
  /// where there are none, the rate is beyond limits or the accelerometer is not in
  /// m/s^2.
  ImuLog finish(const SensorSpec& spec, const std::string& bag, const std::string& type);

  /// "message 3 of /imu": the next message's place, for the errors of a reader.
  std::string nextPlace() const;

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const;
  void requireWithinLimits(const Eigen::Vector3d& v, LogQuantity quantity, const std::string& field) const;

  std::string topic_;
  Decoder decode_;
  ImuLog log_;
  LogPlaces places_{"message", "in this message", {}};
  int number_ = 0;  ///< of the last message added
  std::int64_t firstStamp_ = 0;
};

}  // namespace imucal::io
