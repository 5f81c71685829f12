#pragma once
// sensor_msgs Imu messages as the bags store them, decoded here once for the bag
// readers: ROS 2's CDR (ros2_bag.h) and ROS 1's serialization (ros1_bag.h).
//
// ROS 2, sensor_msgs/msg/Imu in CDR (OMG CDR, XCDR version 1, as ROS 2's DDS
// middlewares write it):
//   4 bytes   encapsulation header: 00 01 little-endian (00 00 big-endian), 2 option bytes
//   int32     header.stamp.sec
//   uint32    header.stamp.nanosec
//   string    header.frame_id: uint32 length (with its NUL), the bytes, the NUL
// Each value is aligned to its own size, counted from the end of the encapsulation
// header (so every float64 to 8 bytes).
//
// ROS 1, sensor_msgs/Imu (wiki.ros.org/msg, "Serialization"): little-endian, packed
// (no alignment), no encapsulation header:
//   uint32    header.seq
//   uint32    header.stamp.secs
//   uint32    header.stamp.nsecs
//   string    header.frame_id: uint32 length (without a NUL), the bytes
//
// Then in both:
//   float64   orientation x y z w, orientation_covariance[9]
//   float64   angular_velocity x y z (rad/s), angular_velocity_covariance[9]
//   float64   linear_acceleration x y z (m/s^2), linear_acceleration_covariance[9]
// The orientation and the covariances are read past and ignored: imucal calibrates
// from the raw rates and forces.

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace imucal::io {

struct RosImuMessage {
  /// header.stamp in ns since the epoch: a double of seconds since 1970 would keep
  /// only about 0.2 us of it.
  std::int64_t stampNs = 0;
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();     ///< rad/s
  Eigen::Vector3d linearAcceleration = Eigen::Vector3d::Zero();  ///< m/s^2
};

/// The type name a ROS 2 bag gives these messages.
inline constexpr const char* kRosImuType = "sensor_msgs/msg/Imu";
/// The type name a ROS 1 bag gives them, and the MD5 sum of their definition.
inline constexpr const char* kRos1ImuType = "sensor_msgs/Imu";
inline constexpr const char* kRos1ImuMd5 = "6a62c6daae103f4ff57a132d6f95cec2";

/// Decodes one CDR message of `size` bytes. Returns the reason it is none (empty when
/// it is one): an unknown encapsulation, bytes that end within a field (named, with
/// the offset), a frame_id without its NUL, a nanosecond field of 1e9 or more. Bytes
/// after the message are allowed (CDR pads a message to a multiple of 4).
std::string decodeRosImu(const std::uint8_t* data, std::size_t size, RosImuMessage& message);

/// Decodes one ROS 1 message of `size` bytes. Returns the reason it is none (empty
/// when it is one): bytes that end within a field (named, with the offset), bytes
/// after the message (ROS 1 pads nothing: another type), a nanosecond field of 1e9 or
/// more.
std::string decodeRos1Imu(const std::uint8_t* data, std::size_t size, RosImuMessage& message);

}  // namespace imucal::io
