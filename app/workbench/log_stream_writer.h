#pragma once
// Appends samples to an IMU log CSV as they arrive (DESIGN.md sections 9, 10), in the
// form writeImuLog writes (header `t_s,gx_rad_s,...,az_m_s2`, SI, each number in the
// shortest form that reads back to the same double), so readImuLog reads it back.
// flush() hands the lines to the disk (write, then fsync), so a crash loses at most what
// came since the last flush; a flush that fails keeps what it could not write for the
// next, so no line is lost or written twice.

#include <QString>
#include <string>
#include <vector>

#include "imucal/io/atomic_file.h"
#include "imucal/model/imu_sample.h"

namespace imucal::workbench {

/// The header line, with its newline.
std::string logHeaderLine();
/// Appends one sample as a CSV line (with its newline).
void appendLogLine(std::string& out, const ImuSample& sample);

class LogStreamWriter {
 public:
  /// Creates (or empties) the file and writes the comment lines and the header. Throws
  /// io::WriteError with the path and the system's reason when it cannot.
  LogStreamWriter(const QString& path, const std::vector<std::string>& comments);
  ~LogStreamWriter();

  void append(const std::vector<ImuSample>& samples);
  /// Writes what is pending and syncs it to the disk. Throws io::WriteError on failure.
  void flush();
  /// The time of the last sample on the disk (s); -inf before the first.
  double flushedUntil() const { return flushedUntil_; }

 private:
  io::AppendedFile file_;
  std::string pending_;
  double pendingUntil_;
  double flushedUntil_;
};

}  // namespace imucal::workbench
