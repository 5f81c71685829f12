#pragma once
// Quantiles of the chi-square distribution, for consistency checks (NEES, NIS, residual
// sums): the Wilson-Hilferty approximation, within 0.1 % of the exact quantile from a
// few tens of degrees of freedom up.

#include <cmath>

namespace imucal {

/// The standard normal quantiles the checks use.
inline constexpr double kNormal975 = 1.959963984540054;   ///< two-sided 95 %
inline constexpr double kNormal99 = 2.3263478740408408;   ///< one-sided 99 %
inline constexpr double kNormal995 = 2.5758293035489004;  ///< two-sided 99 %
inline constexpr double kNormal999 = 3.090232306167813;   ///< one-sided 99.9 %

/// The quantile of chi-square with `dof` degrees of freedom at the standard normal
/// quantile `z` (z = kNormal99: the 99 % quantile; -z: the 1 % one).
inline double chiSquareQuantile(double dof, double z) {
  const double c = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

/// The quantile of F(d1, d2) at the standard normal quantile `z` (z > 0): Paulson's
/// cube-root approximation, within a few percent of the exact quantile for d2 of 10 and
/// more (z = kNormal99: the 99 % quantile).
inline double fQuantile(double d1, double d2, double z) {
  const double c1 = 2.0 / (9.0 * d1), c2 = 2.0 / (9.0 * d2);
  const double a = 1.0 - c2, b = 1.0 - c1;
  const double A = a * a - z * z * c2, B = a * b, C = b * b - z * z * c1;
  const double x = (B + std::sqrt(B * B - A * C)) / A;  // F^(1/3)
  return x * x * x;
}

}  // namespace imucal
