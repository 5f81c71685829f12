#pragma once
// Numbers in text: messages, notes and events (a printf format), and the numbers of
// logs and result files (std::to_chars). All in the C locale.

#include <array>
#include <charconv>
#include <cstdio>
#include <string>

#include "imucal/model/units.h"

namespace imucal {

/// `value` written with the printf `format` for one double ("%.2f", "%.3g").
inline std::string numberText(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// A rate (rad/s) in deg/s for a message: "0.807 deg/s".
inline std::string degPerSecondText(double rate) { return numberText(rate / units::kDegPerSecond, "%.3g") + " deg/s"; }

/// Appends the shortest text that reads back as the same double ("0.1", "1e-05").
inline void appendShortestNumber(std::string& out, double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

/// Appends `value` with `digits` significant digits, as printf's "%.<digits>g" writes it.
inline void appendNumber(std::string& out, double value, int digits) {
  std::array<char, 32> buffer{};
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, digits);
  out.append(buffer.data(), result.ptr);
}

}  // namespace imucal
