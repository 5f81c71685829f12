#pragma once
// How a log written by other software reads (the logic of LogImportDialog, PlotJuggler's
// CSV import being the model): from the file's first lines, the header row (the lines
// before it being a logger's metadata, log.preamble_lines), or where no line is a header,
// the columns by position (the first row all numbers) or MotionCal's "Raw:" records
// (imu_log_csv.h); what each column is (time, a sample counter, a gyro or accelerometer
// axis, or nothing) from its name and its values, or without names from its values alone,
// the unit of each kind from the values (a hand turn exceeds 20 deg/s, gravity is 9.8
// m/s^2 or 1 g, whole numbers in the thousands are counts), and the sample rate (from the
// time column, or a metadata line "Fs,100", else the spec's). The result becomes the
// spec's `log` section, its sample rate and its raw count scales: the spec a user would
// write by hand for the log (imu_log_csv.h).

#include <QString>
#include <QStringList>
#include <vector>

#include "imucal/model/sensor_spec.h"

namespace imucal::widgets {

struct LogImport {
  enum class Role { Ignored, Time, Counter, GyroX, GyroY, GyroZ, AccelX, AccelY, AccelZ };
  enum class TimeUnit { Seconds, Milliseconds, Microseconds };
  enum class GyroUnit { DegPerSecond, RadPerSecond, Counts };
  enum class AccelUnit { MetrePerSecond2, G, Counts };
  enum class RateSource { TimeColumn, Metadata, Spec };
  /// Where the columns come from: a header line, their position in the rows (named
  /// "column 1", ...), or MotionCal's "Raw:" records (io::kRawRecordHeader's names).
  enum class Layout { HeaderLine, Positions, RawRecords };

  QStringList lines;        ///< the file's first lines, as they are
  Layout layout = Layout::HeaderLine;
  int headerLine = 0;       ///< 0-based, among `lines`; without a header line, the first row
  int preambleLines = 0;    ///< lines before the header (or first row) that are not # comments
  QStringList columns;      ///< the header's names, or those of the layout
  std::vector<Role> roles;  ///< one per column
  TimeUnit timeUnit = TimeUnit::Seconds;
  GyroUnit gyroUnit = GyroUnit::DegPerSecond;
  AccelUnit accelUnit = AccelUnit::MetrePerSecond2;
  double sampleRate = 100.0;  ///< Hz
  RateSource rateSource = RateSource::Spec;
  double gyroDegPerCount = 0.0;   ///< counts: deg/s per count (0: not known)
  double accelMgPerCount = 0.0;   ///< counts: mg per count
  /// What could not be read or guessed, for the user; empty when the guess is whole.
  QString problem;

  /// The column of a role, -1 for none.
  int columnOf(Role role) const;
  /// The line of the first row, 0-based among `lines`.
  int firstRow() const { return layout == Layout::HeaderLine ? headerLine + 1 : headerLine; }
};

/// Reads the first lines of `path` (up to `maxLines`) and guesses how the log reads;
/// `spec` gives the rate and count scales where the file does not.
LogImport guessLogImport(const QString& path, const SensorSpec& spec, int maxLines = 2000);
/// The same from lines already read.
LogImport guessLogImport(const QStringList& lines, const SensorSpec& spec);
/// The columns, roles and units guessed for the import's layout and header line (again,
/// where the user chose another header line).
void guessColumns(LogImport& import, const SensorSpec& spec);

/// `spec` with the import's `log` section (log.columns for a header line, log.header
/// without one, nothing but the preamble for "Raw:" records, which the reader knows by
/// themselves), sample rate and count scales.
SensorSpec withLogImport(const SensorSpec& spec, const LogImport& import);

/// The first `count` values of column `column`, as the rows hold them.
QStringList firstValues(const LogImport& import, int column, int count);

/// The canonical column name a role has with the import's units ("gx_deg_s", "t_ms",
/// "sample"); empty for Ignored.
QString canonicalName(const LogImport& import, LogImport::Role role);

}  // namespace imucal::widgets
