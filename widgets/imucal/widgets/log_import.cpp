#include "imucal/widgets/log_import.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTextStream>
#include <algorithm>
#include <cmath>
#include <optional>

#include "imucal/model/units.h"

namespace imucal::widgets {

namespace {

using Role = LogImport::Role;

/// Lines read to guess units and the rate from (a long still start holds no turn).
constexpr int kStatisticsLines = 200000;
/// A hand turn exceeds this rate: a gyro column reaching it is in deg/s, not rad/s.
constexpr double kHandTurnDegS = 20.0;
/// Whole numbers beyond this magnitude are raw counts.
constexpr double kCountsAbove = 1000.0;

bool isBlank(const QString& line) { return line.trimmed().isEmpty(); }
bool isComment(const QString& line) { return line.trimmed().startsWith(QLatin1Char('#')); }

QStringList fieldsOf(const QString& line) {
  QStringList fields = line.split(QLatin1Char(','));
  for (QString& f : fields) f = f.trimmed();
  return fields;
}

std::optional<std::vector<double>> numbersOf(const QString& line) {
  std::vector<double> values;
  for (const QString& f : fieldsOf(line)) {
    bool ok = false;
    const double v = f.toDouble(&ok);
    if (!ok) return std::nullopt;
    values.push_back(v);
  }
  return values;
}

/// The axis a column name ends on or names apart: "gyr_x", "AccX", "gx", "Gyro Z (deg/s)".
int axisOf(const QString& lower) {
  static const QRegularExpression apart(QStringLiteral("(?:^|[^a-z])([xyz])(?:[^a-z]|$)"));
  const QRegularExpressionMatch m = apart.match(lower);
  if (m.hasMatch()) return m.captured(1).at(0).unicode() - 'x';
  static const QRegularExpression end(QStringLiteral("([xyz])$"));
  const QRegularExpressionMatch e = end.match(lower);
  return e.hasMatch() ? e.captured(1).at(0).unicode() - 'x' : -1;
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

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto middle = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

/// The rows after the header, as numbers.
std::vector<std::vector<double>> rowsOf(const LogImport& import) {
  std::vector<std::vector<double>> rows;
  for (int i = import.headerLine + 1; i < import.lines.size(); ++i) {
    const QString& line = import.lines[i];
    if (isBlank(line) || isComment(line)) continue;
    const auto values = numbersOf(line);
    if (values && int(values->size()) == import.columns.size()) rows.push_back(*values);
  }
  return rows;
}

void guessUnits(LogImport& import, const SensorSpec& spec) {
  const std::vector<std::vector<double>> rows = rowsOf(import);
  double gyroMax = 0.0, normSum = 0.0;
  bool gyroWhole = true, accelWhole = true;
  for (const auto& row : rows) {
    double norm = 0.0;
    for (std::size_t c = 0; c < import.roles.size(); ++c) {
      const double v = row[c];
      if (isGyro(import.roles[c])) {
        gyroMax = std::max(gyroMax, std::abs(v));
        gyroWhole = gyroWhole && v == std::floor(v);
      } else if (isAccel(import.roles[c])) {
        norm += v * v;
        accelWhole = accelWhole && v == std::floor(v);
      }
    }
    normSum += std::sqrt(norm);
  }
  const double meanNorm = rows.empty() ? 0.0 : normSum / static_cast<double>(rows.size());
  // Units a column's name gives win over the values.
  QString gyroNames, accelNames, timeName;
  for (std::size_t c = 0; c < import.roles.size(); ++c) {
    const QString lower = import.columns[int(c)].toLower();
    if (isGyro(import.roles[c])) gyroNames += QLatin1Char(' ') + lower;
    if (isAccel(import.roles[c])) accelNames += QLatin1Char(' ') + lower;
    if (import.roles[c] == Role::Time) timeName = lower;
  }
  if (gyroNames.contains(QStringLiteral("rad")))
    import.gyroUnit = LogImport::GyroUnit::RadPerSecond;
  else if (gyroNames.contains(QStringLiteral("deg")) || gyroNames.contains(QStringLiteral("dps")))
    import.gyroUnit = LogImport::GyroUnit::DegPerSecond;
  else if (gyroWhole && gyroMax > kCountsAbove)
    import.gyroUnit = LogImport::GyroUnit::Counts;
  else
    import.gyroUnit = gyroMax > kHandTurnDegS ? LogImport::GyroUnit::DegPerSecond : LogImport::GyroUnit::RadPerSecond;
  if (accelNames.contains(QStringLiteral("m_s2")) || accelNames.contains(QStringLiteral("m/s")) ||
      accelNames.contains(QStringLiteral("ms2")))
    import.accelUnit = LogImport::AccelUnit::MetrePerSecond2;
  else if (accelWhole && meanNorm > kCountsAbove)
    import.accelUnit = LogImport::AccelUnit::Counts;
  else if (hasToken(accelNames, QStringLiteral("g")) || (meanNorm > 0.5 && meanNorm < 1.5))
    import.accelUnit = LogImport::AccelUnit::G;
  else
    import.accelUnit = LogImport::AccelUnit::MetrePerSecond2;

  // Count scales: the spec's, else for the accelerometer the power of two of counts per
  // g nearest to the gravity the still log shows (MEMS ranges are such powers).
  import.gyroDegPerCount = spec.raw.gyroScale(0) / units::kDeg;
  const double mg = units::unitByKey("mg")->toSi;
  import.accelMgPerCount = spec.raw.accelScale(0) / mg;
  if (import.accelUnit == LogImport::AccelUnit::Counts && import.accelMgPerCount == 0.0 && meanNorm > 0.0)
    import.accelMgPerCount = 1000.0 / std::pow(2.0, std::round(std::log2(meanNorm)));

  // Time: the unit the name gives, else the one that makes the step that of an IMU.
  const int time = import.columnOf(Role::Time);
  std::vector<double> steps;
  if (time >= 0)
    for (std::size_t k = 1; k < rows.size(); ++k) steps.push_back(rows[k][std::size_t(time)] - rows[k - 1][std::size_t(time)]);
  const double step = median(steps);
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

/// What the guess still lacks, for the user.
QString problemOf(const LogImport& import) {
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
  // The header: a line that is not all numbers, followed by one that is, with as many fields.
  import.headerLine = -1;
  for (int i = 0; i < lines.size() && import.headerLine < 0; ++i) {
    if (isBlank(lines[i]) || isComment(lines[i]) || numbersOf(lines[i])) continue;
    for (int j = i + 1; j < lines.size(); ++j) {
      if (isBlank(lines[j]) || isComment(lines[j])) continue;
      const auto values = numbersOf(lines[j]);
      if (values && int(values->size()) == fieldsOf(lines[i]).size() && values->size() >= 2) import.headerLine = i;
      break;
    }
  }
  if (import.headerLine < 0) {
    import.headerLine = 0;
    import.problem = QCoreApplication::translate(
        "imucal::widgets::LogImportDialog",
        "no header line naming the columns, followed by rows of comma-separated numbers");
    return import;
  }
  guessColumns(import, spec);
  return import;
}

void guessColumns(LogImport& import, const SensorSpec& spec) {
  import.preambleLines = import.headerLine;
  while (import.preambleLines > 0 && (isBlank(import.lines[import.preambleLines - 1]) ||
                                      isComment(import.lines[import.preambleLines - 1])))
    --import.preambleLines;
  import.columns = fieldsOf(import.lines[import.headerLine]);
  import.roles.clear();
  for (const QString& name : import.columns) {
    Role role = roleOfName(name);
    if (role != Role::Ignored && import.columnOf(role) >= 0) role = Role::Ignored;  // one column per role
    import.roles.push_back(role);
  }
  guessUnits(import, spec);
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
  for (std::size_t c = 0; c < import.roles.size(); ++c) {
    const QString canonical = canonicalName(import, import.roles[c]);
    if (canonical.isEmpty() || canonical == import.columns[int(c)]) continue;
    s.log.columns.emplace_back(import.columns[int(c)].toStdString(), canonical.toStdString());
  }
  s.log.preambleLines = import.preambleLines;
  s.log.timeFromRows = import.columnOf(Role::Time) < 0 && import.columnOf(Role::Counter) < 0;
  s.sampleRate = import.sampleRate;
  if (import.gyroUnit == LogImport::GyroUnit::Counts)
    s.raw.gyroScale = Eigen::Vector3d::Constant(units::toSi(import.gyroDegPerCount, *units::unitByKey("deg_s")));
  if (import.accelUnit == LogImport::AccelUnit::Counts)
    s.raw.accelScale = Eigen::Vector3d::Constant(units::toSi(import.accelMgPerCount, *units::unitByKey("mg")));
  return s;
}

}  // namespace imucal::widgets
