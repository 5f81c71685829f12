#include "workbench/log_line_parser.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "imucal/units.h"

namespace imucal::workbench {

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> fieldsOf(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

/// The whole field as a finite number, or nothing.
std::optional<double> numberOf(std::string_view field) {
  double value = 0.0;
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || result.ec != std::errc() || result.ptr != field.data() + field.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

}  // namespace

LogLineParser::LogLineParser(double sampleRate) : sampleRate_(sampleRate) {}

bool LogLineParser::readHeader(std::string_view line) {
  const std::vector<std::string_view> names = fieldsOf(line);
  int gyroUnits = 0, accelUnits = 0;  // bit 1: SI, bit 2: deg_s or g
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string_view name = names[i];
    const int column = static_cast<int>(i);
    if (name == "t_s") {
      timeColumn_ = column;
      continue;
    }
    if (name.size() < 4 || name[2] != '_') continue;
    const int axis = name[1] - 'x';
    const std::string_view unit = name.substr(3);
    if (axis < 0 || axis > 2) continue;
    if (name[0] == 'g' && (unit == "rad_s" || unit == "deg_s")) {
      gyroColumn_[axis] = column;
      gyroUnits |= unit == "rad_s" ? 1 : 2;
    } else if (name[0] == 'a' && (unit == "m_s2" || unit == "g")) {
      accelColumn_[axis] = column;
      accelUnits |= unit == "m_s2" ? 1 : 2;
    }
  }
  const bool complete = timeColumn_ >= 0 && gyroColumn_[0] >= 0 && gyroColumn_[1] >= 0 && gyroColumn_[2] >= 0 &&
                        accelColumn_[0] >= 0 && accelColumn_[1] >= 0 && accelColumn_[2] >= 0;
  if (!complete || gyroUnits == 3 || accelUnits == 3) {
    headerProblem_ = complete ? "the header mixes units within the gyro or accelerometer columns"
                              : "the header needs t_s, gx gy gz (rad_s or deg_s) and ax ay az (m_s2 or g)";
    timeColumn_ = -1;
    for (int k = 0; k < 3; ++k) gyroColumn_[k] = accelColumn_[k] = -1;
    return false;
  }
  gyroScale_ = gyroUnits == 2 ? units::kDeg : 1.0;
  accelScale_ = accelUnits == 2 ? units::kG : 1.0;
  fields_ = static_cast<int>(names.size());
  headerProblem_.clear();
  return true;
}

std::optional<ImuSample> LogLineParser::parse(std::string_view line) {
  line = trimmed(line);
  if (line.empty() || line.front() == '#') return std::nullopt;
  if (!hasHeader()) {
    if (!readHeader(line)) ++garbled_;
    return std::nullopt;
  }
  const std::vector<std::string_view> fields = fieldsOf(line);
  if (static_cast<int>(fields.size()) != fields_) {
    ++garbled_;
    return std::nullopt;
  }
  const auto value = [&](int column) { return numberOf(fields[static_cast<std::size_t>(column)]); };
  ImuSample sample;
  const std::optional<double> t = value(timeColumn_);
  if (!t || (lastTime_ && *t <= *lastTime_)) {
    ++garbled_;
    return std::nullopt;
  }
  for (int k = 0; k < 3; ++k) {
    const std::optional<double> g = value(gyroColumn_[k]), a = value(accelColumn_[k]);
    if (!g || !a) {
      ++garbled_;
      return std::nullopt;
    }
    sample.gyro(k) = *g * gyroScale_;
    sample.accel(k) = *a * accelScale_;
  }
  sample.t = *t;
  if (lastTime_) {
    const double missing = std::round((*t - *lastTime_) * sampleRate_) - 1.0;
    if (missing >= 1.0) lost_ += static_cast<long long>(missing);
  }
  lastTime_ = *t;
  return sample;
}

}  // namespace imucal::workbench
