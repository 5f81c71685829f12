#pragma once
// Reads an IMU log one line at a time, as a serial stream delivers it (DESIGN.md
// sections 9, 11): `#` comments, then the header, then samples, in the log CSV form of
// imu_log_csv.h (the same header and row parsing as the file reader: any time unit or
// a sample counter at the spec's rate, raw counts, the spec's log.columns). A line that
// does not read as a sample (wrong number of fields, text in a number, not finite,
// time not after the last one) is counted as garbled and skipped; a gap in the time
// stamps counts the samples missing from it (garbled lines included), so a stream that
// drops or garbles lines keeps going and says what it lost.

#include <optional>
#include <string>
#include <string_view>

#include "imucal/model/imu_sample.h"
#include "imucal/io/imu_log_csv.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::workbench {

class LogLineParser {
 public:
  /// `spec`: its sample rate tells gaps (and times a counter); its raw scale and
  /// log.columns read the header.
  explicit LogLineParser(const SensorSpec& spec);

  /// One line without its line ending. A sample when it is one.
  std::optional<ImuSample> parse(std::string_view line);

  bool hasHeader() const { return layout_.has_value(); }
  /// The header problem, when a header line was rejected.
  const std::string& headerProblem() const { return headerProblem_; }
  long long garbledLines() const { return garbled_; }
  long long samplesLost() const { return lost_; }

 private:
  void readHeader(std::string_view line);
  /// The sample of a data line, its time in s from the first counter value when the
  /// log counts samples; nothing when the line is garbled.
  std::optional<ImuSample> readRow(std::string_view line);

  SensorSpec spec_;
  std::optional<io::LogLayout> layout_;
  int lineNumber_ = 0;
  std::optional<double> firstCount_;  ///< a counter's first value
  long long rows_ = 0;                 ///< data rows so far, the time of numbered rows
  std::optional<double> lastTime_;
  long long garbled_ = 0;
  long long lost_ = 0;
  std::string headerProblem_;
};

}  // namespace imucal::workbench
