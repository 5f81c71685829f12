#pragma once
// Reading a text file one line at a time through a buffer of fixed size, so that a file
// of any length, or a line of any length, costs no more memory than the longest line
// allowed. A UTF-8 byte-order mark at the start of the file is skipped.

#include <QFile>
#include <string>
#include <string_view>
#include <vector>

namespace imucal::io {

struct TextLine {
  std::string_view text;  ///< without the line break (LF or CRLF); valid until the next line
  int number = 0;         ///< 1-based
  bool last = false;      ///< the file ends here without a line break
};

class LineReader {
 public:
  /// Opens `path`; throws InputError when it cannot be read.
  LineReader(const std::string& path, std::size_t maxLineBytes);

  /// The next line; false at the end of the file. Throws InputError naming the file
  /// and the line for a line longer than maxLineBytes, or a read error.
  bool next(TextLine& line);

  /// The size of the file in bytes.
  qint64 fileSize() const { return file_.size(); }

 private:
  /// Moves the unread bytes to the front of the buffer and reads more after them;
  /// false when nothing more could be read.
  bool fill();

  std::string path_;
  std::size_t maxLineBytes_;
  QFile file_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  ///< the first unread byte
  std::size_t end_ = 0;    ///< past the last byte read
  bool atEnd_ = false;
  int number_ = 0;
};

}  // namespace imucal::io
