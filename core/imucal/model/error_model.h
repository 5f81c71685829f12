#pragma once
// The 21-term IMU error model (DESIGN.md section 4, paper eqs. 4-5):
//
//     gyro:  w~ = (I + dKg) w + Bg + ng        dKg: full 3x3 (9 terms)
//     acc:   f~ = (I + dKa) f + Ba + na        dKa: lower triangular (6 terms)
//
// Diagonals are scale-factor errors, off-diagonals non-orthogonality. The lower-
// triangular dKa defines the body frame (x along the x accelerometer, y in the
// accelerometer x-y plane).

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "imucal/model/imu_sample.h"
#include "imucal/model/units.h"

namespace imucal {

inline constexpr int kTermCount = 21;
using TermVector = Eigen::Matrix<double, kTermCount, 1>;

/// Term names in state order (DESIGN.md section 9): JSON keys, CSV columns, table rows.
inline constexpr std::array<std::string_view, kTermCount> kTermNames = {
    "Bgx",  "Bgy",  "Bgz",  "Bax",  "Bay",  "Baz",  "Kgxx", "Kgyx", "Kgzx", "Kgxy", "Kgyy",
    "Kgzy", "Kgxz", "Kgyz", "Kgzz", "Kaxx", "Kayx", "Kazx", "Kayy", "Kazy", "Kazz"};

/// The index of a term name in kTermNames, if it is one.
std::optional<int> termIndex(std::string_view name);

/// What kind of quantity a term is; decides its display unit and its prior.
enum class TermKind { GyroBias, AccelBias, ScaleFactor, NonOrthogonality };
TermKind termKind(int index);

/// The unit a term is shown in: deg/h, ug, ppm or arcsec (paper, Table 2).
const units::Unit& termDisplayUnit(int index);

/// The (row, column) of dKa entry k of the lower triangle in state order
/// xx yx zx yy zy zz.
inline constexpr std::array<std::array<int, 2>, 6> kAccelLowerEntries = {
    {{0, 0}, {1, 0}, {2, 0}, {1, 1}, {2, 1}, {2, 2}}};

struct ErrorTerms {
  Eigen::Vector3d gyroBias = Eigen::Vector3d::Zero();    ///< Bg (rad/s)
  Eigen::Vector3d accelBias = Eigen::Vector3d::Zero();   ///< Ba (m/s^2)
  Eigen::Matrix3d gyroMatrix = Eigen::Matrix3d::Zero();  ///< dKg, full
  Eigen::Matrix3d accelMatrix = Eigen::Matrix3d::Zero(); ///< dKa, lower triangular

  /// The 21 terms in state order (DESIGN.md section 4, states 9-29).
  TermVector toVector() const;
  /// Inverse of toVector(); the upper triangle of dKa is zero.
  static ErrorTerms fromVector(const TermVector& v);

  /// Sensor output from the true input (noise-free part of eqs. 4-5).
  Eigen::Vector3d applyGyro(const Eigen::Vector3d& omega) const;
  Eigen::Vector3d applyAccel(const Eigen::Vector3d& f) const;
  /// The true input from the sensor output: w = (I + dKg)^-1 (w~ - Bg), likewise f.
  Eigen::Vector3d compensateGyro(const Eigen::Vector3d& measured) const;
  Eigen::Vector3d compensateAccel(const Eigen::Vector3d& measured) const;
};

/// A log's samples compensated with a set of terms (what `imucal apply` writes), the
/// two inverses computed once.
class SampleCompensation {
 public:
  explicit SampleCompensation(const ErrorTerms& terms);
  ImuSample operator()(ImuSample sample) const;

 private:
  ErrorTerms terms_;
  Eigen::Matrix3d gyroInverse_, accelInverse_;
};

/// The terms of a unit from two calibrations in series (DESIGN.md section 12.3):
/// `first` of the raw output, `second` of the output compensated with `first`. With
/// m = (I + K) x + b: I + K = (I + K1)(I + K2) and b = b1 + (I + K1) b2, exactly; a
/// lower-triangular dKa stays lower triangular.
ErrorTerms compose(const ErrorTerms& first, const ErrorTerms& second);

using TermMatrix = Eigen::Matrix<double, kTermCount, kTermCount>;
/// d compose(first, second) / d second in state order. compose() is linear in
/// `second`, so this carries a covariance of `second` exactly: J P J'.
TermMatrix composeJacobian(const ErrorTerms& first);

}  // namespace imucal
