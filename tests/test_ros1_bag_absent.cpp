// A build without rosbag_storage: a ROS 1 bag, told by its first line, is refused with
// what to do, by the reader and by the list of a log's topics; other logs still read.
#include <QtTest>

#include "imucal/io/imu_log_file.h"
#include "imucal/io/ros1_bag.h"
#include "test_support.h"

using namespace imucal::io;

class TestRos1BagAbsent : public QObject {
  Q_OBJECT

 private:
  imucal::io::testing::FixtureFolder dir_;

 private slots:
  void refusesARos1Bag() {
    QVERIFY(dir_.isValid());
    const std::string bag = dir_.write(QStringLiteral("run.bag"), QByteArray("#ROSBAG V2.0\nE\x00\x00\x00", 17));
    QVERIFY(isRos1Bag(bag));
    const imucal::SensorSpec spec = imucal::SensorSpec::defaults();
    const char* reason = "a ROS 1 bag, and this build of imucal reads none: install librosbag-dev";
    IMUCAL_VERIFY_INPUT_ERROR(readImuLogFile(bag, spec, "/imu"), 0, "", reason);
    IMUCAL_VERIFY_INPUT_ERROR(imuLogTopics(bag), 0, "", "`rosbags-convert`");
    const std::string csv = dir_.write(QStringLiteral("run.csv"), "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n"
                                                                  "0,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n");
    QVERIFY(!isRos1Bag(csv));
    QVERIFY(imuLogTopics(csv).empty());
    QCOMPARE(readImuLogFile(csv, spec).samples.size(), std::size_t{2});
  }
};

QTEST_GUILESS_MAIN(TestRos1BagAbsent)
#include "test_ros1_bag_absent.moc"
