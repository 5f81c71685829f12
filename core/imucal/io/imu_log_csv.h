#pragma once
// The IMU log CSV (DESIGN.md section 9).
//
//   # optional comment lines
//   t_s,gx_deg_s,gy_deg_s,gz_deg_s,ax_g,ay_g,az_g
//   0.00,0.01,...
//
// Time: `t_s`, `t_ms` or `t_us`, or a sample counter `sample` with the spec's rate, or
// none where the spec's "log.time" is "rows" (row k at k / sample_rate_hz).
// Gyro columns gx gy gz with unit rad_s | deg_s | counts; accelerometer ax ay az with
// m_s2 | g | counts. `counts` use the spec's raw scale and offset per axis. Other
// software's column names are mapped to these by the spec's "log.columns". Columns
// that are none of these are ignored (and listed in the warnings). The spec's
// "log.preamble_lines" first lines (a logger's metadata, "Fs,100") are kept as comments.
//
// Logs without a header line (an Arduino sketch's output):
// - where the spec has "log.header" (the column names in order, as a header would
//   give them), every line that is no comment is a row;
// - else where the first such line is a MotionCal record "Raw:ax,ay,az,gx,gy,gz,mx,my,mz",
//   the rows are those records: whole counts (the spec's raw scale), no time column
//   (row k at k / sample_rate_hz), the magnetometer read and ignored; the sketch's
//   other records ("Uni:...", "Cal1:...") are skipped.
// Their fields are separated by commas, or on a line without a comma by spaces and
// tabs; a "Raw:" before a row is dropped.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imucal/model/imu_sample.h"
#include "imucal/model/sensor_spec.h"

namespace imucal::io {

/// Units a log is written in.
struct LogUnits {
  bool gyroDegPerSecond = false;  ///< false: rad_s
  bool accelG = false;            ///< false: m_s2
};

// ---------------------------------------------------------------------------------
// One line at a time, for readImuLog and for readers of a stream (the workbench's
// serial source): the header line becomes a LogLayout, each data line a sample.

enum class LogQuantity { Time, Counter, Gyro, Accel, Ignored };

/// One column of the header and how its values become SI: (value - offset) * scale.
struct LogColumn {
  std::string name;       ///< as in the header
  std::string canonical;  ///< after the spec's log.columns
  LogQuantity quantity = LogQuantity::Ignored;
  int axis = 0;  ///< x, y, z = 0, 1, 2 for the sensors
  std::string unit;
  double offset = 0.0;
  double scale = 1.0;
};

/// Where the columns of a log come from.
enum class LogHeaderSource {
  File,        ///< its header line
  Spec,        ///< the spec's log.header: no header line
  RawRecords,  ///< MotionCal's "Raw:" records (kRawRecordHeader): no header line
};

/// The columns a header names, with the index of each one a sample needs.
struct LogLayout {
  std::vector<LogColumn> columns;
  LogHeaderSource source = LogHeaderSource::File;
  int headerLine = 0;  ///< 0 where the log has no header line
  int time = -1;  ///< the time or counter column; -1 when the rows are numbered instead
  /// No time column (the spec's log.time "rows"): each row's t is its number, a counter
  /// at the spec's rate that the reader of the rows keeps.
  bool rowNumbered = false;
  std::array<int, 3> gyro = {-1, -1, -1};
  std::array<int, 3> accel = {-1, -1, -1};

  /// The time or counter column; only where the rows are not numbered.
  const LogColumn& timeColumn() const { return columns[static_cast<std::size_t>(time)]; }
  /// Whether time is a sample counter (to be divided by the spec's rate).
  bool counter() const { return rowNumbered || timeColumn().quantity == LogQuantity::Counter; }
  /// The units of the x columns (counts as deg_s and g, the raw scale's units).
  LogUnits units() const;
  /// The names of the columns that are none of time, counter, gyro or accelerometer.
  std::vector<std::string> ignoredColumns() const;
};

/// Reads a header line (without its line break). Throws InputError naming `file`,
/// `lineNumber` and the column for: a missing column, an unknown unit, a second column
/// of a kind, counts without the spec's raw scale, a counter without its sample rate,
/// more columns than limits::kLogColumns.
LogLayout parseLogHeader(std::string_view line, const SensorSpec& spec, const std::string& file,
                         int lineNumber);

/// Reads a data line (without its line break) in SI; `t` is the time column in s, or a
/// counter's value as written. Throws InputError naming `file`, `lineNumber` and the
/// column for: the wrong number of fields (a "truncated line" when `endsFile`: the
/// file ends on it without a line break), text in a number, NaN or infinity, a value
/// beyond the limits of input_limits.h once in SI, and a counter that is not a whole
/// number. The order of times is the caller's to check.
ImuSample parseLogRow(const LogLayout& layout, std::string_view line, const std::string& file,
                      int lineNumber, bool endsFile = false);

/// The prefix of MotionCal's raw records and the columns they hold (MotionCal's
/// serial protocol): counts, which the spec's raw scale converts. A sketch written for
/// MotionCal prints 8192 counts per g and 16 per deg/s.
inline constexpr std::string_view kRawRecordPrefix = "Raw:";
inline constexpr std::string_view kRawRecordHeader =
    "ax_counts,ay_counts,az_counts,gx_counts,gy_counts,gz_counts,mx,my,mz";

/// The layout of a log without a header line, decided by its first line that is no
/// comment (`lineNumber`): the spec's log.header, or kRawRecordHeader where that line
/// is a "Raw:" record; nothing where that line is to be read as the header. Throws
/// InputError (file, line, column) as parseLogHeader does, where the "Raw:" records
/// need a raw scale that the spec lacks.
std::optional<LogLayout> headerlessLayout(std::string_view firstLine, const SensorSpec& spec,
                                          const std::string& file, int lineNumber);

/// Whether `line` is another record of a sketch that prints "Raw:" records ("Uni:...",
/// "Cal1:...": a name and a colon first), which a reader of `layout` skips.
bool isOtherRecord(const LogLayout& layout, std::string_view line);

// ---------------------------------------------------------------------------------
// Whole files

struct ImuLog {
  std::string file;                   ///< where it was read from
  /// The units of its x columns (deg_s and g for counts, the raw scale's units).
  LogUnits units;
  std::vector<std::string> comments;  ///< the `#` lines, without the `#` and one space
  std::vector<ImuSample> samples;     ///< SI, t from the first sample (s) or as written
  std::vector<std::string> warnings;  ///< gaps, saturation, ignored columns; "line N: ..."
  double sampleRate = 0.0;            ///< Hz: the spec's for counters, else 1 / median dt
};

/// Reads and validates a log. Throws InputError naming file, line, column and reason
/// for: a missing column, an unknown unit, NaN or infinite values, text in a number,
/// a line with the wrong number of fields, a truncated last line, backward or repeated
/// timestamps, an empty file, a header without samples, counts without the spec's raw
/// scale, and an accelerometer unit that the gravity norm contradicts (about 1 in a
/// column declared m_s2, about 9.8 in one declared g).
/// Reports (does not reject) gaps, saturated samples and ignored columns as warnings.
/// The file is read a line at a time; past the limits of input_limits.h (the longest
/// line, the most columns, comments in all, the range of values and of the sample
/// rate) it is refused at the line where the limit was passed. A UTF-8 byte-order mark
/// at the start is ignored.
ImuLog readImuLog(const std::string& path, const SensorSpec& spec);

/// What a reader that streams a log does with each sample.
using SampleVisitor = std::function<void(const ImuSample&)>;
/// The samples a streaming reader holds until they tell the rate.
inline constexpr std::size_t kStreamHeadSamples = 4096;

/// Reads and validates a log as readImuLog does, a sample at a time in bounded memory
/// (an hour of still for `imucal noise`): `visit` sees each sample in SI, t as
/// readImuLog gives it; the log returned holds everything else but no samples. The
/// first kStreamHeadSamples samples are held until they tell the rate (their median
/// step, where readImuLog takes all of them; the gaps are warned against it) and the
/// accelerometer's unit, and reach `visit` only then. A log refused at some line throws
/// there, after `visit` has seen the samples before it.
ImuLog streamImuLog(const std::string& path, const SensorSpec& spec, const SampleVisitor& visit);

/// Writes samples (SI) with a `t_s` column, each value in the shortest form that
/// reads back to the same double; comment lines first. Atomic (temporary + rename).
void writeImuLog(const std::string& path, const std::vector<ImuSample>& samples,
                 const std::vector<std::string>& comments, LogUnits units = {});

}  // namespace imucal::io
