#include "imucal/io/section_list_json.h"

#include <array>
#include <cmath>

#include "imucal/io/json_source.h"

namespace imucal::io {

namespace {

/// Names in pose order (six_position.h), then the turns about x, y, z.
constexpr std::array<const char*, kPoseCount> kPoseSections = {"x_p", "x_a", "y_p", "y_a", "z_p", "z_a"};
constexpr std::array<const char*, 3> kTurnSections = {"x_rot", "y_rot", "z_rot"};

std::string knownNames() {
  std::string list;
  for (const char* name : kPoseSections) list += std::string(list.empty() ? "" : ", ") + name;
  for (const char* name : kTurnSections) list += std::string(", ") + name;
  return list;
}

std::size_t index(const JsonSource& source, const QJsonObject& range, const std::string& section,
                  const char* key) {
  const QJsonValue v = range.value(QString::fromLatin1(key));
  const double d = v.toDouble(-1.0);
  if (!v.isDouble() || d < 0.0 || d != std::floor(d) || d > 1e15)
    source.fail({section, key}, "must be a sample index, a whole number >= 0");
  return static_cast<std::size_t>(d);
}

SampleRange readRange(const JsonSource& source, const std::string& section) {
  const QJsonValue v = source.root().value(QString::fromStdString(section));
  if (!v.isObject()) source.fail({section}, "must be an object {\"start\": first, \"end\": one past the last}");
  const std::size_t start = index(source, v.toObject(), section, "start");
  const std::size_t end = index(source, v.toObject(), section, "end");
  if (end <= start) source.fail({section, "end"}, "must be greater than start");
  return {start, end - 1};
}

}  // namespace

SixPositionSections readSectionList(const std::string& path) {
  const JsonSource source = JsonSource::fromFile(path);
  SixPositionSections sections;
  for (auto it = source.root().begin(); it != source.root().end(); ++it) {
    const std::string name = it.key().toStdString();
    bool known = false;
    for (std::size_t i = 0; i < kPoseSections.size(); ++i)
      if (name == kPoseSections[i]) {
        sections.poses[i] = readRange(source, name);
        known = true;
      }
    for (std::size_t k = 0; k < kTurnSections.size(); ++k)
      if (name == kTurnSections[k]) {
        sections.turns[k] = readRange(source, name);
        known = true;
      }
    if (!known) source.fail({name}, "unknown section; known: " + knownNames());
  }
  return sections;
}

}  // namespace imucal::io
