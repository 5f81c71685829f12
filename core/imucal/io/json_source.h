#pragma once
// Reading a JSON file with errors that name the file and line: the parse error's line,
// and for a value the line where its key stands.

#include <QJsonObject>
#include <QJsonValue>
#include <string>
#include <vector>

namespace imucal::io {

class JsonSource {
 public:
  /// Reads and parses `path`; throws InputError for a missing file, a file larger than
  /// limits::kJsonFileBytes, a syntax error (with its line), a top level that is not an
  /// object, or a key that stands twice in one object (with both lines). A UTF-8
  /// byte-order mark at the start is ignored.
  static JsonSource fromFile(const std::string& path);
  /// Parses `bytes` as if they came from `displayName` (presets in resources).
  static JsonSource fromBytes(const QByteArray& bytes, const std::string& displayName);

  const QJsonObject& root() const { return root_; }
  const std::string& file() const { return file_; }

  /// The line of the key at `keyPath` (outer to inner key names), found in the text;
  /// 0 when not found.
  int lineOf(const std::vector<std::string>& keyPath) const;

  /// Throws InputError at the line of `keyPath`, with the field "a.b.c".
  [[noreturn]] void fail(const std::vector<std::string>& keyPath,
                         const std::string& reason) const;

 private:
  std::string file_;
  QByteArray text_;
  QJsonObject root_;
};

}  // namespace imucal::io
