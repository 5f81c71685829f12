#pragma once
// The one error type for bad input: it names the file, the line (1-based; 0 when the
// problem is not on one line), the field and the reason (DESIGN.md section 11).

#include <stdexcept>
#include <string>

namespace imucal::io {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

}  // namespace imucal::io
