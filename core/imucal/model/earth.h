#pragma once
// WGS-84 earth model (DESIGN.md section 3): radii of curvature, normal gravity with
// height, and the Earth rate, all expressed in the local East-North-Up frame n.

#include <Eigen/Core>

namespace imucal::earth {

inline constexpr double kSemiMajorAxis = 6378137.0;        ///< a (m)
inline constexpr double kEccentricitySq = 6.69437999014e-3;  ///< e^2
inline constexpr double kFlattening = 1.0 / 298.257223563;  ///< f
inline constexpr double kEarthRate = 7.2921151467e-5;      ///< Omega (rad/s)
inline constexpr double kGm = 3.986004418e14;              ///< GM (m^3/s^2)
inline constexpr double kGammaEquator = 9.7803253359;      ///< normal gravity at the equator
inline constexpr double kSomiglianaK = 0.00193185265241;   ///< Somigliana's constant k

/// A place on the ellipsoid: geodetic latitude and longitude (rad), height (m), and how
/// far its gravity is from the normal gravity there (m/s^2, where a user knows it).
struct Site {
  double latitude = 0.0;
  double longitude = 0.0;
  double height = 0.0;
  double gravityAnomaly = 0.0;
};

/// Meridian radius of curvature R_M (m).
double meridianRadius(double latitude);
/// Prime-vertical radius of curvature R_N (m).
double primeVerticalRadius(double latitude);
/// The same of the latitude's sine, for a caller that needs it several times a step (a
/// strapdown step: the radii, gravity and the Earth rate), bit for bit the same numbers.
double meridianRadiusOfSine(double sinLatitude);
double primeVerticalRadiusOfSine(double sinLatitude);

/// Normal gravity magnitude (m/s^2): Somigliana's formula on the ellipsoid with the
/// second-order free-air correction for height (NIMA TR8350.2, eq. 4-3).
double normalGravity(double latitude, double height);
double normalGravityOfSine(double sinLatitude, double height);

/// d(normal gravity)/d(latitude) (m/s^2 per rad) and d/d(height) (s^-2, about
/// -3.09e-6: the free-air gradient), both of normalGravity() exactly.
double normalGravityLatitudeDerivative(double latitude, double height);
double normalGravityHeightDerivative(double latitude, double height);

/// Gravity vector in n (ENU): [0, 0, -g], g the normal gravity plus the site's anomaly;
/// the second with the sine of the site's latitude given.
Eigen::Vector3d gravityNav(const Site& site);
Eigen::Vector3d gravityNavOfSine(const Site& site, double sinLatitude);

/// omega_ie^n = [0, Omega cos L, Omega sin L].
Eigen::Vector3d earthRateNav(double latitude);
Eigen::Vector3d earthRateNavOf(double sinLatitude, double cosLatitude);

/// Transport rate omega_en^n for a velocity v^n (ENU); the second of the radii of
/// curvature plus the height (R_M + h, R_N + h) and tan L.
Eigen::Vector3d transportRateNav(const Site& site, const Eigen::Vector3d& velocityNav);
Eigen::Vector3d transportRateNavOf(double meridianPlusHeight, double primeVerticalPlusHeight, double tanLatitude,
                                   const Eigen::Vector3d& velocityNav);

}  // namespace imucal::earth
