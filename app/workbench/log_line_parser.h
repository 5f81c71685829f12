#pragma once
// Reads an IMU log one line at a time, as a serial stream delivers it (DESIGN.md
// sections 9, 11): `#` comments, then the header, then samples, in the log CSV form of
// imu_log_csv.h (the same header and row parsing as the file reader: any time unit or
// a sample counter at the spec's rate, raw counts, the spec's log.columns; a stream
// without a header, in the spec's log.header or MotionCal's "Raw:" records, the
// sketch's other records skipped: io::headerlessLayout). A line that
// does not read as a sample (wrong number of fields, text in a number, not finite,
// time not after the last one) is counted as garbled and skipped; a gap in the time
// stamps counts the samples missing from it (garbled lines included), so a stream that
// drops or garbles lines keeps going and says what it lost. Rows without time (numbered
// at the spec's rate) count a garbled row among them, as a sample lost, so that the rows
// after it keep their times.
//
// A unit that restarts sends its header again, perhaps with other units, and starts its
// clock again. Either begins a new segment, never read with the old layout:
// - a header in the middle of the stream: the rows after it are read with its columns
//   and units; a header that does not read stops the rows until one does;
// - a clock that goes back by more than kClockJump (a reset).
// A new segment's clock is re-based: its first sample comes one sample period after the
// last one before it, so the stream's time keeps rising. A time that jumps by more than
// kClockJump either way is held until the next row says which clock is right: the next
// row continues it (a reset, or a real gap whose samples count as lost), or the old
// clock (then the row was garbled). The one row held at the end of a stream is left out.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imucal/io/imu_log_csv.h"
#include "imucal/io/input_error.h"
#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::workbench {

/// Where a new segment of the stream starts, and why.
struct StreamSegment {
  enum class Cause { Header, ClockReset };
  Cause cause = Cause::Header;
  int line = 0;                ///< the line of its first sample
  double unitTime = 0.0;       ///< that sample's time as the unit gave it (s)
  double previousTime = 0.0;   ///< the last sample's time before it, in the stream's time (s)
  double time = 0.0;           ///< its first sample's time in the stream's time (s)
  io::LogUnits units;          ///< its columns' units
  std::string timeColumn;      ///< its time column's name ("t_ms", "sample"); empty for numbered rows
};

class LogLineParser {
 public:
  /// A time that moves by more than this (s) either way is held for the next row to
  /// confirm; back by more than this, confirmed, it is a reset of the unit's clock.
  static constexpr double kClockJump = 1.0;

  /// `spec`: its sample rate tells gaps (and times a counter); its raw scale and
  /// log.columns read the header.
  explicit LogLineParser(const SensorSpec& spec);

  /// One line without its line ending. Appends the samples it completes to `out`: none,
  /// one, or two where it confirms the row held before it.
  void parse(std::string_view line, std::vector<ImuSample>& out);
  /// A line the caller could not take whole (too long): counted as garbled.
  void skipLine();

  bool hasHeader() const { return layout_.has_value(); }
  /// The problem of the last header line rejected; empty when the last header read.
  const std::string& headerProblem() const { return headerProblem_; }
  long long garbledLines() const { return garbled_; }
  long long samplesLost() const { return lost_; }
  /// The segments begun after the first, in order.
  const std::vector<StreamSegment>& segments() const { return segments_; }

 private:
  /// A data row as read: its sample, the unit's own time (s) and its line.
  struct Row {
    ImuSample sample;
    double unitTime = 0.0;
    int line = 0;
  };

  void readHeader(std::string_view line);
  /// Rows from here on are read with `layout`, a new segment where rows came before.
  void beginLayout(io::LogLayout layout);
  /// A header, or the "Raw:" records' layout, that does not read: no rows until one does.
  void rejectLayout(const io::InputError& error);
  /// The row of a data line in the current layout; nothing when it is garbled.
  std::optional<Row> readRow(std::string_view line);
  void take(Row row, std::vector<ImuSample>& out);
  /// Appends a row on the stream's clock, counting the samples missing before it.
  void deliver(const Row& row, std::vector<ImuSample>& out);
  /// Starts a segment at `row`: the stream's clock continues one period after the last.
  void rebase(Row& row, StreamSegment::Cause cause);

  SensorSpec spec_;
  std::optional<io::LogLayout> layout_;
  int lineNumber_ = 0;
  std::optional<double> firstCount_;  ///< a counter's first value in this segment
  long long rows_ = 0;                ///< rows in this segment, garbled ones too: the time of numbered rows
  double offset_ = 0.0;               ///< stream time minus the unit's time in this segment
  bool rebaseNext_ = false;           ///< a header began a segment: re-base its first row
  std::optional<Row> held_;           ///< a row whose time jumped, until the next one
  std::optional<double> lastTime_;    ///< the last sample delivered (stream time)
  long long garbled_ = 0;
  long long lost_ = 0;
  std::string headerProblem_;
  std::vector<StreamSegment> segments_;
};

}  // namespace imucal::workbench
