#include "imucal/io/ros_imu_message.h"

#include <cstring>

namespace imucal::io {

namespace {

constexpr std::size_t kEncapsulationBytes = 4;
constexpr std::uint32_t kNanosecondsPerSecond = 1000000000;

/// How a serialization lays its values out.
struct Layout {
  std::size_t start = 0;   ///< the first value's byte, the origin of the alignment
  bool aligned = false;    ///< each value at a multiple of its size from `start` (CDR)
  bool bigEndian = false;
};

/// Reads values in order; the first read past the end leaves a reason.
class MessageReader {
 public:
  MessageReader(const std::uint8_t* data, std::size_t size, Layout layout)
      : data_(data), size_(size), at_(layout.start), layout_(layout) {}

  /// The next unsigned value of `bytes` bytes (4 or 8), named `field` in the reason.
  std::uint64_t unsignedValue(std::size_t bytes, const char* field) {
    align(bytes);
    if (!take(bytes, field)) return 0;
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      const std::size_t shift = 8 * (layout_.bigEndian ? bytes - 1 - i : i);
      value |= std::uint64_t(data_[at_ - bytes + i]) << shift;
    }
    return value;
  }

  std::uint32_t uint32(const char* field) { return static_cast<std::uint32_t>(unsignedValue(4, field)); }

  double float64(const char* field) {
    const std::uint64_t bits = unsignedValue(8, field);
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  Eigen::Vector3d vector3(const char* field) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = float64(field);
    return v;
  }

  void skipFloat64s(int count, const char* field) {
    for (int i = 0; i < count; ++i) float64(field);
  }

  /// A string's bytes after its length; `withNul`: the length counts a NUL that ends
  /// them (CDR).
  void stringBytes(std::uint32_t length, const char* field, bool withNul) {
    if (!take(length, field) || !withNul || length == 0) return;
    if (data_[at_ - 1] != 0) fail(std::string(field) + " does not end with a NUL byte");
  }

  /// The bytes left after the values read.
  std::size_t rest() const { return at_ < size_ ? size_ - at_ : 0; }
  std::size_t at() const { return at_; }

  const std::string& problem() const { return problem_; }
  void fail(std::string reason) {
    if (problem_.empty()) problem_ = std::move(reason);
  }

 private:
  void align(std::size_t bytes) {
    if (!layout_.aligned) return;
    const std::size_t offset = (at_ - layout_.start) % bytes;
    if (offset != 0) at_ += bytes - offset;
  }

  /// Moves past `bytes` bytes; false (and the reason) where they are not all there.
  bool take(std::size_t bytes, const char* field) {
    if (!problem_.empty()) return false;
    if (at_ > size_ || size_ - at_ < bytes) {
      problem_ = "truncated: the message ends at byte " + std::to_string(size_) + ", within " + field +
                 " (bytes " + std::to_string(at_) + " to " + std::to_string(at_ + bytes) + ")";
      return false;
    }
    at_ += bytes;
    return true;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_;
  Layout layout_;
  std::string problem_;
};

/// header.stamp, read before frame_id.
struct Stamp {
  std::int64_t sec = 0;
  std::uint32_t nanosec = 0;
  const char* nanosecField = "";
};

/// The fields after header.frame_id, the same in both serializations: the message, or
/// the reason it is none. `exact`: bytes after them are refused.
std::string decodeBody(MessageReader& in, const Stamp& stamp, bool exact, RosImuMessage& message) {
  in.skipFloat64s(4, "orientation");
  in.skipFloat64s(9, "orientation_covariance");
  const Eigen::Vector3d angularVelocity = in.vector3("angular_velocity");
  in.skipFloat64s(9, "angular_velocity_covariance");
  const Eigen::Vector3d linearAcceleration = in.vector3("linear_acceleration");
  in.skipFloat64s(9, "linear_acceleration_covariance");
  if (in.problem().empty() && stamp.nanosec >= kNanosecondsPerSecond)
    in.fail(std::string(stamp.nanosecField) + " is " + std::to_string(stamp.nanosec) + ", not below 1e9");
  if (in.problem().empty() && exact && in.rest() != 0)
    in.fail(std::to_string(in.rest()) + " bytes after the message's end at byte " + std::to_string(in.at()) +
            ": not a sensor_msgs Imu");
  if (!in.problem().empty()) return in.problem();
  message.stampNs = stamp.sec * kNanosecondsPerSecond + stamp.nanosec;
  message.angularVelocity = angularVelocity;
  message.linearAcceleration = linearAcceleration;
  return {};
}

}  // namespace

std::string decodeRosImu(const std::uint8_t* data, std::size_t size, RosImuMessage& message) {
  if (size < kEncapsulationBytes)
    return "truncated: " + std::to_string(size) + " bytes, less than the 4 of the CDR encapsulation header";
  if (data[0] != 0x00 || data[1] > 0x01)
    return "not plain CDR: the encapsulation header starts with bytes " + std::to_string(data[0]) + " " +
           std::to_string(data[1]) + " (expected 0 1, little-endian, or 0 0, big-endian)";
  MessageReader in(data, size, {kEncapsulationBytes, true, data[1] == 0x00});
  const auto sec = static_cast<std::int32_t>(in.uint32("header.stamp.sec"));
  const std::uint32_t nanosec = in.uint32("header.stamp.nanosec");
  in.stringBytes(in.uint32("header.frame_id"), "header.frame_id", true);
  return decodeBody(in, {sec, nanosec, "header.stamp.nanosec"}, false, message);
}

std::string decodeRos1Imu(const std::uint8_t* data, std::size_t size, RosImuMessage& message) {
  MessageReader in(data, size, {0, false, false});
  in.uint32("header.seq");
  const std::uint32_t secs = in.uint32("header.stamp.secs");
  const std::uint32_t nsecs = in.uint32("header.stamp.nsecs");
  in.stringBytes(in.uint32("header.frame_id"), "header.frame_id", false);
  return decodeBody(in, {secs, nsecs, "header.stamp.nsecs"}, true, message);
}

}  // namespace imucal::io
