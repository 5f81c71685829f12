#pragma once
// Reads an IMU log one line at a time, as a serial stream delivers it (DESIGN.md
// sections 9, 11): `#` comments, then the header, then samples. A line that does not read
// as a sample (wrong number of fields, text in a number, not finite, time not after the
// last one) is counted as garbled and skipped; a gap in the time stamps counts the
// samples missing from it (garbled lines included), so a stream that drops or garbles
// lines keeps going and says what it lost.
//
// The header may name the time `t_s` and gyro and accelerometer columns in rad_s|deg_s
// and m_s2|g, in any order; other columns are skipped.

#include <optional>
#include <string>
#include <string_view>

#include "imucal/imu_sample.h"
#include "workbench/workbench_types.h"

namespace imucal::workbench {

class LogLineParser {
 public:
  /// `sampleRate` (Hz): the stream's nominal rate, to tell gaps.
  explicit LogLineParser(double sampleRate);

  /// One line without its line ending. A sample when it is one.
  std::optional<ImuSample> parse(std::string_view line);

  bool hasHeader() const { return fields_ > 0; }
  /// The header problem, when a header line was rejected.
  const std::string& headerProblem() const { return headerProblem_; }
  long long garbledLines() const { return garbled_; }
  long long samplesLost() const { return lost_; }

 private:
  bool readHeader(std::string_view line);

  double sampleRate_;
  int fields_ = 0;                 ///< fields per line; 0 before the header
  int timeColumn_ = -1;
  int gyroColumn_[3] = {-1, -1, -1};
  int accelColumn_[3] = {-1, -1, -1};
  double gyroScale_ = 1.0, accelScale_ = 1.0;  ///< to SI
  std::optional<double> lastTime_;
  long long garbled_ = 0;
  long long lost_ = 0;
  std::string headerProblem_;
};

}  // namespace imucal::workbench
