#include "imucal/io/json_source.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QString>
#include <QJsonArray>
#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <string_view>

#include "imucal/io/input_error.h"
#include "imucal/io/input_limits.h"

namespace imucal::io {

namespace {

constexpr std::size_t kNotFound = std::string_view::npos;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

std::string_view view(const QByteArray& bytes) {
  return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

int lineAt(std::string_view text, std::size_t offset) {
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

/// A key that stands twice in one object: its key path and the positions of both.
struct DuplicateKey {
  std::vector<std::string> path;
  std::size_t first = 0;
  std::size_t second = 0;
};

/// The text of a JSON string (with its quotes) as the key QJsonDocument makes of it.
std::string keyName(std::string_view quoted) {
  if (quoted.find('\\') == std::string_view::npos) return std::string(quoted.substr(1, quoted.size() - 2));
  const QByteArray array = "[" + QByteArray(quoted.data(), static_cast<int>(quoted.size())) + "]";
  return QJsonDocument::fromJson(array).array().at(0).toString().toStdString();
}

// Walks JSON text that QJsonDocument has already accepted, to find where a key or an
// array element stands. Positions are byte offsets; kNotFound when there is none.
class JsonText {
 public:
  explicit JsonText(std::string_view text) : text_(text) {}

  std::size_t skipSpace(std::size_t pos) const {
    while (pos < text_.size() && isSpace(text_[pos])) ++pos;
    return pos;
  }

  /// The position of the value of `key` in the object starting at `object`; the key's
  /// own position goes to `keyPos`.
  std::size_t memberValue(std::size_t object, std::string_view key, std::size_t& keyPos) const {
    if (!startsWith(object, '{')) return kNotFound;
    std::size_t pos = skipSpace(object + 1);
    while (startsWith(pos, '"')) {
      const std::size_t nameEnd = skipString(pos);
      const std::size_t value = skipSpace(skipSpace(nameEnd) + 1);  // past the ':'
      if (text_.substr(pos + 1, nameEnd - pos - 2) == key) {
        keyPos = pos;
        return value;
      }
      pos = nextItem(value);
    }
    return kNotFound;
  }

  /// Looks through the value at `pos`, whose key path is `path` (an array's indices go
  /// to its last step), for an object that holds a key twice. Returns the position past
  /// the value.
  std::size_t findDuplicate(std::size_t pos, std::vector<std::string>& path,
                            std::optional<DuplicateKey>& found) const {
    if (startsWith(pos, '[')) {
      const std::string step = path.back();  // the top level is an object
      pos = skipSpace(pos + 1);
      for (int i = 0; !found && pos < text_.size() && text_[pos] != ']'; ++i) {
        path.back() = step + '[' + std::to_string(i) + ']';
        pos = afterItem(findDuplicate(pos, path, found));
      }
      if (!found) path.back() = step;
      return pos + 1;
    }
    if (!startsWith(pos, '{')) return skipValue(pos);
    std::map<std::string, std::size_t> seen;
    pos = skipSpace(pos + 1);
    while (!found && startsWith(pos, '"')) {
      const std::size_t nameEnd = skipString(pos);
      path.push_back(keyName(text_.substr(pos, nameEnd - pos)));
      const auto [earlier, isNew] = seen.emplace(path.back(), pos);
      if (!isNew) {
        found = DuplicateKey{path, earlier->second, pos};
        return pos;
      }
      pos = afterItem(findDuplicate(skipSpace(skipSpace(nameEnd) + 1), path, found));
      if (!found) path.pop_back();
    }
    return pos + 1;
  }

  /// The position of element `index` of the array starting at `array`.
  std::size_t element(std::size_t array, int index) const {
    if (!startsWith(array, '[')) return kNotFound;
    std::size_t pos = skipSpace(array + 1);
    for (int i = 0; i < index && pos < text_.size() && text_[pos] != ']'; ++i) pos = nextItem(pos);
    return pos < text_.size() && text_[pos] != ']' ? pos : kNotFound;
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  bool startsWith(std::size_t pos, char c) const { return pos < text_.size() && text_[pos] == c; }

  /// From an opening quote to just past the closing one.
  std::size_t skipString(std::size_t pos) const {
    for (++pos; pos < text_.size() && text_[pos] != '"'; ++pos)
      if (text_[pos] == '\\') ++pos;
    return std::min(pos + 1, text_.size());
  }

  /// From the start of a value to just past its end.
  std::size_t skipValue(std::size_t pos) const {
    int depth = 0;
    while (pos < text_.size()) {
      const char c = text_[pos];
      if (c == '"') {
        pos = skipString(pos);
        if (depth == 0) return pos;
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if (c == '}' || c == ']') {
        if (depth == 0) return pos;  // the end of a scalar at the container's end
        if (--depth == 0) return pos + 1;
      }
      if (depth == 0 && (c == ',' || isSpace(c))) return pos;
      ++pos;
    }
    return pos;
  }

  /// From the start of a value to the start of the next item of its container.
  std::size_t nextItem(std::size_t value) const { return afterItem(skipValue(value)); }

  /// From the end of a value to the start of the next item of its container.
  std::size_t afterItem(std::size_t valueEnd) const {
    const std::size_t pos = skipSpace(valueEnd);
    return startsWith(pos, ',') ? skipSpace(pos + 1) : pos;
  }

  std::string_view text_;
};

/// One step of a key path: "steps[3]" is the key "steps", then element 3.
struct PathStep {
  std::string_view key;
  std::vector<int> indices;
};

PathStep parsePathStep(std::string_view step) {
  PathStep parsed;
  const std::size_t bracket = step.find('[');
  parsed.key = step.substr(0, bracket);
  for (std::size_t pos = bracket; pos != kNotFound; pos = step.find('[', pos + 1)) {
    int index = 0;
    std::from_chars(step.data() + pos + 1, step.data() + step.size(), index);
    parsed.indices.push_back(index);
  }
  return parsed;
}

/// The line of the deepest part of `keyPath` that is in the text (0 for none), and
/// whether the whole path was found.
struct Location {
  int line = 0;
  bool complete = false;
};

Location locate(std::string_view text, const std::vector<std::string>& keyPath) {
  const JsonText json(text);
  Location found;
  std::size_t pos = json.skipSpace(0);
  for (const std::string& step : keyPath) {
    const PathStep parsed = parsePathStep(step);
    if (!parsed.key.empty()) {
      std::size_t keyPos = 0;
      pos = json.memberValue(pos, parsed.key, keyPos);
      if (pos == kNotFound) return found;
      found.line = lineAt(text, keyPos);
    }
    for (const int index : parsed.indices) {
      pos = json.element(pos, index);
      if (pos == kNotFound) return found;
      found.line = lineAt(text, pos);
    }
  }
  found.complete = true;
  return found;
}

std::string joinPath(const std::vector<std::string>& keyPath) {
  std::string joined;
  for (const std::string& step : keyPath) {
    if (!joined.empty()) joined += '.';
    joined += step;
  }
  return joined;
}

}  // namespace

JsonSource JsonSource::fromFile(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::ReadOnly))
    throw InputError(path, 0, "", "cannot read: " + file.errorString().toStdString());
  if (file.size() > static_cast<qint64>(limits::kJsonFileBytes))
    throw InputError(path, 0, "",
                     std::to_string(file.size()) + " bytes, more than the limit of " +
                         std::to_string(limits::kJsonFileBytes) + " for a JSON file");
  return fromBytes(file.readAll(), path);
}

JsonSource JsonSource::fromBytes(const QByteArray& bytesWithMark, const std::string& displayName) {
  // A byte-order mark is no part of the text; it holds no line break, so lines stay.
  const QByteArray bytes = bytesWithMark.startsWith(kByteOrderMark.data())
                               ? bytesWithMark.mid(static_cast<int>(kByteOrderMark.size()))
                               : bytesWithMark;
  QJsonParseError error{};
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  const std::string_view text = view(bytes);
  if (error.error != QJsonParseError::NoError)
    throw InputError(displayName, lineAt(text, static_cast<std::size_t>(error.offset)), "",
                     "JSON syntax error: " + error.errorString().toStdString());
  if (!document.isObject())
    throw InputError(displayName, lineAt(text, JsonText(text).skipSpace(0)), "",
                     "the top level must be a JSON object {...}");
  std::vector<std::string> path;
  std::optional<DuplicateKey> duplicate;
  JsonText(text).findDuplicate(JsonText(text).skipSpace(0), path, duplicate);
  if (duplicate)
    throw InputError(displayName, lineAt(text, duplicate->second), joinPath(duplicate->path),
                     "duplicate key: it stands on line " + std::to_string(lineAt(text, duplicate->first)) +
                         " and again on this line");
  JsonSource source;
  source.file_ = displayName;
  source.text_ = bytes;
  source.root_ = document.object();
  return source;
}

int JsonSource::lineOf(const std::vector<std::string>& keyPath) const {
  const Location location = locate(view(text_), keyPath);
  return location.complete ? location.line : 0;
}

void JsonSource::fail(const std::vector<std::string>& keyPath, const std::string& reason) const {
  // A missing key has no line of its own: it is reported where its object stands.
  throw InputError(file_, locate(view(text_), keyPath).line, joinPath(keyPath), reason);
}

}  // namespace imucal::io
