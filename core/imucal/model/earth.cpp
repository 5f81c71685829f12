#include "imucal/model/earth.h"

#include <cmath>

namespace imucal::earth {

double meridianRadius(double latitude) { return meridianRadiusOfSine(std::sin(latitude)); }

double primeVerticalRadius(double latitude) { return primeVerticalRadiusOfSine(std::sin(latitude)); }

double meridianRadiusOfSine(double s) {
  const double w = 1.0 - kEccentricitySq * s * s;
  return kSemiMajorAxis * (1.0 - kEccentricitySq) / (w * std::sqrt(w));
}

double primeVerticalRadiusOfSine(double s) { return kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySq * s * s); }

namespace {

constexpr double kA = kSemiMajorAxis;

/// m = omega^2 a^2 b / GM, the WGS-84 ratio in the free-air correction.
double freeAirM() {
  const double b = kA * (1.0 - kFlattening);
  return kEarthRate * kEarthRate * kA * kA * b / kGm;
}

/// The free-air factor of NIMA TR8350.2 eq. 4-3: gamma(h) = gamma0 * factor.
double heightFactor(double s2, double height) {
  return 1.0 - 2.0 / kA * (1.0 + kFlattening + freeAirM() - 2.0 * kFlattening * s2) * height +
         3.0 / (kA * kA) * height * height;
}

/// Normal gravity on the ellipsoid (Somigliana).
double gammaOnEllipsoid(double s2) {
  return kGammaEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kEccentricitySq * s2);
}

}  // namespace

double normalGravity(double latitude, double height) { return normalGravityOfSine(std::sin(latitude), height); }

double normalGravityOfSine(double s, double height) {
  const double s2 = s * s;
  return gammaOnEllipsoid(s2) * heightFactor(s2, height);
}

double normalGravityLatitudeDerivative(double latitude, double height) {
  // Product rule on gamma0(L) * factor(L, h), with s = sin L, ds^2/dL = 2 s c.
  const double s = std::sin(latitude), c = std::cos(latitude), s2 = s * s;
  const double w = 1.0 - kEccentricitySq * s2;
  const double dGamma0 = kGammaEquator * s * c *
                         (2.0 * kSomiglianaK * w + (1.0 + kSomiglianaK * s2) * kEccentricitySq) /
                         (w * std::sqrt(w));
  const double dFactor = 8.0 * kFlattening * s * c * height / kA;
  return dGamma0 * heightFactor(s2, height) + gammaOnEllipsoid(s2) * dFactor;
}

double normalGravityHeightDerivative(double latitude, double height) {
  const double s2 = std::sin(latitude) * std::sin(latitude);
  return gammaOnEllipsoid(s2) * (-2.0 / kA * (1.0 + kFlattening + freeAirM() - 2.0 * kFlattening * s2) +
                                 6.0 / (kA * kA) * height);
}

Eigen::Vector3d gravityNav(const Site& site) { return gravityNavOfSine(site, std::sin(site.latitude)); }

Eigen::Vector3d gravityNavOfSine(const Site& site, double sinLatitude) {
  return {0.0, 0.0, -(normalGravityOfSine(sinLatitude, site.height) + site.gravityAnomaly)};
}

Eigen::Vector3d earthRateNav(double latitude) { return earthRateNavOf(std::sin(latitude), std::cos(latitude)); }

Eigen::Vector3d earthRateNavOf(double sinLatitude, double cosLatitude) {
  return {0.0, kEarthRate * cosLatitude, kEarthRate * sinLatitude};
}

Eigen::Vector3d transportRateNav(const Site& site, const Eigen::Vector3d& velocityNav) {
  const double s = std::sin(site.latitude);
  return transportRateNavOf(meridianRadiusOfSine(s) + site.height, primeVerticalRadiusOfSine(s) + site.height,
                            std::tan(site.latitude), velocityNav);
}

Eigen::Vector3d transportRateNavOf(double rm, double rn, double tanLatitude, const Eigen::Vector3d& velocityNav) {
  return {-velocityNav.y() / rm, velocityNav.x() / rn, velocityNav.x() * tanLatitude / rn};
}

}  // namespace imucal::earth
