#include "imucal/io/input_limits.h"

#include <array>
#include <charconv>

namespace imucal::io::limits {

namespace {

std::string text(double value) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                 std::chars_format::general, 6).ptr;
  return std::string(buffer.data(), end);
}

}  // namespace

std::string planTooLong(double seconds) {
  return "the plan would last " + text(seconds) + " s, more than the limit of " + text(kPlanSeconds) + " s (a day)";
}

std::string tooManySteps(std::size_t steps) {
  return std::to_string(steps) + " steps, more than the limit of " + std::to_string(kPlanSteps);
}

std::string between(double low, double high, std::string_view unit) {
  std::string reason = "must lie between " + text(low) + " and " + text(high);
  if (!unit.empty()) reason += " " + std::string(unit);
  return reason;
}

}  // namespace imucal::io::limits
