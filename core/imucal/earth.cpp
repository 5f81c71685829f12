#include "imucal/earth.h"

#include <cmath>

namespace imucal::earth {

double meridianRadius(double latitude) {
  const double s = std::sin(latitude);
  const double w = 1.0 - kEccentricitySq * s * s;
  return kSemiMajorAxis * (1.0 - kEccentricitySq) / (w * std::sqrt(w));
}

double primeVerticalRadius(double latitude) {
  const double s = std::sin(latitude);
  return kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySq * s * s);
}

double normalGravity(double latitude, double height) {
  const double s2 = std::sin(latitude) * std::sin(latitude);
  const double gamma0 =
      kGammaEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricitySq * s2);
  // m = omega^2 a^2 b / GM, the WGS-84 ratio in the free-air correction.
  const double b = kSemiMajorAxis * (1.0 - kFlattening);
  const double m = kEarthRate * kEarthRate * kSemiMajorAxis * kSemiMajorAxis * b / kGm;
  const double a = kSemiMajorAxis;
  return gamma0 * (1.0 - 2.0 / a * (1.0 + kFlattening + m - 2.0 * kFlattening * s2) * height +
                   3.0 / (a * a) * height * height);
}

Eigen::Vector3d gravityNav(const Site& site) {
  return {0.0, 0.0, -normalGravity(site.latitude, site.height)};
}

Eigen::Vector3d earthRateNav(double latitude) {
  return {0.0, kEarthRate * std::cos(latitude), kEarthRate * std::sin(latitude)};
}

Eigen::Vector3d transportRateNav(const Site& site, const Eigen::Vector3d& velocityNav) {
  const double rm = meridianRadius(site.latitude) + site.height;
  const double rn = primeVerticalRadius(site.latitude) + site.height;
  return {-velocityNav.y() / rm, velocityNav.x() / rn,
          velocityNav.x() * std::tan(site.latitude) / rn};
}

}  // namespace imucal::earth
