#include "imucal/widgets/log_import.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTextStream>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "imucal/io/imu_log_csv.h"
#include "imucal/model/units.h"

namespace imucal::widgets {

namespace {

using Role = LogImport::Role;
using Layout = LogImport::Layout;
using Rows = std::vector<std::vector<double>>;

/// Lines read to guess units and the rate from (a long still start holds no turn).
constexpr int kStatisticsLines = 200000;
/// A hand turn exceeds this rate: a gyro column reaching it is in deg/s, not rad/s.
constexpr double kHandTurnDegS = 20.0;
/// Whole numbers beyond this magnitude are raw counts.
constexpr double kCountsAbove = 1000.0;
/// The scales of a sketch written for MotionCal (imu_log_csv.h): 16 counts per deg/s,
/// 8192 per g.
constexpr double kMotionCalDegSPerCount = 1.0 / 16.0;
constexpr double kMotionCalMgPerCount = 1000.0 / 8192.0;
/// Steps of a time column are even: this share of them within kEvenStep of the median.
constexpr double kEvenShare = 0.9;
constexpr double kEvenStep = 0.25;
/// A quoted line in a problem is cut to this length.
constexpr int kQuotedChars = 40;

bool isBlank(const QString& line) { return line.trimmed().isEmpty(); }
bool isComment(const QString& line) { return line.trimmed().startsWith(QLatin1Char('#')); }

QString rawPrefix() { return QString::fromLatin1(io::kRawRecordPrefix.data(), int(io::kRawRecordPrefix.size())); }
bool isRawRecord(const QString& line) { return line.trimmed().startsWith(rawPrefix()); }

/// A header line's fields, or those of a row below one: split on commas.
QStringList commaFields(const QString& line) {
  QStringList fields = line.split(QLatin1Char(','));
  for (QString& f : fields) f = f.trimmed();
  return fields;
}

/// The fields of a row without a header line, as the log reader splits them: a "Raw:"
/// first dropped, then on commas, or on a line without a comma on spaces and tabs.
QStringList headerlessFields(const QString& line) {
  QString text = line.trimmed();
  if (text.startsWith(rawPrefix())) text = text.mid(rawPrefix().size()).trimmed();
  if (text.contains(QLatin1Char(','))) return commaFields(text);
  static const QRegularExpression blanks(QStringLiteral("[ \\t]+"));
  return text.split(blanks, Qt::SkipEmptyParts);
}

QStringList fieldsOf(const LogImport& import, const QString& line) {
  return import.layout == Layout::HeaderLine ? commaFields(line) : headerlessFields(line);
}

std::optional<std::vector<double>> numbersOf(const QStringList& fields) {
  std::vector<double> values;
  for (const QString& f : fields) {
    bool ok = false;
    const double v = f.toDouble(&ok);
    if (!ok) return std::nullopt;
    values.push_back(v);
  }
  return values;
}

/// A line of at least two numbers, split as a row without a header line is.
bool isNumberRow(const QString& line) {
  const QStringList fields = headerlessFields(line);
  return fields.size() >= 2 && numbersOf(fields);
}

/// A sketch's record other than "Raw:" ("Uni:...", io::isOtherRecord), in a log of them.
bool isOtherRecord(const LogImport& import, const QString& line) {
  static const io::LogLayout records = [] {
    io::LogLayout layout;
    layout.source = io::LogHeaderSource::RawRecords;
    return layout;
  }();
  return import.layout == Layout::RawRecords && io::isOtherRecord(records, line.toStdString());
}

/// Whether line i is read as a row: neither blank, a comment nor another record.
bool isRowLine(const LogImport& import, int i) {
  const QString& line = import.lines[i];
  return !isBlank(line) && !isComment(line) && !isOtherRecord(import, line);
}

/// "line 12 ("abc,def")", for a problem.
QString quotedLine(const QStringList& lines, int i) {
  const QString text = lines[i].trimmed();
  return QCoreApplication::translate("imucal::widgets::LogImportDialog", "line %1 (\"%2\")")
      .arg(i + 1)
      .arg(text.size() > kQuotedChars ? text.left(kQuotedChars) + QStringLiteral("…") : text);
}

/// The axis a column name ends on, has second or names apart: "gyr_x", "AccX", "gx",
/// "ax_counts", "Gyro Z (deg/s)".
int axisOf(const QString& lower) {
  static const std::array<QRegularExpression, 3> patterns = {
      QRegularExpression(QStringLiteral("(?:^|[^a-z])([xyz])(?:[^a-z]|$)")),
      QRegularExpression(QStringLiteral("^[a-z]([xyz])(?:[^a-z]|$)")),
      QRegularExpression(QStringLiteral("([xyz])$"))};
  for (const QRegularExpression& pattern : patterns) {
    const QRegularExpressionMatch m = pattern.match(lower);
    if (m.hasMatch()) return m.captured(1).at(0).unicode() - 'x';
  }
  return -1;
}

bool hasToken(const QString& lower, const QString& token) {
  return lower.split(QRegularExpression(QStringLiteral("[^a-z0-9]+")), Qt::SkipEmptyParts).contains(token);
}

Role roleOfName(const QString& name) {
  // What a name says without its unit in brackets: "GyroX (rad/s)" -> "gyrox".
  static const QRegularExpression bracketed(QStringLiteral("[\\(\\[][^\\)\\]]*[\\)\\]]"));
  const QString lower = name.toLower().remove(bracketed).trimmed();
  static const QRegularExpression time(QStringLiteral("^(t|time|timestamp|sec|seconds|ms|us|millis|micros|elapsed)"
                                                      "([^a-z].*)?$"));
  static const QRegularExpression counter(
      QStringLiteral("sample|^(n|idx|index|count|counter|row|frame|seq)([^a-z].*)?$"));
  if (counter.match(lower).hasMatch()) return Role::Counter;
  if (time.match(lower).hasMatch() || lower.contains(QStringLiteral("time"))) return Role::Time;
  const int axis = axisOf(lower);
  if (axis < 0) return Role::Ignored;
  static const QRegularExpression gyro(QStringLiteral("gyr|omega|^(g|w)[^a-z]?[xyz]([^a-z].*)?$"));
  static const QRegularExpression accel(QStringLiteral("acc|^(a|f)[^a-z]?[xyz]([^a-z].*)?$"));
  if (gyro.match(lower).hasMatch()) return Role(int(Role::GyroX) + axis);
  if (accel.match(lower).hasMatch()) return Role(int(Role::AccelX) + axis);
  return Role::Ignored;
}

bool isGyro(Role r) { return r == Role::GyroX || r == Role::GyroY || r == Role::GyroZ; }
bool isAccel(Role r) { return r == Role::AccelX || r == Role::AccelY || r == Role::AccelZ; }
bool isWhole(double v) { return v == std::floor(v); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto middle = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

/// The rows, as numbers (those with as many as there are columns).
Rows rowsOf(const LogImport& import) {
  Rows rows;
  for (int i = import.firstRow(); i < import.lines.size(); ++i) {
    if (!isRowLine(import, i)) continue;
    const auto values = numbersOf(fieldsOf(import, import.lines[i]));
    if (values && int(values->size()) == import.columns.size()) rows.push_back(*values);
  }
  return rows;
}

std::vector<double> valuesOf(const Rows& rows, int column) {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(row[std::size_t(column)]);
  return values;
}

std::vector<double> stepsOf(const std::vector<double>& values) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < values.size(); ++k) steps.push_back(values[k] - values[k - 1]);
  return steps;
}

/// The norm of some columns row by row: its mean and relative spread (standard
/// deviation over mean), and whether every value is a whole number.
struct NormStatistics {
  double mean = 0.0;
  double spread = 0.0;
  bool whole = true;
};

NormStatistics normOf(const Rows& rows, const std::vector<int>& columns) {
  NormStatistics n;
  if (rows.empty()) return n;
  double sum = 0.0, squares = 0.0;
  for (const auto& row : rows) {
    double norm = 0.0;
    for (const int c : columns) {
      const double v = row[std::size_t(c)];
      norm += v * v;
      n.whole = n.whole && isWhole(v);
    }
    sum += std::sqrt(norm);
    squares += norm;
  }
  const double count = static_cast<double>(rows.size());
  n.mean = sum / count;
  n.spread = n.mean > 0.0 ? std::sqrt(std::max(0.0, squares / count - n.mean * n.mean)) / n.mean : 0.0;
  return n;
}

/// The unit in which a norm is gravity: counts (whole numbers in the thousands), g
/// (about 1) or m/s^2 (about 9.8); none where it looks like no gravity.
std::optional<LogImport::AccelUnit> gravityUnit(const NormStatistics& n) {
  if (n.whole && n.mean > kCountsAbove) return LogImport::AccelUnit::Counts;
  if (n.mean > 0.5 && n.mean < 1.5) return LogImport::AccelUnit::G;
  if (n.mean > 0.5 * units::kG && n.mean < 1.5 * units::kG) return LogImport::AccelUnit::MetrePerSecond2;
  return std::nullopt;
}

/// Time (or a sample counter: whole numbers in steps of 1): strictly increasing, in
/// even steps.
std::optional<Role> timeRoleOf(const std::vector<double>& values) {
  const std::vector<double> steps = stepsOf(values);
  if (steps.size() < 2 || *std::min_element(steps.begin(), steps.end()) <= 0.0) return std::nullopt;
  const double step = median(steps);
  const auto even = std::count_if(steps.begin(), steps.end(),
                                  [step](double s) { return std::abs(s - step) <= kEvenStep * step; });
  if (static_cast<double>(even) < kEvenShare * static_cast<double>(steps.size())) return std::nullopt;
  const bool counter = step == 1.0 && std::all_of(values.begin(), values.end(), isWhole);
  return counter ? Role::Counter : Role::Time;
}

void assignAxes(std::vector<Role>& roles, const std::vector<int>& columns, Role x) {
  for (std::size_t k = 0; k < columns.size(); ++k) roles[std::size_t(columns[k])] = Role(int(x) + int(k));
}

/// The roles of columns without names, from their values alone: the first column that
/// is time-like; of the first six others, the three whose norm is gravity (the steadier
/// where both are) the accelerometer's x, y, z, the other three the gyro's.
std::vector<Role> rolesOfValues(const Rows& rows, int columnCount) {
  std::vector<Role> roles(std::size_t(columnCount), Role::Ignored);
  std::vector<int> sensors;
  bool timed = false;
  for (int c = 0; c < columnCount; ++c) {
    const std::optional<Role> time = timed ? std::nullopt : timeRoleOf(valuesOf(rows, c));
    if (time)
      roles[std::size_t(c)] = *time;
    else
      sensors.push_back(c);
    timed = timed || time;
  }
  if (sensors.size() < 6) return roles;
  const std::vector<int> a(sensors.begin(), sensors.begin() + 3), b(sensors.begin() + 3, sensors.begin() + 6);
  const NormStatistics na = normOf(rows, a), nb = normOf(rows, b);
  const bool aGravity = gravityUnit(na).has_value(), bGravity = gravityUnit(nb).has_value();
  if (!aGravity && !bGravity) return roles;
  const bool aIsAccel = aGravity && (!bGravity || na.spread <= nb.spread);
  assignAxes(roles, aIsAccel ? a : b, Role::AccelX);
  assignAxes(roles, aIsAccel ? b : a, Role::GyroX);
  return roles;
}

/// The roles the columns' names give, one column per role.
std::vector<Role> rolesOfNames(const QStringList& columns) {
  std::vector<Role> roles;
  for (const QString& name : columns) {
    Role role = roleOfName(name);
    if (role != Role::Ignored && std::find(roles.begin(), roles.end(), role) != roles.end()) role = Role::Ignored;
    roles.push_back(role);
  }
  return roles;
}

std::vector<int> columnsWhere(const LogImport& import, bool (*is)(Role)) {
  std::vector<int> columns;
  for (std::size_t c = 0; c < import.roles.size(); ++c)
    if (is(import.roles[c])) columns.push_back(int(c));
  return columns;
}

/// The names of the columns of some roles, lower case, each after a space.
QString namesWhere(const LogImport& import, bool (*is)(Role)) {
  QString names;
  for (const int c : columnsWhere(import, is)) names += QLatin1Char(' ') + import.columns[c].toLower();
  return names;
}

void guessUnits(LogImport& import, const Rows& rows, const SensorSpec& spec) {
  double gyroMax = 0.0;
  bool gyroWhole = true;
  for (const int c : columnsWhere(import, isGyro))
    for (const double v : valuesOf(rows, c)) {
      gyroMax = std::max(gyroMax, std::abs(v));
      gyroWhole = gyroWhole && isWhole(v);
    }
  const NormStatistics accelNorm = normOf(rows, columnsWhere(import, isAccel));
  const std::optional<LogImport::AccelUnit> gravity = gravityUnit(accelNorm);
  // Units a column's name gives win over the values.
  const QString gyroNames = namesWhere(import, isGyro), accelNames = namesWhere(import, isAccel);
  const int time = import.columnOf(Role::Time);
  const QString timeName = time >= 0 ? import.columns[time].toLower() : QString();
  const QString counts = QStringLiteral("count");
  if (gyroNames.contains(QStringLiteral("rad")))
    import.gyroUnit = LogImport::GyroUnit::RadPerSecond;
  else if (gyroNames.contains(QStringLiteral("deg")) || gyroNames.contains(QStringLiteral("dps")))
    import.gyroUnit = LogImport::GyroUnit::DegPerSecond;
  else if (gyroNames.contains(counts) || (gyroWhole && gyroMax > kCountsAbove))
    import.gyroUnit = LogImport::GyroUnit::Counts;
  else
    import.gyroUnit = gyroMax > kHandTurnDegS ? LogImport::GyroUnit::DegPerSecond : LogImport::GyroUnit::RadPerSecond;
  if (accelNames.contains(QStringLiteral("m_s2")) || accelNames.contains(QStringLiteral("m/s")) ||
      accelNames.contains(QStringLiteral("ms2")))
    import.accelUnit = LogImport::AccelUnit::MetrePerSecond2;
  else if (accelNames.contains(counts) || gravity == LogImport::AccelUnit::Counts)
    import.accelUnit = LogImport::AccelUnit::Counts;
  else if (hasToken(accelNames, QStringLiteral("g")) || gravity == LogImport::AccelUnit::G)
    import.accelUnit = LogImport::AccelUnit::G;
  else
    import.accelUnit = LogImport::AccelUnit::MetrePerSecond2;

  // Count scales: the spec's, else for the accelerometer the power of two of counts per
  // g nearest to the gravity the still log shows (MEMS ranges are such powers).
  import.gyroDegPerCount = spec.raw.gyroScale(0) / units::kDeg;
  const double mg = units::unitByKey("mg")->toSi;
  import.accelMgPerCount = spec.raw.accelScale(0) / mg;
  if (import.accelUnit == LogImport::AccelUnit::Counts && import.accelMgPerCount == 0.0 && accelNorm.mean > 0.0)
    import.accelMgPerCount = 1000.0 / std::pow(2.0, std::round(std::log2(accelNorm.mean)));

  // Time: the unit the name gives, else the one that makes the step that of an IMU.
  const double step = time >= 0 ? median(stepsOf(valuesOf(rows, time))) : 0.0;
  if (hasToken(timeName, QStringLiteral("ms")) || timeName.contains(QStringLiteral("milli")))
    import.timeUnit = LogImport::TimeUnit::Milliseconds;
  else if (hasToken(timeName, QStringLiteral("us")) || timeName.contains(QStringLiteral("micro")))
    import.timeUnit = LogImport::TimeUnit::Microseconds;
  else if (hasToken(timeName, QStringLiteral("s")) || hasToken(timeName, QStringLiteral("sec")))
    import.timeUnit = LogImport::TimeUnit::Seconds;
  else
    import.timeUnit = step >= 500.0 ? LogImport::TimeUnit::Microseconds
                      : step >= 0.5 ? LogImport::TimeUnit::Milliseconds
                                    : LogImport::TimeUnit::Seconds;

  // The rate: the time column's, a metadata line's, or the spec's.
  import.sampleRate = spec.sampleRate;
  import.rateSource = LogImport::RateSource::Spec;
  static const QRegularExpression metadata(
      QStringLiteral("^\\s*(fs|rate|sample[ _]?rate|sampling[ _]?rate|frequency|freq|hz)\\s*[,:=]\\s*([0-9.]+)"),
      QRegularExpression::CaseInsensitiveOption);
  for (int i = 0; i < import.headerLine; ++i) {
    const QRegularExpressionMatch m = metadata.match(import.lines[i]);
    if (m.hasMatch() && m.captured(2).toDouble() > 0.0) {
      import.sampleRate = m.captured(2).toDouble();
      import.rateSource = LogImport::RateSource::Metadata;
    }
  }
  if (time >= 0 && step > 0.0) {
    const double unit = import.timeUnit == LogImport::TimeUnit::Seconds        ? 1.0
                        : import.timeUnit == LogImport::TimeUnit::Milliseconds ? 1e-3
                                                                               : 1e-6;
    import.sampleRate = 1.0 / (step * unit);
    import.rateSource = LogImport::RateSource::TimeColumn;
  }
}

/// MotionCal's scales where the spec gives none.
void useMotionCalScales(LogImport& import, const SensorSpec& spec) {
  if (spec.raw.gyroScale(0) == 0.0) import.gyroDegPerCount = kMotionCalDegSPerCount;
  if (spec.raw.accelScale(0) == 0.0) import.accelMgPerCount = kMotionCalMgPerCount;
}

/// The first row that does not read as the columns say (another number of fields, or
/// text), for the user.
QString rowProblem(const LogImport& import) {
  for (int i = import.firstRow(); i < import.lines.size(); ++i) {
    if (!isRowLine(import, i)) continue;
    const QStringList fields = fieldsOf(import, import.lines[i]);
    if (fields.size() != import.columns.size())
      return QCoreApplication::translate("imucal::widgets::LogImportDialog",
                                         "%1 has %2 fields, where there are %3 columns")
          .arg(quotedLine(import.lines, i), QString::number(fields.size()), QString::number(import.columns.size()));
    if (!numbersOf(fields))
      return QCoreApplication::translate("imucal::widgets::LogImportDialog", "%1 is not a row of numbers")
          .arg(quotedLine(import.lines, i));
  }
  return {};
}

/// What the guess still lacks, for the user.
QString problemOf(const LogImport& import) {
  const QString rows = rowProblem(import);
  if (!rows.isEmpty()) return rows;
  for (Role needed : {Role::GyroX, Role::GyroY, Role::GyroZ, Role::AccelX, Role::AccelY, Role::AccelZ})
    if (import.columnOf(needed) < 0)
      return QCoreApplication::translate("imucal::widgets::LogImportDialog",
                                         "say which column holds each gyro and accelerometer axis");
  if (import.gyroUnit == LogImport::GyroUnit::Counts && !(import.gyroDegPerCount > 0.0))
    return QCoreApplication::translate("imucal::widgets::LogImportDialog", "give the gyro's °/s per count");
  if (import.accelUnit == LogImport::AccelUnit::Counts && !(import.accelMgPerCount > 0.0))
    return QCoreApplication::translate("imucal::widgets::LogImportDialog", "give the accelerometer's mg per count");
  if (!(import.sampleRate > 0.0))
    return QCoreApplication::translate("imucal::widgets::LogImportDialog", "give the sample rate");
  return {};
}

/// The next line from `i` on that is neither blank nor a comment; -1 for none.
int nextDataLine(const QStringList& lines, int i) {
  while (i < lines.size() && (isBlank(lines[i]) || isComment(lines[i]))) ++i;
  return i < lines.size() ? i : -1;
}

/// A header at line i: not all numbers, and the next line is as many numbers.
bool isHeaderAt(const QStringList& lines, int i) {
  const QStringList names = commaFields(lines[i]);
  const int next = nextDataLine(lines, i + 1);
  if (numbersOf(names) || next < 0) return false;
  const auto values = numbersOf(commaFields(lines[next]));
  return values && int(values->size()) == names.size() && values->size() >= 2;
}

/// Whether the line after line i (if any) has as many fields as a row without a header.
bool nextHasAsManyFields(const QStringList& lines, int i) {
  const int next = nextDataLine(lines, i + 1);
  return next < 0 || headerlessFields(lines[next]).size() == headerlessFields(lines[i]).size();
}

/// How line i decides the columns, if it does: a "Raw:" record, a row of numbers like the
/// next (there is no header line; a line of other numbers is a logger's metadata), or a
/// header line.
std::optional<Layout> layoutAt(const QStringList& lines, int i) {
  if (isRawRecord(lines[i])) return Layout::RawRecords;
  if (isNumberRow(lines[i]) && nextHasAsManyFields(lines, i)) return Layout::Positions;
  if (isHeaderAt(lines, i)) return Layout::HeaderLine;
  return std::nullopt;
}

/// The first line that decides the columns, and how; false where none does.
bool findLayout(LogImport& import) {
  for (int i = nextDataLine(import.lines, 0); i >= 0; i = nextDataLine(import.lines, i + 1)) {
    const std::optional<Layout> layout = layoutAt(import.lines, i);
    if (!layout) continue;
    import.layout = *layout;
    import.headerLine = i;
    return true;
  }
  return false;
}

/// Why no line decides the columns, naming the first line that is no comment.
QString noLayoutProblem(const QStringList& lines) {
  const int first = nextDataLine(lines, 0);
  if (first < 0)
    return QCoreApplication::translate("imucal::widgets::LogImportDialog",
                                       "no rows: the file holds only blank lines and comments");
  return QCoreApplication::translate(
             "imucal::widgets::LogImportDialog",
             "no rows of numbers: from %1 on, no line is numbers separated by commas, spaces or tabs, "
             "nor a header line followed by such a line")
      .arg(quotedLine(lines, first));
}

/// The names of the columns: the header's, "column 1", ... by position, or those of the
/// "Raw:" records.
QStringList columnNames(const LogImport& import) {
  switch (import.layout) {
    case Layout::HeaderLine: return commaFields(import.lines[import.headerLine]);
    case Layout::RawRecords:
      return QString::fromLatin1(io::kRawRecordHeader.data(), int(io::kRawRecordHeader.size()))
          .split(QLatin1Char(','));
    case Layout::Positions: break;
  }
  QStringList names;
  for (int c = 1; c <= headerlessFields(import.lines[import.headerLine]).size(); ++c)
    names << QStringLiteral("column %1").arg(c);
  return names;
}

/// Lines before `line` that are no # comments and not blank next to it: a logger's
/// metadata (log.preamble_lines).
int preambleBefore(const QStringList& lines, int line) {
  int preamble = line;
  while (preamble > 0 && (isBlank(lines[preamble - 1]) || isComment(lines[preamble - 1]))) --preamble;
  return preamble;
}

/// The log.columns of a log with a header line: its names that are not canonical, mapped.
ColumnMap columnMapOf(const LogImport& import) {
  ColumnMap map;
  for (std::size_t c = 0; c < import.roles.size(); ++c) {
    const QString canonical = canonicalName(import, import.roles[c]);
    if (canonical.isEmpty() || canonical == import.columns[int(c)]) continue;
    map.emplace_back(import.columns[int(c)].toStdString(), canonical.toStdString());
  }
  return map;
}

/// The log.header of a log without one: the canonical names in order, an ignored column
/// by its own name (which the reader ignores).
std::string headerOf(const LogImport& import) {
  QStringList names;
  for (std::size_t c = 0; c < import.roles.size(); ++c) {
    const QString canonical = canonicalName(import, import.roles[c]);
    names << (canonical.isEmpty() ? import.columns[int(c)] : canonical);
  }
  return names.join(QLatin1Char(',')).toStdString();
}

}  // namespace

int LogImport::columnOf(Role role) const {
  for (std::size_t c = 0; c < roles.size(); ++c)
    if (roles[c] == role) return static_cast<int>(c);
  return -1;
}

LogImport guessLogImport(const QString& path, const SensorSpec& spec, int maxLines) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    LogImport none;
    none.problem = QCoreApplication::translate("imucal::widgets::LogImportDialog", "cannot read %1").arg(path);
    return none;
  }
  QTextStream in(&file);
  QStringList lines;
  while (!in.atEnd() && lines.size() < std::max(maxLines, kStatisticsLines)) lines << in.readLine();
  if (!lines.isEmpty() && lines.front().startsWith(QChar(0xFEFF))) lines.front().remove(0, 1);  // a BOM
  return guessLogImport(lines, spec);
}

LogImport guessLogImport(const QStringList& lines, const SensorSpec& spec) {
  LogImport import;
  import.lines = lines;
  if (!findLayout(import)) {
    import.problem = noLayoutProblem(lines);
    return import;
  }
  guessColumns(import, spec);
  return import;
}

void guessColumns(LogImport& import, const SensorSpec& spec) {
  import.preambleLines = preambleBefore(import.lines, import.headerLine);
  import.columns = columnNames(import);
  const Rows rows = rowsOf(import);
  import.roles = import.layout == Layout::Positions ? rolesOfValues(rows, int(import.columns.size()))
                                                    : rolesOfNames(import.columns);
  guessUnits(import, rows, spec);
  if (import.layout == Layout::RawRecords) useMotionCalScales(import, spec);
  import.problem = problemOf(import);
}

QString canonicalName(const LogImport& import, LogImport::Role role) {
  const QString axes = QStringLiteral("xyz");
  switch (role) {
    case Role::Ignored: return {};
    case Role::Counter: return QStringLiteral("sample");
    case Role::Time:
      return import.timeUnit == LogImport::TimeUnit::Seconds        ? QStringLiteral("t_s")
             : import.timeUnit == LogImport::TimeUnit::Milliseconds ? QStringLiteral("t_ms")
                                                                    : QStringLiteral("t_us");
    default: break;
  }
  if (isGyro(role)) {
    const QString unit = import.gyroUnit == LogImport::GyroUnit::DegPerSecond   ? QStringLiteral("deg_s")
                         : import.gyroUnit == LogImport::GyroUnit::RadPerSecond ? QStringLiteral("rad_s")
                                                                                : QStringLiteral("counts");
    return QStringLiteral("g%1_%2").arg(axes[int(role) - int(Role::GyroX)]).arg(unit);
  }
  const QString unit = import.accelUnit == LogImport::AccelUnit::MetrePerSecond2 ? QStringLiteral("m_s2")
                       : import.accelUnit == LogImport::AccelUnit::G             ? QStringLiteral("g")
                                                                                 : QStringLiteral("counts");
  return QStringLiteral("a%1_%2").arg(axes[int(role) - int(Role::AccelX)]).arg(unit);
}

SensorSpec withLogImport(const SensorSpec& spec, const LogImport& import) {
  SensorSpec s = spec;
  s.log = {};
  s.log.preambleLines = import.preambleLines;
  s.log.timeFromRows = import.columnOf(Role::Time) < 0 && import.columnOf(Role::Counter) < 0;
  if (import.layout == Layout::HeaderLine) s.log.columns = columnMapOf(import);
  if (import.layout == Layout::Positions) s.log.header = headerOf(import);
  s.sampleRate = import.sampleRate;
  if (import.gyroUnit == LogImport::GyroUnit::Counts)
    s.raw.gyroScale = Eigen::Vector3d::Constant(units::toSi(import.gyroDegPerCount, *units::unitByKey("deg_s")));
  if (import.accelUnit == LogImport::AccelUnit::Counts)
    s.raw.accelScale = Eigen::Vector3d::Constant(units::toSi(import.accelMgPerCount, *units::unitByKey("mg")));
  return s;
}

QStringList firstValues(const LogImport& import, int column, int count) {
  QStringList values;
  for (int i = import.firstRow(); i < import.lines.size() && values.size() < count; ++i) {
    if (!isRowLine(import, i)) continue;
    const QStringList fields = fieldsOf(import, import.lines[i]);
    if (column < fields.size()) values << fields[column];
  }
  return values;
}

}  // namespace imucal::widgets
