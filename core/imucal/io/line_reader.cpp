#include "imucal/io/line_reader.h"

#include <QString>
#include <algorithm>
#include <cstring>

#include "imucal/io/input_error.h"

namespace imucal::io {

namespace {

constexpr std::size_t kReadChunk = 64 * 1024;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

LineReader::LineReader(const std::string& path, std::size_t maxLineBytes)
    : path_(path),
      maxLineBytes_(maxLineBytes),
      file_(QString::fromStdString(path)),
      buffer_(maxLineBytes + 2 + kReadChunk) {  // a longest line, its CR LF, one chunk ahead
  if (!file_.open(QIODevice::ReadOnly))
    throw InputError(path, 0, "", "cannot read: " + file_.errorString().toStdString());
}

bool LineReader::fill() {
  if (atEnd_) return false;
  std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
  const qint64 read = file_.read(buffer_.data() + end_, static_cast<qint64>(buffer_.size() - end_));
  if (read < 0) throw InputError(path_, number_ + 1, "", "cannot read: " + file_.errorString().toStdString());
  atEnd_ = read == 0;
  end_ += static_cast<std::size_t>(read);
  return read > 0;
}

bool LineReader::next(TextLine& line) {
  const auto tooLong = [&] {
    throw InputError(path_, number_ + 1, "",
                     "line longer than " + std::to_string(maxLineBytes_) + " bytes, the limit of a line");
  };
  char* lineBreak = nullptr;
  for (;;) {
    lineBreak = static_cast<char*>(std::memchr(buffer_.data() + begin_, '\n', end_ - begin_));
    if (lineBreak) break;
    if (end_ - begin_ > maxLineBytes_ + 1) tooLong();  // no line break where one was due
    if (!fill()) break;
  }
  if (!lineBreak && begin_ == end_) return false;
  const char* start = buffer_.data() + begin_;
  const char* stop = lineBreak ? lineBreak : buffer_.data() + end_;
  std::string_view text(start, static_cast<std::size_t>(stop - start));
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  if (text.size() > maxLineBytes_) tooLong();
  if (number_ == 0 && text.substr(0, kByteOrderMark.size()) == kByteOrderMark)
    text.remove_prefix(kByteOrderMark.size());
  line.text = text;
  line.number = ++number_;
  line.last = lineBreak == nullptr;
  begin_ = lineBreak ? static_cast<std::size_t>(lineBreak - buffer_.data()) + 1 : end_;
  return true;
}

}  // namespace imucal::io
