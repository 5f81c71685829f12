#pragma once
// Display units and their conversion to SI (DESIGN.md section 3).
//
// Inside the program every quantity is SI: rad, rad/s, m/s^2, m, s, and plain ratios.
// Display units exist only at the edges (spec files, tables, reports). Each unit is one
// factor: value_SI = value_display * factor.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imucal::units {

inline constexpr double kPi = 3.14159265358979323846;
/// Standard gravity (CGPM 1901), the g of mg and ug. Not the local gravity of a site.
inline constexpr double kStandardGravity = 9.80665;

inline constexpr double kDeg = kPi / 180.0;          ///< rad per degree
inline constexpr double kArcmin = kDeg / 60.0;       ///< rad per arc minute
inline constexpr double kArcsec = kDeg / 3600.0;     ///< rad per arc second
inline constexpr double kHour = 3600.0;              ///< s per hour
inline constexpr double kDegPerHour = kDeg / kHour;  ///< rad/s per deg/h
inline constexpr double kDegPerSecond = kDeg;        ///< rad/s per deg/s
inline constexpr double kG = kStandardGravity;       ///< m/s^2 per g
inline constexpr double kMilliG = kG * 1e-3;         ///< m/s^2 per mg
inline constexpr double kMicroG = kG * 1e-6;         ///< m/s^2 per ug
inline constexpr double kPpm = 1e-6;                 ///< ratio per ppm
/// ARW: deg/sqrt(h) -> rad/sqrt(s) (= rad/s/sqrt(Hz)).
inline constexpr double kDegPerSqrtHour = kDeg / 60.0;  // sqrt(3600 s) = 60 sqrt(s)
/// VRW: ug/sqrt(Hz) -> m/s^2/sqrt(Hz) (= m/s/sqrt(s)).
inline constexpr double kMicroGPerSqrtHz = kMicroG;

/// One display unit: its name in file keys and CSV headers ("deg_h"), its symbol for
/// people ("deg/h"), the SI quantity it measures, and the factor to SI.
struct Unit {
  std::string_view key;
  std::string_view symbol;
  std::string_view quantity;
  double toSi;
};

/// All units the program reads and writes.
const std::vector<Unit>& allUnits();

/// The unit whose key is `key` ("deg_h", "ug", "m_s2", ...), if there is one.
std::optional<Unit> unitByKey(std::string_view key);

inline double toSi(double value, const Unit& unit) { return value * unit.toSi; }

/// The display value of an SI value: of the doubles that toSi() maps to `si`, the one
/// with the shortest decimal form, so that a value a person typed comes back exactly as
/// typed (a plain division can miss it by one unit in the last place).
double fromSi(double si, const Unit& unit);

}  // namespace imucal::units
