// ROS 1 bags (.bag) of sensor_msgs/Imu: the test writes its own bags with rosbag::Bag
// (uncompressed, bz2, lz4), each message's bytes from its own encoder of ROS 1's
// serialization (wiki.ros.org/roscpp/Overview/MessagesSerializationAndAdaptingTypes:
// little-endian, packed, strings as a uint32 length and the bytes), not from the
// reader's decoder. It checks that a bag reads as the CSV of the same samples does,
// that `imucal calibrate` gives the same result on both, and that bad bags are refused
// with the file, the message or the topic, and the reason.
#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>

#include <QFile>
#include <QFileInfo>
#include <QtTest>
#include <array>
#include <cstring>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/imu_log_file.h"
#include "imucal/io/ros1_bag.h"
#include "imucal/io/ros2_bag.h"
#include "bag_test_support.h"
#include "test_support.h"

using imucal::ImuSample;
using imucal::SensorSpec;
using namespace imucal::io;
using namespace imucal::io::testing;

namespace {

/// A message as bytes already serialized, with the type and MD5 sum its connection
/// gives: what rosbag::Bag::write needs of a message, without sensor_msgs' headers.
struct RawMessage {
  std::vector<std::uint8_t> bytes;
  std::string type = "sensor_msgs/Imu";
  std::string md5 = "6a62c6daae103f4ff57a132d6f95cec2";
};

}  // namespace

namespace ros::message_traits {
template <>
struct MD5Sum<RawMessage> {
  static const char* value(const RawMessage& m) { return m.md5.c_str(); }
};
template <>
struct DataType<RawMessage> {
  static const char* value(const RawMessage& m) { return m.type.c_str(); }
};
template <>
struct Definition<RawMessage> {
  static const char* value(const RawMessage&) { return "# written by test_ros1_bag\n"; }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<RawMessage> {
  template <typename Stream>
  static void write(Stream& stream, const RawMessage& m) {
    if (!m.bytes.empty()) std::memcpy(stream.advance(static_cast<std::uint32_t>(m.bytes.size())), m.bytes.data(), m.bytes.size());
  }
  static std::uint32_t serializedLength(const RawMessage& m) { return static_cast<std::uint32_t>(m.bytes.size()); }
};
}  // namespace ros::serialization

namespace {

/// ROS 1's serialization: each value little-endian, one after the other.
class Ros1Writer {
 public:
  void uint32(std::uint32_t v) { little(v, 4); }
  void float64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, 8);
    little(bits, 8);
  }
  void string(const std::string& s) {
    uint32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void little(std::uint64_t v, int size) {
    for (int i = 0; i < size; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

/// A sensor_msgs/Imu of `sample` stamped `stampNs`, its orientation and covariances
/// filled with values that a reader must not take for the rates.
RawMessage imuMessage(const ImuSample& sample, std::int64_t stampNs, const std::string& frame, std::uint32_t seq = 0) {
  Ros1Writer w;
  w.uint32(seq);
  w.uint32(static_cast<std::uint32_t>(stampNs / 1000000000));
  w.uint32(static_cast<std::uint32_t>(stampNs % 1000000000));
  w.string(frame);
  for (double q : {0.1, 0.2, 0.3, 0.9}) w.float64(q);
  for (int i = 0; i < 9; ++i) w.float64(-1.0);
  for (int i = 0; i < 3; ++i) w.float64(sample.gyro(i));
  for (int i = 0; i < 9; ++i) w.float64(1e-4 * (i + 1));
  for (int i = 0; i < 3; ++i) w.float64(sample.accel(i));
  for (int i = 0; i < 9; ++i) w.float64(2e-3 * (i + 1));
  return {w.bytes()};
}

ros::Time rosTime(std::int64_t ns) {
  return ros::Time(static_cast<std::uint32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000));
}

constexpr std::int64_t kStartNs = 1700000000123456789;

/// The samples on `topic`, stamped from kStartNs, received 1-3 ms after their stamps.
void writeSamples(rosbag::Bag& bag, const std::string& topic, const std::vector<ImuSample>& samples) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::int64_t stamp = kStartNs + std::llround(samples[k].t * 1e9);
    bag.write(topic, rosTime(stamp + 1000000 + static_cast<std::int64_t>(k % 3) * 1000000),
              imuMessage(samples[k], stamp, "imu_link", static_cast<std::uint32_t>(k)));
  }
}

}  // namespace

class TestRos1Bag : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;
  SensorSpec spec_ = SensorSpec::defaults();

  /// A bag of `samples` on /imu/data_raw beside a /tf topic.
  std::string bagOf(const QString& name, const std::vector<ImuSample>& samples,
                    rosbag::compression::CompressionType compression = rosbag::compression::Uncompressed) {
    const std::string path = dir_.path(name);
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.setCompression(compression);
    bag.write("/tf", rosTime(kStartNs), RawMessage{{0, 0, 0, 0}, "tf2_msgs/TFMessage", "94810edda583a504dfda3829e70d7eec"});
    writeSamples(bag, "/imu/data_raw", samples);
    return path;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    spec_.sampleRate = 400.0;
  }

  void readsAsItsCsvDoes_data() {
    QTest::addColumn<int>("compression");
    QTest::newRow("uncompressed") << int(rosbag::compression::Uncompressed);
    QTest::newRow("bz2") << int(rosbag::compression::BZ2);
    QTest::newRow("lz4") << int(rosbag::compression::LZ4);
  }

  void readsAsItsCsvDoes() {
    QFETCH(int, compression);
    const std::vector<ImuSample> samples = randomSamples(2000, 26);
    const std::string bag = bagOf(QStringLiteral("same-%1.bag").arg(compression), samples,
                                  static_cast<rosbag::compression::CompressionType>(compression));
    const std::string csv = dir_.path(QStringLiteral("same.csv"));
    writeImuLog(csv, samples, {});
    QVERIFY(isRos1Bag(bag) && !isRos1Bag(csv) && !isRos2Bag(bag));
    if (compression != rosbag::compression::Uncompressed) {
      // The covariances repeat in every message: a compressed bag is smaller.
      const qint64 plain = QFileInfo(QString::fromStdString(bagOf(QStringLiteral("plain.bag"), samples))).size();
      const qint64 size = QFileInfo(QString::fromStdString(bag)).size();
      qInfo("the compressed bag holds %lld bytes, the uncompressed %lld", static_cast<long long>(size),
            static_cast<long long>(plain));
      QVERIFY(size < plain * 3 / 4);
    }
    const ImuLog fromBag = readImuLogFile(bag, spec_);  // the one Imu topic, without naming it
    const ImuLog fromCsv = readImuLogFile(csv, spec_);
    QCOMPARE(fromBag.samples.size(), samples.size());
    QCOMPARE(fromBag.samples.size(), fromCsv.samples.size());
    const double worst = largestDifference(fromBag.samples, fromCsv.samples);
    qInfo("largest difference between the bag's samples and the CSV's: %.3g", worst);
    QVERIFY(worst <= 1e-15);
    QCOMPARE(fromBag.sampleRate, fromCsv.sampleRate);
    QVERIFY(fromBag.warnings.empty());
    QCOMPARE(fromBag.comments.size(), std::size_t{1});
    const QString comment = QString::fromStdString(fromBag.comments[0]);
    QVERIFY2(comment.contains(QStringLiteral("ROS 1 bag, topic /imu/data_raw (sensor_msgs/Imu)")) &&
                 comment.contains(QStringLiteral("1700000000.123456789")),
             fromBag.comments[0].c_str());
  }

  void takesHeaderStampsNotReceiveTimes() {
    // Messages received in bursts (five at one receive time): the samples keep the
    // sensor's stamps.
    const std::vector<ImuSample> samples = randomSamples(10, 26);
    const std::string path = dir_.path(QStringLiteral("bursts.bag"));
    {
      rosbag::Bag bag(path, rosbag::bagmode::Write);
      for (std::size_t k = 0; k < samples.size(); ++k)
        bag.write("/imu", rosTime(kStartNs + static_cast<std::int64_t>(k / 5) * 20000000),
                  imuMessage(samples[k], kStartNs + static_cast<std::int64_t>(k) * 2500000, ""));
    }
    const ImuLog log = readRos1Bag(path, spec_, "/imu");
    QCOMPARE(log.samples.size(), samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) QCOMPARE(log.samples[k].t, static_cast<double>(k) * 2500000 / 1e9);
    QCOMPARE(log.sampleRate, 400.0);
  }

  void choosesTheTopic() {
    const std::string path = dir_.path(QStringLiteral("two.bag"));
    {
      rosbag::Bag bag(path, rosbag::bagmode::Write);
      writeSamples(bag, "/imu/left", randomSamples(20, 26));
      writeSamples(bag, "/imu/right", randomSamples(30, 26));
      bag.write("/camera/image", rosTime(kStartNs), RawMessage{{}, "sensor_msgs/Image", "060021388200f6f0f447d0fcd9c64743"});
    }
    const std::vector<BagTopic> topics = imuLogTopics(path);
    QCOMPARE(topics.size(), std::size_t{2});
    QCOMPARE(topics[1].name, std::string("/imu/right"));
    QCOMPARE(topics[1].type, std::string("sensor_msgs/Imu"));
    QCOMPARE(readImuLogFile(path, spec_, "/imu/right").samples.size(), std::size_t{30});
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_), 0, "topic",
                              "choose one with --topic: the bag's sensor_msgs/Imu topics: /imu/left, /imu/right");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_, "/imu"), 0, "topic",
                              "no topic /imu in the bag; the bag's sensor_msgs/Imu topics: /imu/left, /imu/right");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_, "/camera/image"), 0, "topic",
                              "/camera/image holds sensor_msgs/Image, not sensor_msgs/Imu");
  }

  void rejectsBadBags() {
    const std::vector<ImuSample> samples = randomSamples(5, 26);
    const std::string noImu = dir_.path(QStringLiteral("no-imu.bag"));
    {
      rosbag::Bag bag(noImu, rosbag::bagmode::Write);
      bag.write("/tf", rosTime(kStartNs), RawMessage{{0, 0, 0, 0}, "tf2_msgs/TFMessage", "94810edda583a504dfda3829e70d7eec"});
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(noImu, spec_), 0, "topic",
                              "no sensor_msgs/Imu topic; the bag's topics: /tf (tf2_msgs/TFMessage)");

    // 4 + 4 + 4 + 4 + 3 bytes of header ("imu"), 13 float64 to angular_velocity at 123,
    // its 3 to 147, then angular_velocity_covariance: its 7th value spans bytes 195 to 203.
    const std::string truncated = dir_.path(QStringLiteral("truncated.bag"));
    {
      rosbag::Bag bag(truncated, rosbag::bagmode::Write);
      bag.setCompression(rosbag::compression::BZ2);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        RawMessage m = imuMessage(samples[k], kStartNs + static_cast<std::int64_t>(k) * 2500000, "imu");
        if (k == 2) m.bytes.resize(200);
        bag.write("/imu", rosTime(kStartNs + static_cast<std::int64_t>(k) * 2500000), m);
      }
    }
    IMUCAL_VERIFY_INPUT_ERROR(
        readImuLogFile(truncated, spec_), 0, "message 3 of /imu",
        "truncated: the message ends at byte 200, within angular_velocity_covariance (bytes 195 to 203)");

    const std::string backward = dir_.path(QStringLiteral("backward.bag"));
    {
      rosbag::Bag bag(backward, rosbag::bagmode::Write);
      const std::array<std::int64_t, 4> stamps = {0, 1, 3, 2};  // received in this order
      for (std::size_t i = 0; i < stamps.size(); ++i)
        bag.write("/imu", rosTime(kStartNs + static_cast<std::int64_t>(i)),
                  imuMessage(samples[0], kStartNs + stamps[i] * 2500000, ""));
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(backward, spec_), 0, "message 4 of /imu",
                              "header.stamp: timestamp goes backward: 0.005 s after 0.0075 s on message 3");

    const std::string otherDefinition = dir_.path(QStringLiteral("other-md5.bag"));
    {
      rosbag::Bag bag(otherDefinition, rosbag::bagmode::Write);
      RawMessage m = imuMessage(samples[0], kStartNs, "");
      m.md5 = "0123456789abcdef0123456789abcdef";
      bag.write("/imu", rosTime(kStartNs), m);
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(otherDefinition, spec_), 0, "topic",
                              "/imu's sensor_msgs/Imu has MD5 sum 0123456789abcdef0123456789abcdef, not "
                              "6a62c6daae103f4ff57a132d6f95cec2");

    // rosbag's own exceptions, as InputError naming the file.
    const std::string damaged = dir_.write(QStringLiteral("damaged.bag"), QByteArray("#ROSBAG V2.0\n\x05\x00\x00\x00op=", 20));
    QVERIFY(isRos1Bag(damaged));
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(damaged, spec_), 0, "", "not a ROS 1 bag, or a damaged one: rosbag: ");
    IMUCAL_VERIFY_INPUT_ERROR(imuLogTopics(damaged), 0, "", "not a ROS 1 bag, or a damaged one: rosbag: ");
  }

  void calibratesAsItsCsvDoes() {
    // `imucal calibrate` on a simulated session's log and on a bag of the same samples.
    const QString csv = QString::fromStdString(dir_.path(QStringLiteral("session.csv")));
    const std::vector<ImuSample> samples =
        simulatedSession(csv, QString::fromStdString(dir_.path(QStringLiteral("truth.json"))));
    QVERIFY(!samples.empty());
    const QString bag = QString::fromStdString(bagOf(QStringLiteral("session.bag"), samples, rosbag::compression::BZ2));
    QString err;
    const auto [moved, sigmas] = calibrationDifference(csv, bag, QStringLiteral("/imu/data_raw"), err);
    QVERIFY2(moved >= 0.0, qPrintable(err));
    qInfo("the bag's result differs from the CSV's by %.3g sigma at most, its sigmas by %.3g of themselves", moved, sigmas);
    QVERIFY(moved < 1e-9);
    QVERIFY(sigmas < 1e-9);
    QCOMPARE(runImucal({QStringLiteral("inspect"), QStringLiteral("--spec"), sessionPreset(), QStringLiteral("--log"), bag,
                        QStringLiteral("--topic"), QStringLiteral("/imu")},
                       &err),
             2);
    QVERIFY2(err.contains(QStringLiteral("no topic /imu in the bag; the bag's sensor_msgs/Imu topics: /imu/data_raw")),
             qPrintable(err));
  }
};

QTEST_GUILESS_MAIN(TestRos1Bag)
#include "test_ros1_bag.moc"
