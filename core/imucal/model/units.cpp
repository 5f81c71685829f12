#include "imucal/model/units.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace imucal::units {

const std::vector<Unit>& allUnits() {
  static const std::vector<Unit> units = {
      {"rad_s", "rad/s", "angular rate", 1.0},
      {"deg_s", "deg/s", "angular rate", kDegPerSecond},
      {"deg_h", "deg/h", "angular rate", kDegPerHour},
      {"m_s2", "m/s^2", "specific force", 1.0},
      {"g", "g", "specific force", kG},
      {"mg", "mg", "specific force", kMilliG},
      {"ug", "ug", "specific force", kMicroG},
      {"ppm", "ppm", "ratio", kPpm},
      {"deg_s_g", "deg/s/g", "g-sensitivity", kDegPerSecond / kG},
      {"deg_h_g", "deg/h/g", "g-sensitivity", kDegPerHour / kG},
      {"rad", "rad", "angle", 1.0},
      {"deg", "deg", "angle", kDeg},
      {"arcmin", "arcmin", "angle", kArcmin},
      {"arcsec", "arcsec", "angle", kArcsec},
      {"deg_sqrt_h", "deg/sqrt(h)", "angular random walk", kDegPerSqrtHour},
      {"ug_sqrt_hz", "ug/sqrt(Hz)", "velocity random walk", kMicroGPerSqrtHz},
      {"s", "s", "time", 1.0},
      {"ms", "ms", "time", 1e-3},
      {"us", "us", "time", 1e-6},
      {"m", "m", "length", 1.0},
  };
  return units;
}

std::optional<Unit> unitByKey(std::string_view key) {
  const auto& units = allUnits();
  const auto it = std::find_if(units.begin(), units.end(),
                               [key](const Unit& u) { return u.key == key; });
  if (it == units.end()) return std::nullopt;
  return *it;
}

namespace {

/// Characters in the shortest decimal form that reads back as x.
std::size_t shortestLength(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return static_cast<std::size_t>(result.ptr - buffer);
}

}  // namespace

double fromSi(double si, const Unit& unit) {
  const double quotient = si / unit.toSi;
  if (!std::isfinite(quotient)) return quotient;
  // The exact preimage lies within one unit in the last place of the quotient.
  double best = quotient;
  std::size_t bestLength = toSi(quotient, unit) == si ? shortestLength(quotient) : SIZE_MAX;
  for (const double candidate : {std::nextafter(quotient, -INFINITY), std::nextafter(quotient, INFINITY)}) {
    if (toSi(candidate, unit) != si) continue;
    const std::size_t length = shortestLength(candidate);
    if (length < bestLength) {
      best = candidate;
      bestLength = length;
    }
  }
  return best;
}

}  // namespace imucal::units
