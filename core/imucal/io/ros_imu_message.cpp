#include "imucal/io/ros_imu_message.h"

#include <cstring>

namespace imucal::io {

namespace {

constexpr std::size_t kEncapsulationBytes = 4;
constexpr std::uint32_t kNanosecondsPerSecond = 1000000000;

/// Reads CDR values in order from the bytes after the encapsulation header, each
/// aligned to its size from there; the first read past the end leaves a reason.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size, bool bigEndian)
      : data_(data), size_(size), at_(kEncapsulationBytes), bigEndian_(bigEndian) {}

  /// The next unsigned value of `bytes` bytes (4 or 8), named `field` in the reason.
  std::uint64_t unsignedValue(std::size_t bytes, const char* field) {
    align(bytes);
    if (!take(bytes, field)) return 0;
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      const std::size_t shift = 8 * (bigEndian_ ? bytes - 1 - i : i);
      value |= std::uint64_t(data_[at_ - bytes + i]) << shift;
    }
    return value;
  }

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

  /// A string's bytes after its length (which counts the NUL).
  void stringBytes(std::uint32_t length, const char* field) {
    if (!take(length, field) || length == 0) return;
    if (data_[at_ - 1] != 0 && problem_.empty()) problem_ = std::string(field) + " does not end with a NUL byte";
  }

  const std::string& problem() const { return problem_; }
  void fail(std::string reason) {
    if (problem_.empty()) problem_ = std::move(reason);
  }

 private:
  void align(std::size_t bytes) {
    const std::size_t offset = (at_ - kEncapsulationBytes) % bytes;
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
  bool bigEndian_;
  std::string problem_;
};

}  // namespace

std::string decodeRosImu(const std::uint8_t* data, std::size_t size, RosImuMessage& message) {
  if (size < kEncapsulationBytes)
    return "truncated: " + std::to_string(size) + " bytes, less than the 4 of the CDR encapsulation header";
  if (data[0] != 0x00 || data[1] > 0x01)
    return "not plain CDR: the encapsulation header starts with bytes " + std::to_string(data[0]) + " " +
           std::to_string(data[1]) + " (expected 0 1, little-endian, or 0 0, big-endian)";
  CdrReader in(data, size, data[1] == 0x00);
  const auto sec = static_cast<std::int32_t>(static_cast<std::uint32_t>(in.unsignedValue(4, "header.stamp.sec")));
  const auto nanosec = static_cast<std::uint32_t>(in.unsignedValue(4, "header.stamp.nanosec"));
  const auto frameIdLength = static_cast<std::uint32_t>(in.unsignedValue(4, "header.frame_id"));
  in.stringBytes(frameIdLength, "header.frame_id");
  in.skipFloat64s(4, "orientation");
  in.skipFloat64s(9, "orientation_covariance");
  const Eigen::Vector3d angularVelocity = in.vector3("angular_velocity");
  in.skipFloat64s(9, "angular_velocity_covariance");
  const Eigen::Vector3d linearAcceleration = in.vector3("linear_acceleration");
  in.skipFloat64s(9, "linear_acceleration_covariance");
  if (in.problem().empty() && nanosec >= kNanosecondsPerSecond)
    in.fail("header.stamp.nanosec is " + std::to_string(nanosec) + ", not below 1e9");
  if (!in.problem().empty()) return in.problem();
  message.stampNs = std::int64_t(sec) * kNanosecondsPerSecond + nanosec;
  message.angularVelocity = angularVelocity;
  message.linearAcceleration = linearAcceleration;
  return {};
}

}  // namespace imucal::io
