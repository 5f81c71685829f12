#pragma once
// Numbers in the text of messages, notes and events: a printf format, the C locale.

#include <cstdio>
#include <string>

namespace imucal {

/// `value` written with the printf `format` for one double ("%.2f", "%.3g").
inline std::string numberText(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace imucal
