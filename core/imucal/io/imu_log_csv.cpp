#include "imucal/io/imu_log_csv.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "imucal/io/atomic_file.h"
#include "imucal/io/imu_log_checks.h"
#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"
#include "imucal/io/line_reader.h"
#include "imucal/model/number_text.h"
#include "imucal/model/units.h"

namespace imucal::io {

namespace {

// ---------------------------------------------------------------------------------
// Text helpers

bool isBlankCharacter(char c) { return c == ' ' || c == '\t'; }

std::string_view trimSpaces(std::string_view text) {
  while (!text.empty() && isBlankCharacter(text.front())) text.remove_prefix(1);
  while (!text.empty() && isBlankCharacter(text.back())) text.remove_suffix(1);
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

/// How the fields of a row are separated: by commas, or (a headerless log's line
/// without a comma) by runs of spaces and tabs.
enum class Separator { Comma, Blanks };

Separator separatorOf(const LogLayout& layout, std::string_view line) {
  const bool headerless = layout.source != LogHeaderSource::File;
  return headerless && line.find(',') == std::string_view::npos ? Separator::Blanks : Separator::Comma;
}

/// Splits off the next field of a line trimmed of spaces (splitOff for commas).
std::string_view nextField(std::string_view& rest, Separator separator, bool& more) {
  if (separator == Separator::Comma) return splitOff(rest, ',', more);
  const std::size_t end = rest.find_first_of(" \t");
  more = end != std::string_view::npos;
  const std::string_view field = rest.substr(0, end);
  rest.remove_prefix(more ? end : rest.size());
  while (!rest.empty() && isBlankCharacter(rest.front())) rest.remove_prefix(1);
  return field;
}

std::size_t fieldCount(std::string_view line, Separator separator) {
  if (separator == Separator::Comma) return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  std::size_t count = 0;
  for (bool more = true; more; ++count) nextField(line, separator, more);
  return count;
}

bool isRawRecord(std::string_view line) { return line.substr(0, kRawRecordPrefix.size()) == kRawRecordPrefix; }

/// "a, b or c"
std::string orList(const std::vector<std::string>& items) {
  std::string list;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) list += i + 1 == items.size() ? " or " : ", ";
    list += items[i];
  }
  return list;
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

/// "the header has 7", for a row with another number of fields.
std::string fieldsExpected(const LogLayout& layout) {
  const std::string count = std::to_string(layout.columns.size());
  switch (layout.source) {
    case LogHeaderSource::Spec: return "the spec's log.header has " + count;
    case LogHeaderSource::RawRecords: return "a \"Raw:\" record has " + count + " (ax, ay, az, gx, gy, gz, mx, my, mz)";
    default: return "the header has " + count;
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
  const auto [limit, unit] = valueLimit(c.quantity);
  if (!(std::abs(si) <= limit))  // also where the conversion overflows to infinity
    throw InputError(path, line, c.name,
                     "out of range: '" + text + "': the value " + limits::between(-limit, limit, unit));
  return si;
}

// ---------------------------------------------------------------------------------
// Whole files: rows in order, and checks over all of them

class LogReader {
 public:
  /// `visit`: stream the samples to it (streamImuLog) rather than keep them.
  LogReader(const std::string& path, const SensorSpec& spec, const SampleVisitor* visit = nullptr)
      : path_(path), spec_(spec), visit_(visit) {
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
    if (std::optional<LogLayout> headerless = headerlessLayout(line.text, spec_, path_, line.number)) {
      layout_ = std::move(*headerless);
      readRow(line);
    } else {
      layout_ = parseLogHeader(line.text, spec_, path_, line.number);
      warnIgnoredColumns();
    }
    log_.units = layout_.units();  // counts are written back in the units of the raw scale
    while (lines.next(line)) {
      if (isComment(line.text))
        addComment(line);
      else if (isOtherRecord(layout_, line.text))
        skipRecord(line);
      else if (!isBlank(line.text))
        readRow(line);
    }
    if (rows_ == 0) throw InputError(path_, layout_.headerLine, "", "no samples after the header");
    if (visit_) {
      if (!warnings_) startStream();  // a log no longer than its head
      warnSkippedRecords();
      warnings_->appendTo(log_.warnings);
    } else {
      finishTimes(log_.samples);
      checkAccelerometerUnit(log_.samples);
      warnSkippedRecords();
      warnGapsAndSaturation(log_, places_, spec_);
    }
    return std::move(log_);
  }

 private:
  const Column& column(int index) const { return layout_.columns[static_cast<std::size_t>(index)]; }

  void warn(int line, const std::string& text) {
    log_.warnings.push_back("line " + std::to_string(line) + ": " + text);
  }

  void skipRecord(const TextLine& line) {
    if (skippedRecords_++ == 0) firstSkippedLine_ = line.number;
  }

  void warnSkippedRecords() {
    if (skippedRecords_ == 0) return;
    warn(firstSkippedLine_, std::to_string(skippedRecords_) + " record" + (skippedRecords_ == 1 ? "" : "s") +
                                " other than \"Raw:\" skipped (the first on this line)");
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
    if (layout_.rowNumbered) sample.t = static_cast<double>(rows_);
    if (rows_ == 0) {
      firstLine_ = line.number;
      firstCount_ = sample.t;
      if (!visit_) reserveRows(line.text.size() + 1);
    } else {
      requireInOrder(sample.t, line.number);
    }
    ++rows_;
    previousTime_ = sample.t;
    previousLine_ = line.number;
    if (!visit_) {
      log_.samples.push_back(sample);
      places_.numbers.push_back(line.number);
    } else {
      stream(sample, line.number);
    }
  }

  /// Room for as many rows as the file holds if all were as long as the first, so that
  /// a log of even rows is read without growing the vectors (reserved, not touched).
  void reserveRows(std::size_t firstRowBytes) {
    const std::size_t rows = fileSize_ / firstRowBytes + 1;
    log_.samples.reserve(rows);
    places_.numbers.reserve(rows);
  }

  /// Times (or counter values) must increase from row to row.
  void requireInOrder(double time, int line) const {
    if (time > previousTime_) return;  // the text of the previous line only where it is needed
    const std::string problem = orderProblem(time, previousTime_, "line " + std::to_string(previousLine_), layout_.counter());
    if (!problem.empty()) throw InputError(path_, line, layout_.timeColumn().name, problem);
  }

  /// The rate, and a counter's values as time from the first sample at the spec's rate.
  void finishTimes(std::vector<ImuSample>& samples) {
    if (!layout_.counter()) {
      log_.sampleRate = rateFromSteps(samples, spec_.sampleRate);
      const std::string problem = rateProblem(log_.sampleRate);
      if (!problem.empty()) throw InputError(path_, layout_.headerLine, layout_.timeColumn().name, problem);
      return;
    }
    log_.sampleRate = spec_.sampleRate;
    for (ImuSample& s : samples) s.t = secondsOf(s.t);
  }

  /// A counter's value as s from the first sample.
  double secondsOf(double count) const { return (count - firstCount_) / spec_.sampleRate; }

  /// Rejects a gravity norm that contradicts the declared unit (a log in g whose header
  /// says m_s2, or the converse); counts are held to g, the unit they are written back in.
  void checkAccelerometerUnit(const std::vector<ImuSample>& samples) const {
    const Column& x = column(layout_.accel[0]);
    for (const int index : layout_.accel)
      if (column(index).unit != x.unit) return;
    const std::string problem = accelUnitProblem(samples, x.unit, "column " + x.name);
    if (!problem.empty()) throw InputError(path_, layoutLine(), x.name, problem);
  }

  /// The header's line, or where the log has none, its first row's.
  int layoutLine() const { return layout_.headerLine > 0 ? layout_.headerLine : firstLine_; }

  // Streaming (streamImuLog): the first kStreamHeadSamples samples are held until they
  // tell the rate and the accelerometer's unit, then every sample goes to the visitor.

  void stream(ImuSample sample, int line) {
    if (warnings_) {
      if (layout_.counter()) sample.t = secondsOf(sample.t);
      warnings_->add(sample, line);
      (*visit_)(sample);
      return;
    }
    head_.push_back(sample);
    places_.numbers.push_back(line);
    if (head_.size() == kStreamHeadSamples) startStream();
  }

  void startStream() {
    finishTimes(head_);
    checkAccelerometerUnit(head_);
    warnings_.emplace(spec_, log_.sampleRate, places_.noun, places_.here);
    for (std::size_t i = 0; i < head_.size(); ++i) {
      warnings_->add(head_[i], places_.numbers[i]);
      (*visit_)(head_[i]);
    }
    head_ = {};
    places_.numbers = {};
  }

  const std::string& path_;
  const SensorSpec& spec_;
  const SampleVisitor* visit_;
  LogLayout layout_;
  ImuLog log_;
  LogPlaces places_{"line", "on this line", {}};  ///< the file line of each sample (kept or held)
  std::size_t fileSize_ = 0;
  std::size_t commentBytes_ = 0;
  int skippedRecords_ = 0;
  int firstSkippedLine_ = 0;
  std::size_t rows_ = 0;
  int firstLine_ = 0, previousLine_ = 0;
  double firstCount_ = 0.0;  ///< the first sample's time or counter as written
  double previousTime_ = 0.0;
  std::vector<ImuSample> head_;          ///< streaming: held until the rate is known
  std::optional<LogWarnings> warnings_;  ///< streaming: once it is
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
  if (layout.source != LogHeaderSource::File) {
    line = trimSpaces(line);
    if (isRawRecord(line)) line = trimSpaces(line.substr(kRawRecordPrefix.size()));
  }
  const Separator separator = separatorOf(layout, line);
  const std::size_t expected = layout.columns.size();
  const std::size_t fields = fieldCount(line, separator);
  if (fields != expected) {
    const std::string found = std::to_string(fields);
    throw InputError(file, lineNumber, "",
                     endsFile && fields < expected
                         ? "truncated line: file ends after " + found + " of " + std::to_string(expected) +
                               " fields"
                         : "wrong number of fields: " + found + ", " + fieldsExpected(layout));
  }
  ImuSample sample;
  std::string_view rest = line;
  bool more = true;
  for (const LogColumn& c : layout.columns) {
    const std::string_view field = nextField(rest, separator, more);
    if (c.quantity == LogQuantity::Ignored) continue;
    const double value = numberIn(field, c, file, lineNumber);
    if (c.quantity == LogQuantity::Gyro) sample.gyro(c.axis) = value;
    if (c.quantity == LogQuantity::Accel) sample.accel(c.axis) = value;
    if (c.quantity == LogQuantity::Time || c.quantity == LogQuantity::Counter) sample.t = value;
  }
  return sample;
}

std::optional<LogLayout> headerlessLayout(std::string_view firstLine, const SensorSpec& spec,
                                          const std::string& file, int lineNumber) {
  std::optional<LogLayout> layout;
  if (!spec.log.header.empty()) {
    try {
      layout = parseLogHeader(spec.log.header, spec, file, 0);
    } catch (const InputError& e) {
      throw InputError(file, 0, "log.header", (e.field().empty() ? "" : e.field() + ": ") + e.reason());
    }
    layout->source = LogHeaderSource::Spec;
    return layout;
  }
  if (!isRawRecord(trimSpaces(firstLine))) return std::nullopt;
  SensorSpec records = spec;  // MotionCal's columns and rows, whatever the spec's log section says
  records.log = {};
  records.log.timeFromRows = true;
  try {
    layout = parseLogHeader(kRawRecordHeader, records, file, lineNumber);
  } catch (const InputError& e) {
    throw InputError(file, lineNumber, e.field(),
                     e.reason() + " (\"Raw:\" records are counts; a sketch written for MotionCal prints 16 per deg/s "
                                  "and 8192 per g: raw.gyro_deg_s_per_count 0.0625, raw.accel_mg_per_count "
                                  "0.1220703125)");
  }
  layout->headerLine = 0;
  layout->source = LogHeaderSource::RawRecords;
  return layout;
}

bool isOtherRecord(const LogLayout& layout, std::string_view line) {
  line = trimSpaces(line);
  if (layout.source != LogHeaderSource::RawRecords || isRawRecord(line) || line.empty() ||
      !std::isalpha(static_cast<unsigned char>(line.front())))
    return false;
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return false;
  const std::string_view name = line.substr(0, colon);
  return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

ImuLog readImuLog(const std::string& path, const SensorSpec& spec) {
  LineReader lines(path, limits::kLogLineBytes);
  return LogReader(path, spec).read(lines);
}

ImuLog streamImuLog(const std::string& path, const SensorSpec& spec, const SampleVisitor& visit) {
  LineReader lines(path, limits::kLogLineBytes);
  return LogReader(path, spec, &visit).read(lines);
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
      appendShortestNumber(out, values[k]);
    }
    out += '\n';
  }
  writeFileAtomically(path, out);
}

}  // namespace imucal::io
