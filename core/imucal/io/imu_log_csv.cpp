#include "imucal/io/imu_log_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "imucal/io/atomic_file.h"
#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/line_reader.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

// ---------------------------------------------------------------------------------
// Text helpers

std::string_view trimSpaces(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

/// Splits off the text before the next `separator` (all of it when there is none);
/// `rest` keeps what follows the separator, `more` says whether there was one.
std::string_view splitOff(std::string_view& rest, char separator, bool& more) {
  const std::size_t end = rest.find(separator);
  more = end != std::string_view::npos;
  const std::string_view part = rest.substr(0, end);
  rest.remove_prefix(more ? end + 1 : rest.size());
  return part;
}

/// Appends the shortest text that reads back as the same double.
void appendNumber(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

std::string shortest(double value) {
  std::string text;
  appendNumber(text, value);
  return text;
}

/// A value for people: `digits` significant digits (without the rounding noise of a
/// computed value), or with `fixed`, digits after the point.
std::string formatted(double value, int digits, bool fixed = false) {
  std::array<char, 32> buffer{};
  const auto format = fixed ? std::chars_format::fixed : std::chars_format::general;
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format, digits);
  return std::string(buffer.data(), result.ptr);
}

/// "a, b or c"
std::string orList(const std::vector<std::string>& items) {
  std::string list;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) list += i + 1 == items.size() ? " or " : ", ";
    list += items[i];
  }
  return list;
}

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// "1 sample", "3 samples", "1e+17 samples"
std::string countOf(double count, const std::string& noun) {
  return formatted(count, 15) + " " + noun + (count == 1.0 ? "" : "s");
}

/// Why `field` is not a number, for the error message.
std::string notANumberReason(std::string_view field) {
  field = trimSpaces(field);
  if (field.empty()) return "empty field";
  double value = 0.0;
  if (std::from_chars(field.data(), field.data() + field.size(), value).ec ==
      std::errc::result_out_of_range)
    return "number out of range: '" + std::string(field) + "'";
  return "not a number: '" + std::string(field) + "'";
}

/// The whole field (spaces around allowed) as a double; nullopt when it is not one.
/// NaN and infinity are returned as such, for the caller to reject.
std::optional<double> parseNumber(std::string_view field) {
  field = trimSpaces(field);
  if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

// ---------------------------------------------------------------------------------
// Lines

bool isBlank(std::string_view text) { return trimSpaces(text).empty(); }
bool isComment(std::string_view text) { return !text.empty() && text.front() == '#'; }

/// A comment's text without the `#` and one space.
std::string commentText(std::string_view text) {
  text.remove_prefix(1);
  if (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  return std::string(text);
}

// ---------------------------------------------------------------------------------
// Columns

using Quantity = LogQuantity;
using Column = LogColumn;

constexpr std::string_view kCounts = "counts";
constexpr std::array<char, 3> kAxisLetters = {'x', 'y', 'z'};
const std::vector<std::string> kTimeUnits = {"s", "ms", "us"};

/// What a sensor's columns may be called ("gx_deg_s") and how its counts convert.
struct SensorColumns {
  Quantity quantity;
  char letter;
  std::vector<std::string> units;
  std::string_view countsScaleKey;  ///< the spec key of the scale
  Eigen::Vector3d RawCountsSpec::*countsScale;
  Eigen::Vector3d RawCountsSpec::*countsOffset;
};

const std::array<SensorColumns, 2>& sensorColumns() {
  static const std::array<SensorColumns, 2> sensors = {{
      {Quantity::Gyro,
       'g',
       {"rad_s", "deg_s", std::string(kCounts)},
       "raw.gyro_deg_s_per_count",
       &RawCountsSpec::gyroScale,
       &RawCountsSpec::gyroOffset},
      {Quantity::Accel,
       'a',
       {"m_s2", "g", std::string(kCounts)},
       "raw.accel_mg_per_count",
       &RawCountsSpec::accelScale,
       &RawCountsSpec::accelOffset},
  }};
  return sensors;
}

/// The gyro or accelerometer columns of a layout.
std::array<int, 3>& axesOf(LogLayout& layout, Quantity sensor) {
  return sensor == Quantity::Gyro ? layout.gyro : layout.accel;
}
const std::array<int, 3>& axesOf(const LogLayout& layout, Quantity sensor) {
  return sensor == Quantity::Gyro ? layout.gyro : layout.accel;
}

class HeaderParser {
 public:
  HeaderParser(const std::string& path, const SensorSpec& spec) : path_(path), spec_(spec) {}

  LogLayout parse(std::string_view line, int lineNumber) {
    layout_.headerLine = lineNumber;
    layout_.rowNumbered = spec_.log.timeFromRows;
    if (layout_.rowNumbered && !(spec_.sampleRate > 0.0))
      fail("", "rows without a time column (log.time \"rows\") need the spec's sample_rate_hz");
    const auto columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (columns > limits::kLogColumns)
      fail("", std::to_string(columns) + " columns, more than the limit of " +
                   std::to_string(limits::kLogColumns));
    std::string_view rest = line;
    for (bool more = true; more;) addColumn(std::string(trimSpaces(splitOff(rest, ',', more))));
    requireAllColumns();
    return layout_;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw InputError(path_, layout_.headerLine, field, reason);
  }

  std::string canonicalName(const std::string& name) const {
    for (const auto& [theirs, canonical] : spec_.log.columns)
      if (theirs == name) return canonical;
    return name;
  }

  void addColumn(const std::string& name) {
    Column column;
    column.name = name;
    column.canonical = canonicalName(name);
    const std::string& c = column.canonical;
    if (c == "sample") {
      column.quantity = Quantity::Counter;
      if (!(spec_.sampleRate > 0.0))
        fail(column.name, "a sample counter needs the spec's sample_rate_hz");
      claim(layout_.time, column, "time");
    } else if (c.rfind("t_", 0) == 0) {
      describeTime(column);
      claim(layout_.time, column, "time");
    } else if (const SensorColumns* sensor = sensorOf(c)) {
      describeSensor(column, *sensor);
      claim(axesOf(layout_, sensor->quantity)[static_cast<std::size_t>(column.axis)], column, c.substr(0, 2));
    }
    layout_.columns.push_back(column);
  }

  /// The sensor whose columns look like "gx_..." / "az_...", if `canonical` is one.
  const SensorColumns* sensorOf(const std::string& canonical) const {
    if (canonical.size() < 3 || canonical[2] != '_') return nullptr;
    if (std::find(kAxisLetters.begin(), kAxisLetters.end(), canonical[1]) == kAxisLetters.end())
      return nullptr;
    for (const SensorColumns& sensor : sensorColumns())
      if (sensor.letter == canonical[0]) return &sensor;
    return nullptr;
  }

  void describeTime(Column& column) const {
    column.quantity = Quantity::Time;
    column.unit = column.canonical.substr(2);
    if (std::find(kTimeUnits.begin(), kTimeUnits.end(), column.unit) == kTimeUnits.end())
      fail(column.name, unknownUnit(column, kTimeUnits));
    column.scale = units::unitByKey(column.unit)->toSi;
  }

  void describeSensor(Column& column, const SensorColumns& sensor) const {
    column.quantity = sensor.quantity;
    column.axis =
        static_cast<int>(std::find(kAxisLetters.begin(), kAxisLetters.end(), column.canonical[1]) -
                         kAxisLetters.begin());
    column.unit = column.canonical.substr(3);
    if (std::find(sensor.units.begin(), sensor.units.end(), column.unit) == sensor.units.end())
      fail(column.name, unknownUnit(column, sensor.units));
    if (column.unit != kCounts) {
      column.scale = units::unitByKey(column.unit)->toSi;
      return;
    }
    column.scale = (spec_.raw.*sensor.countsScale)(column.axis);
    column.offset = (spec_.raw.*sensor.countsOffset)(column.axis);
    if (column.scale == 0.0)
      fail(column.name, "a column in counts needs " + std::string(sensor.countsScaleKey) +
                            " (for axis " + kAxisLetters[column.axis] + ") in the spec");
  }

  static std::string unknownUnit(const Column& column, const std::vector<std::string>& expected) {
    return "unknown unit '" + column.unit + "' in column '" + column.canonical + "'; expected " +
           orList(expected);
  }

  /// Makes the column being added the one for `slot`; a second one is an error.
  void claim(int& slot, const Column& column, const std::string& what) {
    if (&slot == &layout_.time && layout_.rowNumbered)
      fail(column.name, "a " + what + " column, where the spec's log.time is \"rows\" (no time column)");
    if (slot >= 0)
      fail(column.name, "a second " + what + " column: '" + layout_.columns[slot].name + "' and '" +
                            column.name + "'");
    slot = static_cast<int>(layout_.columns.size());
  }

  void requireAllColumns() const {
    if (layout_.time < 0 && !layout_.rowNumbered) {
      std::vector<std::string> names;
      for (const std::string& unit : kTimeUnits) names.push_back("t_" + unit);
      names.emplace_back("sample");
      fail("", "missing time column (" + orList(names) + ")");
    }
    for (const SensorColumns& sensor : sensorColumns()) {
      for (std::size_t axis = 0; axis < 3; ++axis) {
        if (axesOf(layout_, sensor.quantity)[axis] >= 0) continue;
        const std::string prefix = std::string{sensor.letter, kAxisLetters[axis]};
        std::vector<std::string> names;
        for (const std::string& unit : sensor.units) names.push_back(prefix + '_' + unit);
        fail("", "missing column " + prefix + " (" + orList(names) + ")");
      }
    }
  }

  const std::string& path_;
  const SensorSpec& spec_;
  LogLayout layout_;
};

/// The largest magnitude of a column's values in SI (a counter's as written), and its unit.
std::pair<double, std::string_view> limitOf(Quantity quantity) {
  switch (quantity) {
    case Quantity::Gyro: return {limits::kGyroRadPerSecond, "rad/s"};
    case Quantity::Accel: return {limits::kAccelMetrePerSecond2, "m/s^2"};
    case Quantity::Counter: return {limits::kLogTimeSeconds, "samples"};
    default: return {limits::kLogTimeSeconds, "s"};
  }
}

/// The field's value in SI (a counter's as written).
double numberIn(std::string_view field, const Column& c, const std::string& path, int line) {
  const std::optional<double> value = parseNumber(field);
  const std::string text(trimSpaces(field));
  if (!value) throw InputError(path, line, c.name, notANumberReason(field));
  if (!std::isfinite(*value)) throw InputError(path, line, c.name, "not a finite number: '" + text + "'");
  if (c.quantity == Quantity::Counter && std::floor(*value) != *value)
    throw InputError(path, line, c.name, "a sample counter must be a whole number");
  const double si = (*value - c.offset) * c.scale;
  const auto [limit, unit] = limitOf(c.quantity);
  if (!(std::abs(si) <= limit))  // also where the conversion overflows to infinity
    throw InputError(path, line, c.name,
                     "out of range: '" + text + "': the value " + limits::between(-limit, limit, unit));
  return si;
}

// ---------------------------------------------------------------------------------
// Whole files: rows in order, and checks over all of them

constexpr double kGapFactor = 1.5;  ///< a step longer than this many median steps is a gap
constexpr std::size_t kMaxGapWarnings = 10;
constexpr double kSaturationFraction = 0.999;
constexpr double kUnitCheckSeconds = 1.0;

class LogReader {
 public:
  LogReader(const std::string& path, const SensorSpec& spec) : path_(path), spec_(spec) {
    log_.file = path;
  }

  ImuLog read(LineReader& lines) {
    fileSize_ = static_cast<std::size_t>(std::max<qint64>(lines.fileSize(), 0));
    TextLine line;
    readPreamble(lines, line);
    bool sawComment = false;
    while (lines.next(line) && (isBlank(line.text) || isComment(line.text))) {
      if (isComment(line.text)) addComment(line);
      sawComment = sawComment || isComment(line.text);
    }
    if (isBlank(line.text) || isComment(line.text))
      throw InputError(
          path_, 0, "",
          sawComment ? "no header: the file holds only comments" : "empty file: no header");
    layout_ = parseLogHeader(line.text, spec_, path_, line.number);
    log_.units = layout_.units();  // counts are written back in the units of the raw scale
    warnIgnoredColumns();
    while (lines.next(line)) {
      if (isComment(line.text))
        addComment(line);
      else if (!isBlank(line.text))
        readRow(line);
    }
    if (log_.samples.empty())
      throw InputError(path_, layout_.headerLine, "", "no samples after the header");
    finishTimes();
    checkAccelerometerUnit();
    warnGaps();
    warnSaturation(&ImuSample::gyro, spec_.gyro.range, "gyro", units::kDegPerSecond, "deg/s");
    warnSaturation(&ImuSample::accel, spec_.accel.range, "accelerometer", units::kG, "g");
    return std::move(log_);
  }

 private:
  const Column& column(int index) const { return layout_.columns[static_cast<std::size_t>(index)]; }

  void warn(int line, const std::string& text) {
    log_.warnings.push_back("line " + std::to_string(line) + ": " + text);
  }

  void warnIgnoredColumns() {
    std::string names;
    for (const std::string& name : layout_.ignoredColumns()) names += (names.empty() ? "'" : ", '") + name + "'";
    if (!names.empty()) warn(layout_.headerLine, "ignored columns: " + names);
  }

  /// The spec's log.preamble_lines first lines, kept as comments as they are.
  void readPreamble(LineReader& lines, TextLine& line) {
    for (int k = 0; k < spec_.log.preambleLines; ++k) {
      if (!lines.next(line))
        throw InputError(path_, line.number, "",
                         "the file ends within its " + std::to_string(spec_.log.preambleLines) +
                             " preamble lines (log.preamble_lines), before the header");
      keepComment(line, std::string(line.text));
    }
  }

  /// Keeps a comment; all of them together may hold limits::kLogCommentBytes.
  void addComment(const TextLine& line) { keepComment(line, commentText(line.text)); }

  void keepComment(const TextLine& line, std::string text) {
    log_.comments.push_back(std::move(text));
    commentBytes_ += log_.comments.back().size();
    if (commentBytes_ > limits::kLogCommentBytes)
      throw InputError(path_, line.number, "",
                       "more than " + std::to_string(limits::kLogCommentBytes) + " bytes of comments, the limit of a log");
  }

  void readRow(const TextLine& line) {
    ImuSample sample = parseLogRow(layout_, line.text, path_, line.number, line.last);
    if (layout_.rowNumbered) sample.t = static_cast<double>(log_.samples.size());
    if (log_.samples.empty()) reserveRows(line.text.size() + 1);
    requireInOrder(sample.t, line.number);
    log_.samples.push_back(sample);
    lines_.push_back(line.number);
  }

  /// Room for as many rows as the file holds if all were as long as the first, so that
  /// a log of even rows is read without growing the vectors (reserved, not touched).
  void reserveRows(std::size_t firstRowBytes) {
    const std::size_t rows = fileSize_ / firstRowBytes + 1;
    log_.samples.reserve(rows);
    lines_.reserve(rows);
  }

  /// Times (or counter values) must increase from row to row.
  void requireInOrder(double time, int line) const {
    if (log_.samples.empty() || time > log_.samples.back().t) return;
    const bool counter = layout_.counter();
    const std::string what = counter ? "sample counter" : "timestamp";
    const std::string unit = counter ? "" : " s";
    const std::string previousLine = " on line " + std::to_string(lines_.back());
    const std::string reason =
        time == log_.samples.back().t
            ? "repeated " + what + ": " + shortest(time) + unit + " as" + previousLine
            : what + " goes backward: " + shortest(time) + unit + " after " +
                  shortest(log_.samples.back().t) + unit + previousLine;
    throw InputError(path_, line, layout_.timeColumn().name, reason);
  }

  /// A counter becomes time from the first sample at the spec's rate.
  void finishTimes() {
    if (!layout_.counter()) {
      const std::vector<double> steps = timeSteps();
      log_.sampleRate = steps.empty() ? spec_.sampleRate : 1.0 / median(steps);
      if (!(log_.sampleRate <= limits::kLogSampleRateHz))
        throw InputError(path_, layout_.headerLine, layout_.timeColumn().name,
                         "the median time step is " + formatted(1.0 / log_.sampleRate, 6) +
                             " s: a sample rate above the limit of " +
                             formatted(limits::kLogSampleRateHz, 6) + " Hz");
      return;
    }
    log_.sampleRate = spec_.sampleRate;
    const double first = log_.samples.front().t;
    for (ImuSample& s : log_.samples) s.t = (s.t - first) / spec_.sampleRate;
  }

  std::vector<double> timeSteps() const {
    std::vector<double> steps;
    steps.reserve(log_.samples.size());
    for (std::size_t i = 1; i < log_.samples.size(); ++i)
      steps.push_back(log_.samples[i].t - log_.samples[i - 1].t);
    return steps;
  }

  /// Rejects a gravity norm that contradicts the declared unit (a log in g whose header
  /// says m_s2, or the converse), from the median norm of the first second. Counts are
  /// held to g, the unit they are written back in: a norm of about 10 g means a raw
  /// scale that gives m/s^2 where it should give g.
  void checkAccelerometerUnit() const {
    const Column& x = column(layout_.accel[0]);
    for (const int index : layout_.accel)
      if (column(index).unit != x.unit) return;
    const bool counts = x.unit == kCounts;
    std::vector<double> norms;
    for (const ImuSample& s : log_.samples) {
      if (s.t - log_.samples.front().t >= kUnitCheckSeconds && !norms.empty()) break;
      norms.push_back(s.accel.norm() / (counts ? units::kG : x.scale));
    }
    const double norm = median(norms);
    if (counts) {
      if (norm >= 5.0 && norm <= 20.0)
        throw InputError(path_, layout_.headerLine, x.name,
                         "accelerometer norm is about " + formatted(norm, 1, true) +
                             " g with raw.accel_mg_per_count: the scale gives m/s^2 where it should give g");
      return;
    }
    const bool looksLikeG = x.unit == "m_s2" && norm >= 0.5 && norm <= 2.0;
    const bool looksLikeMs2 = x.unit == "g" && norm >= 5.0 && norm <= 20.0;
    if (!looksLikeG && !looksLikeMs2) return;
    throw InputError(path_, layout_.headerLine, x.name,
                     "accelerometer norm is about " + formatted(norm, 1, true) + ": column " +
                         x.name +
                         (looksLikeG ? " says m/s^2 but the values look like g"
                                     : " says g but the values look like m/s^2"));
  }

  /// A warning per gap, the first kMaxGapWarnings of them, then one for the rest.
  void warnGaps() {
    const double step = 1.0 / log_.sampleRate;
    std::size_t gaps = 0;
    double missing = 0.0;  // a count that may exceed every integer type
    int firstUnlistedLine = 0;
    for (std::size_t i = 1; i < log_.samples.size(); ++i) {
      const double dt = log_.samples[i].t - log_.samples[i - 1].t;
      if (dt <= kGapFactor * step) continue;
      const double samples = std::max(1.0, std::round(dt / step) - 1.0);
      missing += samples;
      if (++gaps <= kMaxGapWarnings)
        warn(lines_[i],
             "gap of " + countOf(samples, "sample") + " (" + formatted(dt - step, 6) + " s)");
      else if (gaps == kMaxGapWarnings + 1)
        firstUnlistedLine = lines_[i];
    }
    if (gaps > kMaxGapWarnings)
      warn(firstUnlistedLine, countOf(double(gaps - kMaxGapWarnings), "more gap") +
                                  " not listed, the first on this line; " +
                                  countOf(missing, "sample") + " missing in all");
  }

  /// One warning per sensor for the samples at its range (spec range 0: unknown).
  void warnSaturation(Eigen::Vector3d ImuSample::*sensor, double range, const std::string& name,
                      double unitToSi, const std::string& unit) {
    if (range <= 0.0) return;
    std::size_t count = 0;
    int firstLine = 0;
    for (std::size_t i = 0; i < log_.samples.size(); ++i) {
      if ((log_.samples[i].*sensor).cwiseAbs().maxCoeff() < kSaturationFraction * range) continue;
      if (count++ == 0) firstLine = lines_[i];
    }
    if (count > 0)
      warn(firstLine, countOf(double(count), name + " sample") + " at or beyond 99.9 % of the range of " +
                          formatted(range / unitToSi, 6) + " " + unit +
                          " (the first on this line)");
  }

  const std::string& path_;
  const SensorSpec& spec_;
  LogLayout layout_;
  ImuLog log_;
  std::vector<int> lines_;  ///< the file line of each sample
  std::size_t fileSize_ = 0;
  std::size_t commentBytes_ = 0;
};

/// One "# " line per line of each comment.
void appendComments(std::string& out, const std::vector<std::string>& comments) {
  for (const std::string& comment : comments) {
    std::string_view rest = comment;
    for (bool more = true; more;) {
      out += "# ";
      out += splitOff(rest, '\n', more);
      out += '\n';
    }
  }
}

}  // namespace

LogUnits LogLayout::units() const {
  LogUnits result;
  result.gyroDegPerSecond = columns[static_cast<std::size_t>(gyro[0])].unit != "rad_s";
  result.accelG = columns[static_cast<std::size_t>(accel[0])].unit != "m_s2";
  return result;
}

std::vector<std::string> LogLayout::ignoredColumns() const {
  std::vector<std::string> names;
  for (const LogColumn& c : columns)
    if (c.quantity == LogQuantity::Ignored) names.push_back(c.name);
  return names;
}

LogLayout parseLogHeader(std::string_view line, const SensorSpec& spec, const std::string& file,
                         int lineNumber) {
  return HeaderParser(file, spec).parse(line, lineNumber);
}

ImuSample parseLogRow(const LogLayout& layout, std::string_view line, const std::string& file,
                      int lineNumber, bool endsFile) {
  const std::size_t expected = layout.columns.size();
  const auto fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  if (fields != expected) {
    const std::string found = std::to_string(fields);
    throw InputError(file, lineNumber, "",
                     endsFile && fields < expected
                         ? "truncated line: file ends after " + found + " of " + std::to_string(expected) +
                               " fields"
                         : "wrong number of fields: " + found + ", the header has " + std::to_string(expected));
  }
  ImuSample sample;
  std::string_view rest = line;
  bool more = true;
  for (const LogColumn& c : layout.columns) {
    const std::string_view field = splitOff(rest, ',', more);
    if (c.quantity == LogQuantity::Ignored) continue;
    const double value = numberIn(field, c, file, lineNumber);
    if (c.quantity == LogQuantity::Gyro) sample.gyro(c.axis) = value;
    if (c.quantity == LogQuantity::Accel) sample.accel(c.axis) = value;
    if (c.quantity == LogQuantity::Time || c.quantity == LogQuantity::Counter) sample.t = value;
  }
  return sample;
}

ImuLog readImuLog(const std::string& path, const SensorSpec& spec) {
  LineReader lines(path, limits::kLogLineBytes);
  return LogReader(path, spec).read(lines);
}

void writeImuLog(const std::string& path, const std::vector<ImuSample>& samples,
                 const std::vector<std::string>& comments, LogUnits logUnits) {
  const double gyroScale = logUnits.gyroDegPerSecond ? units::kDegPerSecond : 1.0;
  const double accelScale = logUnits.accelG ? units::kG : 1.0;
  const std::string g = logUnits.gyroDegPerSecond ? "deg_s" : "rad_s";
  const std::string a = logUnits.accelG ? "g" : "m_s2";
  std::string out;
  out.reserve(256 + samples.size() * 7 * 24);
  appendComments(out, comments);
  out += "t_s,gx_" + g + ",gy_" + g + ",gz_" + g + ",ax_" + a + ",ay_" + a + ",az_" + a + "\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const ImuSample& s = samples[i];
    const std::array<double, 7> values = {s.t,
                                          s.gyro.x() / gyroScale,
                                          s.gyro.y() / gyroScale,
                                          s.gyro.z() / gyroScale,
                                          s.accel.x() / accelScale,
                                          s.accel.y() / accelScale,
                                          s.accel.z() / accelScale};
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!std::isfinite(values[k]))
        throw InputError(path, 0, "",
                         "sample " + std::to_string(i) + " is not finite; nothing written");
      if (k > 0) out += ',';
      appendNumber(out, values[k]);
    }
    out += '\n';
  }
  writeFileAtomically(path, out);
}

}  // namespace imucal::io
