// decodeRos1Imu on bytes made by hand from ROS 1's serialization of sensor_msgs/Imu
// (little-endian, packed; header.frame_id as a uint32 length and its bytes): the values
// it keeps, and the field and byte it names where the bytes end early or run on. In
// every build: the decoder does not need rosbag_storage.
#include <QtTest>
#include <cstring>

#include "imucal/io/ros_imu_message.h"

using imucal::io::decodeRos1Imu;
using imucal::io::RosImuMessage;

namespace {

/// Appends `v`'s `size` bytes, least significant first.
void little(std::vector<std::uint8_t>& bytes, std::uint64_t v, int size) {
  for (int i = 0; i < size; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void float64(std::vector<std::uint8_t>& bytes, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, 8);
  little(bytes, bits, 8);
}

/// seq 7, stamp 1700000000.25 s, frame_id "ab"; angular_velocity (0.5, -1.25, 2),
/// linear_acceleration (0.125, -9.75, 3e-300); every other float64 -7.
std::vector<std::uint8_t> handMade(std::uint32_t nsecs = 250000000) {
  std::vector<std::uint8_t> b;
  little(b, 7, 4);
  little(b, 1700000000, 4);
  little(b, nsecs, 4);
  little(b, 2, 4);
  b.push_back('a');
  b.push_back('b');
  for (int i = 0; i < 13; ++i) float64(b, -7.0);  // orientation, its covariance
  for (double v : {0.5, -1.25, 2.0}) float64(b, v);
  for (int i = 0; i < 9; ++i) float64(b, -7.0);
  for (double v : {0.125, -9.75, 3e-300}) float64(b, v);
  for (int i = 0; i < 9; ++i) float64(b, -7.0);
  return b;
}

/// The size of handMade(): 18 bytes of header, 37 float64.
constexpr std::size_t kBytes = 18 + 37 * 8;

}  // namespace

class TestRos1ImuMessage : public QObject {
  Q_OBJECT

 private slots:
  void decodesTheRatesForcesAndStamp() {
    const std::vector<std::uint8_t> bytes = handMade();
    QCOMPARE(bytes.size(), kBytes);
    RosImuMessage m;
    QCOMPARE(QString::fromStdString(decodeRos1Imu(bytes.data(), bytes.size(), m)), QString());
    QCOMPARE(m.stampNs, std::int64_t{1700000000250000000});
    QCOMPARE(m.angularVelocity, Eigen::Vector3d(0.5, -1.25, 2.0));
    QCOMPARE(m.linearAcceleration, Eigen::Vector3d(0.125, -9.75, 3e-300));
  }

  void stampsPastTheInt32Seconds() {
    // ROS 1's secs is unsigned: 2^32 - 1 s is in 2106, not before 1970.
    std::vector<std::uint8_t> bytes = handMade();
    for (int i = 4; i < 8; ++i) bytes[i] = 0xff;
    RosImuMessage m;
    QVERIFY(decodeRos1Imu(bytes.data(), bytes.size(), m).empty());
    QCOMPARE(m.stampNs, std::int64_t{4294967295} * 1000000000 + 250000000);
  }

  void namesWhereItEnds_data() {
    QTest::addColumn<int>("size");
    QTest::addColumn<QString>("reason");
    QTest::newRow("empty") << 0 << "the message ends at byte 0, within header.seq (bytes 0 to 4)";
    QTest::newRow("in secs") << 6 << "the message ends at byte 6, within header.stamp.secs (bytes 4 to 8)";
    QTest::newRow("in nsecs") << 11 << "the message ends at byte 11, within header.stamp.nsecs (bytes 8 to 12)";
    QTest::newRow("in frame_id's length") << 13 << "the message ends at byte 13, within header.frame_id (bytes 12 to 16)";
    QTest::newRow("in frame_id") << 17 << "the message ends at byte 17, within header.frame_id (bytes 16 to 18)";
    QTest::newRow("in orientation") << 18 << "the message ends at byte 18, within orientation (bytes 18 to 26)";
    QTest::newRow("in angular_velocity") << 18 + 14 * 8 + 3
                                         << "the message ends at byte 133, within angular_velocity (bytes 130 to 138)";
    QTest::newRow("in linear_acceleration")
        << 18 + 25 * 8 << "the message ends at byte 218, within linear_acceleration (bytes 218 to 226)";
    QTest::newRow("a byte short") << int(kBytes) - 1
                                  << "the message ends at byte 313, within linear_acceleration_covariance (bytes 306 to 314)";
  }

  void namesWhereItEnds() {
    QFETCH(int, size);
    QFETCH(QString, reason);
    const std::vector<std::uint8_t> bytes = handMade();
    RosImuMessage m;
    m.stampNs = 42;
    QCOMPARE(QString::fromStdString(decodeRos1Imu(bytes.data(), static_cast<std::size_t>(size), m)),
             QStringLiteral("truncated: ") + reason);
    QCOMPARE(m.stampNs, std::int64_t{42});  // untouched
  }

  void refusesAFrameIdLongerThanTheMessage() {
    std::vector<std::uint8_t> bytes = handMade();
    for (int i = 12; i < 16; ++i) bytes[i] = 0xff;
    RosImuMessage m;
    QCOMPARE(QString::fromStdString(decodeRos1Imu(bytes.data(), bytes.size(), m)),
             QStringLiteral("truncated: the message ends at byte 314, within header.frame_id (bytes 16 to 4294967311)"));
  }

  void refusesBytesAfterTheMessage() {
    std::vector<std::uint8_t> bytes = handMade();
    bytes.push_back(0);
    RosImuMessage m;
    QCOMPARE(QString::fromStdString(decodeRos1Imu(bytes.data(), bytes.size(), m)),
             QStringLiteral("1 bytes after the message's end at byte 314: not a sensor_msgs Imu"));
  }

  void refusesNanosecondsOfASecond() {
    const std::vector<std::uint8_t> bytes = handMade(1000000000);
    RosImuMessage m;
    QCOMPARE(QString::fromStdString(decodeRos1Imu(bytes.data(), bytes.size(), m)),
             QStringLiteral("header.stamp.nsecs is 1000000000, not below 1e9"));
    QVERIFY(decodeRos1Imu(handMade(999999999).data(), kBytes, m).empty());
  }
};

QTEST_GUILESS_MAIN(TestRos1ImuMessage)
#include "test_ros1_imu_message.moc"
