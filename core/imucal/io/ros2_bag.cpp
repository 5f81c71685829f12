#include "imucal/io/ros2_bag.h"

#include <sqlite3.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <memory>

#include "imucal/io/bag_imu_samples.h"
#include "imucal/io/input_error.h"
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

  std::vector<BagTopic> imuTopics() const { return topicsOfType(allTopics(), kRosImuType); }

  /// The topic to read: `name`, or the one Imu topic where `name` is empty.
  void choose(const std::string& name) {
    const std::string chosen = chooseImuTopic(path_, allTopics(), kRosImuType, name).name;
    for (const Topic& t : topics_) {
      if (t.topic.name != chosen) continue;
      if (t.format != "cdr") fail("topic", chosen + " is serialized as '" + t.format + "', not cdr");
      chosen_ = &t;
      return;
    }
  }

  ImuLog read(const SensorSpec& spec) {
    BagImuSamples samples(path_, chosen_->topic.name, decodeRosImu);
    Statement messages = prepare("SELECT data FROM messages WHERE topic_id = ?1 ORDER BY timestamp, id");
    sqlite3_bind_int64(messages.get(), 1, chosen_->id);
    for (int step = 0; (step = sqlite3_step(messages.get())) != SQLITE_DONE;) {
      if (step != SQLITE_ROW) failQuery("messages");
      samples.add(static_cast<const std::uint8_t*>(sqlite3_column_blob(messages.get(), 0)),
                  static_cast<std::size_t>(sqlite3_column_bytes(messages.get(), 0)));
    }
    return samples.finish(spec, "ROS 2 bag", kRosImuType);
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

  std::vector<BagTopic> allTopics() const {
    std::vector<BagTopic> all;
    for (const Topic& t : topics_) all.push_back(t.topic);
    return all;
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
