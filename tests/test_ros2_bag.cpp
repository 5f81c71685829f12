// ROS 2 bags (.db3) of sensor_msgs/msg/Imu: the test writes its own bags with rosbag2's
// SQLite schema and its own CDR encoding (from the OMG CDR rules, not from the reader),
// then checks that a bag reads as the CSV of the same samples does, that `imucal
// calibrate` gives the same result on both, and that bad bags are refused with the
// file, the message or the topic, and the reason.
#include <sqlite3.h>

#include <QDir>
#include <QFile>
#include <QtTest>
#include <array>
#include <cstring>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/imu_log_file.h"
#include "imucal/io/ros2_bag.h"
#include "bag_test_support.h"
#include "test_support.h"

using imucal::ImuSample;
using imucal::SensorSpec;
using namespace imucal::io;
using namespace imucal::io::testing;

namespace {

/// A little-endian CDR message: the encapsulation header 00 01 00 00, then each value
/// at an offset from the end of that header that is a multiple of its size.
class CdrWriter {
 public:
  CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}

  void int32(std::int32_t v) { put(&v, 4); }
  void uint32(std::uint32_t v) { put(&v, 4); }
  void float64(double v) { put(&v, 8); }
  void string(const std::string& s) {
    uint32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void put(const void* value, std::size_t size) {  // this machine is little-endian, as CI's
    while ((bytes_.size() - 4) % size != 0) bytes_.push_back(0);
    const auto* p = static_cast<const std::uint8_t*>(value);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  std::vector<std::uint8_t> bytes_;
};

/// A sensor_msgs/msg/Imu of `sample` stamped `stampNs`, its orientation and covariances
/// filled with values that a reader must not take for the rates.
std::vector<std::uint8_t> imuMessage(const ImuSample& sample, std::int64_t stampNs, const std::string& frame) {
  CdrWriter w;
  w.int32(static_cast<std::int32_t>(stampNs / 1000000000));
  w.uint32(static_cast<std::uint32_t>(stampNs % 1000000000));
  w.string(frame);
  for (double q : {0.1, 0.2, 0.3, 0.9}) w.float64(q);
  for (int i = 0; i < 9; ++i) w.float64(-1.0);
  for (int i = 0; i < 3; ++i) w.float64(sample.gyro(i));
  for (int i = 0; i < 9; ++i) w.float64(1e-4 * (i + 1));
  for (int i = 0; i < 3; ++i) w.float64(sample.accel(i));
  for (int i = 0; i < 9; ++i) w.float64(2e-3 * (i + 1));
  return w.bytes();
}

/// A bag as rosbag2's SQLite storage writes it.
class BagWriter {
 public:
  /// `newSchema`: with the schema and metadata tables of newer rosbag2 versions.
  BagWriter(const std::string& path, bool newSchema) {
    QFile::remove(QString::fromStdString(path));
    sqlite3_open(path.c_str(), &db_);
    exec("CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
         "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL)");
    exec("CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
         "data BLOB NOT NULL)");
    if (newSchema) {
      exec("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL)");
      exec("INSERT INTO schema VALUES(3, 'humble')");
      exec("CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL)");
    }
  }
  ~BagWriter() { sqlite3_close(db_); }

  int topic(const std::string& name, const std::string& type) {
    exec("INSERT INTO topics(name, type, serialization_format, offered_qos_profiles) VALUES('" + name + "', '" + type +
         "', 'cdr', '')");
    return static_cast<int>(sqlite3_last_insert_rowid(db_));
  }

  void message(int topic, std::int64_t receivedNs, const std::vector<std::uint8_t>& data) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(db_, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?1, ?2, ?3)", -1, &s, nullptr);
    sqlite3_bind_int(s, 1, topic);
    sqlite3_bind_int64(s, 2, receivedNs);
    sqlite3_bind_blob(s, 3, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
    ok_ = ok_ && sqlite3_step(s) == SQLITE_DONE;
    sqlite3_finalize(s);
  }

  /// The samples on `topic`, stamped from `startNs`, received 1-3 ms after their stamps.
  void messages(int topic, const std::vector<ImuSample>& samples, std::int64_t startNs) {
    exec("BEGIN");
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const std::int64_t stamp = startNs + std::llround(samples[k].t * 1e9);
      message(topic, stamp + 1000000 + static_cast<std::int64_t>(k % 3) * 1000000, imuMessage(samples[k], stamp, "imu_link"));
    }
    exec("COMMIT");
  }

  bool ok() const { return ok_; }

 private:
  void exec(const std::string& sql) { ok_ = ok_ && sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK; }
  sqlite3* db_ = nullptr;
  bool ok_ = true;
};

constexpr std::int64_t kStartNs = 1700000000123456789;
const std::string kImuType = "sensor_msgs/msg/Imu";

}  // namespace

class TestRos2Bag : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;
  SensorSpec spec_ = SensorSpec::defaults();

  std::string bagOf(const QString& name, const std::vector<ImuSample>& samples, bool newSchema = false) {
    const std::string path = dir_.path(name);
    BagWriter bag(path, newSchema);
    bag.topic("/tf", "tf2_msgs/msg/TFMessage");
    bag.messages(bag.topic("/imu/data_raw", kImuType), samples, kStartNs);
    return bag.ok() ? path : std::string();
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    spec_.sampleRate = 400.0;
  }

  void readsAsItsCsvDoes_data() {
    QTest::addColumn<bool>("newSchema");
    QTest::newRow("rosbag2 tables of Foxy") << false;
    QTest::newRow("with schema and metadata") << true;
  }

  void readsAsItsCsvDoes() {
    QFETCH(bool, newSchema);
    const std::vector<ImuSample> samples = randomSamples(2000, 25);
    const std::string bag = bagOf(QStringLiteral("same.db3"), samples, newSchema);
    QVERIFY(!bag.empty());
    const std::string csv = dir_.path(QStringLiteral("same.csv"));
    writeImuLog(csv, samples, {});
    QVERIFY(isRos2Bag(bag) && !isRos2Bag(csv));
    const ImuLog fromBag = readImuLogFile(bag, spec_);  // the one Imu topic, without naming it
    const ImuLog fromCsv = readImuLogFile(csv, spec_);
    QCOMPARE(fromBag.samples.size(), fromCsv.samples.size());
    const double worst = largestDifference(fromBag.samples, fromCsv.samples);
    qInfo("largest difference between the bag's samples and the CSV's: %.3g", worst);
    QVERIFY(worst <= 1e-12);
    QCOMPARE(fromBag.sampleRate, fromCsv.sampleRate);
    QVERIFY(fromBag.warnings.empty());
    QCOMPARE(fromBag.comments.size(), std::size_t{1});
    QVERIFY2(QString::fromStdString(fromBag.comments[0]).contains(QStringLiteral("1700000000.123456789")),
             fromBag.comments[0].c_str());
  }

  void takesHeaderStampsNotReceiveTimes() {
    // Messages received in bursts (the receive times of a message and the next equal, or
    // later than the next stamp): the samples keep the sensor's stamps.
    const std::vector<ImuSample> samples = randomSamples(10, 25);
    const std::string path = dir_.path(QStringLiteral("bursts.db3"));
    {
      BagWriter bag(path, false);
      const int topic = bag.topic("/imu", kImuType);
      for (std::size_t k = 0; k < samples.size(); ++k)
        bag.message(topic, kStartNs + static_cast<std::int64_t>(k / 5) * 20000000,
                    imuMessage(samples[k], kStartNs + static_cast<std::int64_t>(k) * 2500000, ""));
      QVERIFY(bag.ok());
    }
    const ImuLog log = readRos2Bag(path, spec_, "/imu");
    QCOMPARE(log.samples.size(), samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) QCOMPARE(log.samples[k].t, static_cast<double>(k) * 2500000 / 1e9);
    QCOMPARE(log.sampleRate, 400.0);
  }

  void readsABagsFolder() {
    QDir(QString::fromStdString(dir_.path(QString()))).mkpath(QStringLiteral("rosbag2_folder"));
    const std::string bag = bagOf(QStringLiteral("rosbag2_folder/rosbag2_folder_0.db3"), randomSamples(50, 25));
    QVERIFY(!bag.empty());
    const std::string folder = dir_.path(QStringLiteral("rosbag2_folder"));
    QFile yaml(QString::fromStdString(folder + "/metadata.yaml"));
    QVERIFY(yaml.open(QIODevice::WriteOnly));
    yaml.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n");
    yaml.close();
    QVERIFY(isRos2Bag(folder));
    QCOMPARE(readImuLogFile(folder, spec_).samples.size(), std::size_t{50});
  }

  void choosesTheTopic() {
    const std::string path = dir_.path(QStringLiteral("two.db3"));
    {
      BagWriter bag(path, true);
      bag.messages(bag.topic("/imu/left", kImuType), randomSamples(20, 25), kStartNs);
      bag.messages(bag.topic("/imu/right", kImuType), randomSamples(30, 25), kStartNs);
      bag.topic("/camera/image", "sensor_msgs/msg/Image");
      QVERIFY(bag.ok());
    }
    QCOMPARE(bagImuTopics(path).size(), std::size_t{2});
    QCOMPARE(readImuLogFile(path, spec_, "/imu/right").samples.size(), std::size_t{30});
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_), 0, "topic",
                              "choose one with --topic: the bag's sensor_msgs/msg/Imu topics: /imu/left, /imu/right");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_, "/imu"), 0, "topic",
                              "no topic /imu in the bag; the bag's sensor_msgs/msg/Imu topics: /imu/left, /imu/right");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(path, spec_, "/camera/image"), 0, "topic",
                              "/camera/image holds sensor_msgs/msg/Image, not sensor_msgs/msg/Imu");
  }

  void rejectsBadBags() {
    const std::vector<ImuSample> samples = randomSamples(5, 25);
    const std::string noImu = dir_.path(QStringLiteral("no-imu.db3"));
    {
      BagWriter bag(noImu, false);
      bag.topic("/tf", "tf2_msgs/msg/TFMessage");
      QVERIFY(bag.ok());
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(noImu, spec_), 0, "topic",
                              "no sensor_msgs/msg/Imu topic; the bag's topics: /tf (tf2_msgs/msg/TFMessage)");

    const std::string truncated = dir_.path(QStringLiteral("truncated.db3"));
    {
      BagWriter bag(truncated, false);
      const int topic = bag.topic("/imu", kImuType);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        std::vector<std::uint8_t> data = imuMessage(samples[k], kStartNs + static_cast<std::int64_t>(k) * 2500000, "imu");
        if (k == 2) data.resize(200);  // within angular_velocity_covariance
        bag.message(topic, kStartNs + static_cast<std::int64_t>(k) * 2500000, data);
      }
      QVERIFY(bag.ok());
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(truncated, spec_), 0, "message 3 of /imu",
                              "truncated: the message ends at byte 200, within angular_velocity_covariance");

    const std::string backward = dir_.path(QStringLiteral("backward.db3"));
    {
      BagWriter bag(backward, false);
      const int topic = bag.topic("/imu", kImuType);
      const std::array<std::int64_t, 4> stamps = {0, 1, 3, 2};  // received in this order
      for (std::size_t i = 0; i < stamps.size(); ++i)
        bag.message(topic, kStartNs + static_cast<std::int64_t>(i), imuMessage(samples[0], kStartNs + stamps[i] * 2500000, ""));
      QVERIFY(bag.ok());
    }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(backward, spec_), 0, "message 4 of /imu",
                              "header.stamp: timestamp goes backward: 0.005 s after 0.0075 s on message 3");

    const std::string csv = dir_.write(QStringLiteral("not-a-bag.csv"), "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n");
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(csv, spec_, "/imu"), 0, "topic", "a topic chooses the messages of a ROS bag");
    const std::string empty = dir_.path(QStringLiteral("empty.db3"));
    { BagWriter bag(empty, false); }
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(empty, spec_), 0, "topic", "no sensor_msgs/msg/Imu topic; the bag's topics: none");
  }

  void calibratesAsItsCsvDoes() {
    // `imucal calibrate` on a simulated session's log and on a bag of the same samples.
    const QString csv = QString::fromStdString(dir_.path(QStringLiteral("session.csv")));
    const std::vector<ImuSample> samples =
        simulatedSession(csv, QString::fromStdString(dir_.path(QStringLiteral("truth.json"))));
    QVERIFY(!samples.empty());
    const QString bag = QString::fromStdString(bagOf(QStringLiteral("session.db3"), samples, true));
    QVERIFY(!bag.isEmpty());
    QString err;
    const auto [moved, sigmas] = calibrationDifference(csv, bag, QStringLiteral("/imu/data_raw"), err);
    QVERIFY2(moved >= 0.0, qPrintable(err));
    qInfo("the bag's result differs from the CSV's by %.3g sigma at most, its sigmas by %.3g of themselves", moved, sigmas);
    QVERIFY(moved < 1e-9);
    QVERIFY(sigmas < 1e-9);
    QCOMPARE(runImucal({QStringLiteral("inspect"), QStringLiteral("--spec"), sessionPreset(), QStringLiteral("--log"), bag,
                        QStringLiteral("--topic"), QStringLiteral("/tf")},
                       &err),
             2);
    QVERIFY2(err.contains(QStringLiteral("topic: /tf holds tf2_msgs/msg/TFMessage")), qPrintable(err));
  }
};

QTEST_GUILESS_MAIN(TestRos2Bag)
#include "test_ros2_bag.moc"
