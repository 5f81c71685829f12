#include "imucal/io/ros2_bag.h"

#include <sqlite3.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <array>
#include <charconv>
#include <cmath>
#include <memory>

#include "imucal/io/imu_log_checks.h"
#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/ros_imu_message.h"

namespace imucal::io {

namespace {

/// The first bytes of every SQLite 3 database file.
constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};

struct DatabaseCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StatementFinalizer {
  void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
};
using Database = std::unique_ptr<sqlite3, DatabaseCloser>;
using Statement = std::unique_ptr<sqlite3_stmt, StatementFinalizer>;

std::string columnText(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}

/// "/imu (sensor_msgs/msg/Imu), /tf (tf2_msgs/msg/TFMessage)", or "none".
std::string listOf(const std::vector<BagTopic>& topics, bool withTypes) {
  std::string list;
  for (const BagTopic& t : topics)
    list += (list.empty() ? "" : ", ") + t.name + (withTypes ? " (" + t.type + ")" : "");
  return list.empty() ? "none" : list;
}

/// The bag's database: `path` itself, or in a bag's folder its one .db3 file.
std::string databaseOf(const std::string& path) {
  const QFileInfo info(QString::fromStdString(path));
  if (!info.isDir()) return path;
  const QStringList files = QDir(info.filePath()).entryList({QStringLiteral("*.db3")}, QDir::Files, QDir::Name);
  if (files.size() != 1)
    throw InputError(path, 0, "",
                     files.isEmpty() ? "a folder without a .db3 file: not a ROS 2 bag in SQLite storage (an MCAP "
                                       "bag can be converted with `ros2 bag convert`)"
                                     : "a bag split into " + std::to_string(files.size()) +
                                           " .db3 files: give one of them");
  return QDir(info.filePath()).filePath(files.front()).toStdString();
}

/// An open bag and what its queries share.
class Bag {
 public:
  explicit Bag(const std::string& path) : path_(path), file_(databaseOf(path)) {
    sqlite3* db = nullptr;
    const int status = sqlite3_open_v2(file_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    db_.reset(db);
    if (status != SQLITE_OK) fail("", "cannot open as a ROS 2 bag: " + std::string(sqlite3_errstr(status)));
    Statement topics = prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id");
    for (int step = 0; (step = sqlite3_step(topics.get())) != SQLITE_DONE;) {
      if (step != SQLITE_ROW) failQuery("topics");
      topics_.push_back({sqlite3_column_int64(topics.get(), 0), {columnText(topics.get(), 1), columnText(topics.get(), 2)},
                         columnText(topics.get(), 3)});
    }
  }

  std::vector<BagTopic> imuTopics() const {
    std::vector<BagTopic> imu;
    for (const Topic& t : topics_)
      if (t.topic.type == kRosImuType) imu.push_back(t.topic);
    return imu;
  }

  /// The topic to read: `name`, or the one Imu topic where `name` is empty.
  const BagTopic& choose(const std::string& name) {
    const std::vector<BagTopic> imu = imuTopics();
    const std::string imuList = "the bag's " + std::string(kRosImuType) + " topics: " + listOf(imu, false);
    if (imu.empty()) fail("topic", "no " + std::string(kRosImuType) + " topic; the bag's topics: " + allTopics());
    if (name.empty() && imu.size() > 1) fail("topic", "choose one with --topic: " + imuList);
    const std::string& wanted = name.empty() ? imu.front().name : name;
    for (const Topic& t : topics_) {
      if (t.topic.name != wanted) continue;
      if (t.topic.type != kRosImuType) fail("topic", wanted + " holds " + t.topic.type + ", not " + kRosImuType + "; " + imuList);
      if (t.format != "cdr") fail("topic", wanted + " is serialized as '" + t.format + "', not cdr");
      chosen_ = &t;
      return t.topic;
    }
    fail("topic", "no topic " + wanted + " in the bag; " + imuList);
  }

  ImuLog read(const SensorSpec& spec) {
    ImuLog log;
    log.file = path_;
    LogPlaces places{"message", "in this message", {}};
    Statement messages = prepare("SELECT data FROM messages WHERE topic_id = ?1 ORDER BY timestamp, id");
    sqlite3_bind_int64(messages.get(), 1, chosen_->id);
    std::int64_t firstStamp = 0;
    for (int step = 0, number = 1; (step = sqlite3_step(messages.get())) != SQLITE_DONE; ++number) {
      if (step != SQLITE_ROW) failQuery("messages");
      const std::string where = "message " + std::to_string(number) + " of " + chosen_->topic.name;
      const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(messages.get(), 0));
      const auto size = static_cast<std::size_t>(sqlite3_column_bytes(messages.get(), 0));
      if (size > limits::kBagMessageBytes)
        fail(where, std::to_string(size) + " bytes, more than the limit of " + std::to_string(limits::kBagMessageBytes));
      RosImuMessage message;
      const std::string problem = decodeRosImu(data, data ? size : 0, message);
      if (!problem.empty()) fail(where, problem);
      requireWithinLimits(message.angularVelocity, LogQuantity::Gyro, "angular_velocity", where);
      requireWithinLimits(message.linearAcceleration, LogQuantity::Accel, "linear_acceleration", where);
      if (log.samples.empty()) firstStamp = message.stampNs;
      // An exact number of ns divided once: the same double as the stamp written in decimal seconds.
      const double t = static_cast<double>(message.stampNs - firstStamp) / 1e9;
      if (!log.samples.empty()) {
        const std::string order = orderProblem(t, log.samples.back().t, places.of(log.samples.size() - 1), false);
        if (!order.empty()) fail(where, "header.stamp: " + order);
      }
      log.samples.push_back({t, message.angularVelocity, message.linearAcceleration});
      places.numbers.push_back(number);
    }
    if (log.samples.empty()) fail("topic", chosen_->topic.name + " holds no messages");
    log.comments.push_back("ROS 2 bag, topic " + chosen_->topic.name + " (" + kRosImuType + "), time from its header stamps, "
                           "the first at " + stampText(firstStamp) + " s; covariances ignored");
    log.sampleRate = rateFromSteps(log.samples, spec.sampleRate);
    const std::string rate = rateProblem(log.sampleRate);
    if (!rate.empty()) fail("header.stamp", rate);
    const std::string unit = accelUnitProblem(log.samples, "m_s2", "sensor_msgs/msg/Imu");
    if (!unit.empty()) fail("linear_acceleration", unit);
    warnGapsAndSaturation(log, places, spec);
    return log;
  }

 private:
  struct Topic {
    sqlite3_int64 id = 0;
    BagTopic topic;
    std::string format;
  };

  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw InputError(path_, 0, field, reason);
  }

  [[noreturn]] void failQuery(const std::string& table) const {
    fail("", "not a ROS 2 bag, or a damaged one: reading its " + table + " table: " + sqlite3_errmsg(db_.get()));
  }

  Statement prepare(const char* sql) const {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql, -1, &statement, nullptr) != SQLITE_OK)
      fail("", std::string("not a ROS 2 bag (rosbag2's SQLite storage): ") + sqlite3_errmsg(db_.get()));
    return Statement(statement);
  }

  std::string allTopics() const {
    std::vector<BagTopic> all;
    for (const Topic& t : topics_) all.push_back(t.topic);
    return listOf(all, true);
  }

  /// Each value finite and within the limits of a log's values.
  void requireWithinLimits(const Eigen::Vector3d& v, LogQuantity quantity, const std::string& field,
                           const std::string& where) const {
    const auto [limit, unit] = valueLimit(quantity);
    for (int i = 0; i < 3; ++i) {
      const std::string name = field + "." + "xyz"[i];
      if (!std::isfinite(v(i))) fail(where, name + ": not a finite number");
      if (std::abs(v(i)) > limit) fail(where, name + ": out of range: the value " + limits::between(-limit, limit, unit));
    }
  }

  /// "1700000000.000250000"
  static std::string stampText(std::int64_t ns) {
    const std::uint64_t magnitude = ns < 0 ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
    std::array<char, 16> digits{};
    std::to_chars(digits.data(), digits.data() + digits.size(), 1000000000 + magnitude % 1000000000);
    return (ns < 0 ? "-" : "") + std::to_string(magnitude / 1000000000) + "." + std::string(digits.data() + 1, 9);
  }

  std::string path_;
  std::string file_;
  Database db_;
  std::vector<Topic> topics_;
  const Topic* chosen_ = nullptr;
};

}  // namespace

bool isRos2Bag(const std::string& path) {
  const QFileInfo info(QString::fromStdString(path));
  if (info.isDir()) return QFileInfo::exists(QDir(info.filePath()).filePath(QStringLiteral("metadata.yaml")));
  QFile file(info.filePath());
  if (!file.open(QIODevice::ReadOnly)) return false;
  const QByteArray start = file.read(static_cast<qint64>(kSqliteMagic.size()));
  return std::string_view(start.constData(), static_cast<std::size_t>(start.size())) == kSqliteMagic;
}

std::vector<BagTopic> bagImuTopics(const std::string& path) { return Bag(path).imuTopics(); }

ImuLog readRos2Bag(const std::string& path, const SensorSpec& spec, const std::string& topic) {
  Bag bag(path);
  bag.choose(topic);
  return bag.read(spec);
}

}  // namespace imucal::io
