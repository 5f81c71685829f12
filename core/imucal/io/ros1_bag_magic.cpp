#include "imucal/io/ros1_bag.h"

#include <QFile>
#include <string_view>

namespace imucal::io {

bool isRos1Bag(const std::string& path) {
  constexpr std::string_view kMagic = "#ROSBAG V2.0\n";  // the version line of bag format 2.0
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly)) return false;
  const QByteArray start = file.read(static_cast<qint64>(kMagic.size()));
  return std::string_view(start.constData(), static_cast<std::size_t>(start.size())) == kMagic;
}

}  // namespace imucal::io
