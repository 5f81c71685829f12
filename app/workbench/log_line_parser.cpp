#include "workbench/log_line_parser.h"

#include <cctype>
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

/// Whether a line that is no row is meant as a header: two or more fields, each a name
/// (a letter first, then letters, digits and '_'). Noise and garbled rows are not, so
/// they do not stop the rows of the layout they garble.
bool looksLikeHeader(std::string_view line) {
  int fields = 0;
  for (std::size_t start = 0; start <= line.size(); ++fields) {
    std::size_t end = line.find(',', start);
    if (end == std::string_view::npos) end = line.size();
    const std::string_view field = trimmed(line.substr(start, end - start));
    if (field.empty() || !std::isalpha(static_cast<unsigned char>(field.front()))) return false;
    for (char c : field)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    start = end + 1;
  }
  return fields >= 2;
}

}  // namespace

LogLineParser::LogLineParser(const SensorSpec& spec) : spec_(spec) {}

void LogLineParser::readHeader(std::string_view line) {
  if (held_) ++garbled_;  // a row held before a header is never confirmed
  held_.reset();
  try {
    beginLayout(io::parseLogHeader(line, spec_, kStreamName, lineNumber_));
  } catch (const io::InputError& error) {
    rejectLayout(error);
  }
}

void LogLineParser::rejectLayout(const io::InputError& error) {
  // No row is read with a layout that a new header replaced, even one that does not read.
  layout_.reset();
  headerProblem_ = error.field().empty() ? error.reason() : error.field() + ": " + error.reason();
  ++garbled_;
}

void LogLineParser::beginLayout(io::LogLayout layout) {
  layout_ = std::move(layout);
  headerProblem_.clear();
  firstCount_.reset();
  rows_ = 0;
  rebaseNext_ = lastTime_.has_value();
}

std::optional<LogLineParser::Row> LogLineParser::readRow(std::string_view line) {
  Row row;
  row.line = lineNumber_;
  try {
    row.sample = io::parseLogRow(*layout_, line, kStreamName, lineNumber_);
  } catch (const io::InputError&) {
    return std::nullopt;
  }
  if (layout_->rowNumbered) row.sample.t = static_cast<double>(rows_++);
  if (layout_->counter()) {
    if (!firstCount_) firstCount_ = row.sample.t;
    row.sample.t = (row.sample.t - *firstCount_) / spec_.sampleRate;
  }
  row.unitTime = row.sample.t;
  return row;
}

void LogLineParser::parse(std::string_view line, std::vector<ImuSample>& out) {
  ++lineNumber_;
  if (lineNumber_ <= spec_.log.preambleLines) return;  // a logger's metadata
  line = trimmed(line);
  if (line.empty() || line.front() == '#') return;
  if (!hasHeader()) {
    std::optional<io::LogLayout> headerless;
    try {
      headerless = io::headerlessLayout(line, spec_, kStreamName, lineNumber_);
    } catch (const io::InputError& error) {
      rejectLayout(error);
      return;
    }
    if (!headerless) {
      readHeader(line);
      return;
    }
    beginLayout(std::move(*headerless));
  }
  if (io::isOtherRecord(*layout_, line)) return;  // a MotionCal sketch's "Uni:..." beside its "Raw:..."
  if (std::optional<Row> row = readRow(line)) {
    take(*row, out);
    return;
  }
  if (looksLikeHeader(line)) {
    readHeader(line);  // the unit restarted, perhaps with other units
    return;
  }
  ++garbled_;
  // A garbled row was still a sample: numbered rows after it keep their times, and the
  // sample counts as lost, as a gap in a time column does.
  if (layout_->rowNumbered) ++rows_;
}

void LogLineParser::skipLine() {
  ++lineNumber_;
  ++garbled_;
}

void LogLineParser::take(Row row, std::vector<ImuSample>& out) {
  if (rebaseNext_) {
    rebaseNext_ = false;
    rebase(row, StreamSegment::Cause::Header);
    deliver(row, out);
    return;
  }
  row.sample.t = row.unitTime + offset_;
  if (held_) {
    Row held = *held_;
    held_.reset();
    const double step = row.unitTime - held.unitTime;
    if (step > 0.0 && step <= kClockJump) {  // this row continues the held one's clock
      if (held.sample.t < *lastTime_) {
        rebase(held, StreamSegment::Cause::ClockReset);
        row.sample.t = row.unitTime + offset_;
      }
      deliver(held, out);
      deliver(row, out);
      return;
    }
    ++garbled_;  // it continues the old clock: the held row's time was garbled
  }
  if (!lastTime_) {
    deliver(row, out);
    return;
  }
  const double step = row.sample.t - *lastTime_;
  if (std::abs(step) > kClockJump)
    held_ = row;
  else if (step <= 0.0)
    ++garbled_;  // time not after the last
  else
    deliver(row, out);
}

void LogLineParser::deliver(const Row& row, std::vector<ImuSample>& out) {
  if (lastTime_) {
    const double missing = std::round((row.sample.t - *lastTime_) * spec_.sampleRate) - 1.0;
    if (missing >= 1.0) lost_ += static_cast<long long>(missing);
  }
  lastTime_ = row.sample.t;
  out.push_back(row.sample);
}

void LogLineParser::rebase(Row& row, StreamSegment::Cause cause) {
  const double previous = *lastTime_;
  offset_ = previous + 1.0 / spec_.sampleRate - row.unitTime;
  row.sample.t = row.unitTime + offset_;
  StreamSegment segment;
  segment.cause = cause;
  segment.line = row.line;
  segment.unitTime = row.unitTime;
  segment.previousTime = previous;
  segment.time = row.sample.t;
  segment.units = layout_->units();
  if (!layout_->rowNumbered) segment.timeColumn = layout_->timeColumn().name;
  segments_.push_back(segment);
}

}  // namespace imucal::workbench
