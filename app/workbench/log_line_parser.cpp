#include "workbench/log_line_parser.h"

#include <cmath>

#include "imucal/io/input_error.h"

namespace imucal::workbench {

namespace {

/// The name errors give the stream; only their reasons are shown.
const std::string kStreamName = "serial";

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

LogLineParser::LogLineParser(const SensorSpec& spec) : spec_(spec) {}

void LogLineParser::readHeader(std::string_view line) {
  try {
    layout_ = io::parseLogHeader(line, spec_, kStreamName, lineNumber_);
    headerProblem_.clear();
  } catch (const io::InputError& error) {
    headerProblem_ = error.field().empty() ? error.reason() : error.field() + ": " + error.reason();
    ++garbled_;
  }
}

std::optional<ImuSample> LogLineParser::readRow(std::string_view line) {
  ImuSample sample;
  try {
    sample = io::parseLogRow(*layout_, line, kStreamName, lineNumber_);
  } catch (const io::InputError&) {
    return std::nullopt;
  }
  if (layout_->rowNumbered) sample.t = static_cast<double>(rows_++);
  if (layout_->counter()) {
    if (!firstCount_) firstCount_ = sample.t;
    sample.t = (sample.t - *firstCount_) / spec_.sampleRate;
  }
  if (lastTime_ && sample.t <= *lastTime_) return std::nullopt;
  return sample;
}

std::optional<ImuSample> LogLineParser::parse(std::string_view line) {
  ++lineNumber_;
  if (lineNumber_ <= spec_.log.preambleLines) return std::nullopt;  // a logger's metadata
  line = trimmed(line);
  if (line.empty() || line.front() == '#') return std::nullopt;
  if (!hasHeader()) {
    readHeader(line);
    return std::nullopt;
  }
  const std::optional<ImuSample> sample = readRow(line);
  if (!sample) {
    ++garbled_;
    return std::nullopt;
  }
  if (lastTime_) {
    const double missing = std::round((sample->t - *lastTime_) * spec_.sampleRate) - 1.0;
    if (missing >= 1.0) lost_ += static_cast<long long>(missing);
  }
  lastTime_ = sample->t;
  return sample;
}

}  // namespace imucal::workbench
