#include "workbench/log_stream_writer.h"

#include <array>
#include <limits>

#include "imucal/model/number_text.h"

namespace imucal::workbench {

std::string logHeaderLine() { return "t_s,gx_rad_s,gy_rad_s,gz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n"; }

void appendLogLine(std::string& out, const ImuSample& s) {
  const std::array<double, 7> values = {s.t,         s.gyro.x(),  s.gyro.y(), s.gyro.z(),
                                        s.accel.x(), s.accel.y(), s.accel.z()};
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) out += ',';
    appendShortestNumber(out, values[k]);
  }
  out += '\n';
}

LogStreamWriter::LogStreamWriter(const QString& path, const std::vector<std::string>& comments)
    : file_(path.toStdString()),
      pendingUntil_(-std::numeric_limits<double>::infinity()),
      flushedUntil_(-std::numeric_limits<double>::infinity()) {
  for (const std::string& comment : comments) pending_ += "# " + comment + "\n";
  pending_ += logHeaderLine();
  flush();
}

LogStreamWriter::~LogStreamWriter() {
  try {
    flush();
  } catch (const io::WriteError&) {
    // Nothing to tell anyone any more; the last flush that worked is on the disk.
  }
}

void LogStreamWriter::append(const std::vector<ImuSample>& samples) {
  for (const ImuSample& s : samples) appendLogLine(pending_, s);
  if (!samples.empty()) pendingUntil_ = samples.back().t;
}

void LogStreamWriter::flush() {
  if (pending_.empty()) return;
  file_.appendAndSync(pending_);  // what it wrote is off pending_, also when it throws
  flushedUntil_ = pendingUntil_;
}

}  // namespace imucal::workbench
