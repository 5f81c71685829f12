#pragma once
// The IMU error model (DESIGN.md section 4, paper eqs. 4-5), 21 terms, or 30 with the
// gyro's g-sensitivity (README, "Gyro g-sensitivity"):
//
//     gyro:  w~ = (I + dKg) w + Bg + G f + ng   dKg: full 3x3 (9 terms), G: full 3x3
//     acc:   f~ = (I + dKa) f + Ba + na         dKa: lower triangular (6 terms)
//
// with w and f the true rate and specific force. Diagonals of dKg, dKa are scale-factor
// errors, off-diagonals non-orthogonality. The lower-triangular dKa defines the body
// frame (x along the x accelerometer, y in the accelerometer x-y plane). G is a rate
// error per specific force (rad/s per m/s^2); a spec without g-sensitivity keeps it 0
// and every file, table and plot shows the first 21 terms only.

#include <array>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "imucal/model/imu_sample.h"
#include "imucal/model/units.h"

namespace imucal {

/// The terms of the paper's model (DESIGN.md section 4), then the nine of G.
inline constexpr int kBaseTermCount = 21;
inline constexpr int kGSensitivityTermCount = 9;
inline constexpr int kTermCount = kBaseTermCount + kGSensitivityTermCount;
inline constexpr int kGSensitivityOffset = kBaseTermCount;  ///< index of Gxx
using TermVector = Eigen::Matrix<double, kTermCount, 1>;

/// How many terms a model has: 21, or 30 with the gyro's g-sensitivity. The terms
/// beyond it are 0 (and their sigma 0) wherever a vector holds them.
inline constexpr int termCount(bool gSensitivity) { return gSensitivity ? kTermCount : kBaseTermCount; }

/// What files and tables show of a vector of terms: 30 where any G term is not 0 (a
/// model with g-sensitivity), otherwise 21.
int termCountOf(const TermVector& values);

/// error / sigma per term, 0 where sigma is 0 (the terms a model does not have).
TermVector inSigmas(const TermVector& error, const TermVector& sigma);

/// Term names in state order (DESIGN.md section 9): JSON keys, CSV columns, table rows.
/// G is named column by column like dKg: Gyx is the y rate error per x specific force.
inline constexpr std::array<std::string_view, kTermCount> kTermNames = {
    "Bgx",  "Bgy",  "Bgz",  "Bax",  "Bay",  "Baz",  "Kgxx", "Kgyx", "Kgzx", "Kgxy",
    "Kgyy", "Kgzy", "Kgxz", "Kgyz", "Kgzz", "Kaxx", "Kayx", "Kazx", "Kayy", "Kazy",
    "Kazz", "Gxx",  "Gyx",  "Gzx",  "Gxy",  "Gyy",  "Gzy",  "Gxz",  "Gyz",  "Gzz"};

/// The index of a term name in kTermNames, if it is one.
std::optional<int> termIndex(std::string_view name);

/// What kind of quantity a term is; decides its display unit and its prior.
enum class TermKind { GyroBias, AccelBias, ScaleFactor, NonOrthogonality, GSensitivity };
TermKind termKind(int index);

/// The unit a term is shown in: deg/h, ug, ppm or arcsec (paper, Table 2), deg/h/g.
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
  Eigen::Matrix3d gSensitivity = Eigen::Matrix3d::Zero(); ///< G, full (rad/s per m/s^2)

  /// The 30 terms in state order (DESIGN.md section 4, states 9-29; G at 30-38).
  TermVector toVector() const;
  /// Inverse of toVector(); the upper triangle of dKa is zero.
  static ErrorTerms fromVector(const TermVector& v);

  /// Sensor output from the true input (noise-free part of eqs. 4-5): the gyro's from
  /// the true rate and specific force.
  Eigen::Vector3d applyGyro(const Eigen::Vector3d& omega, const Eigen::Vector3d& f) const;
  Eigen::Vector3d applyAccel(const Eigen::Vector3d& f) const;
  /// The true input from the sensor output: f = (I + dKa)^-1 (f~ - Ba), and
  /// w = (I + dKg)^-1 (w~ - Bg - G f) with that true f.
  Eigen::Vector3d compensateGyro(const Eigen::Vector3d& measured, const Eigen::Vector3d& f) const;
  Eigen::Vector3d compensateAccel(const Eigen::Vector3d& measured) const;
};

/// A log's samples compensated with a set of terms (what `imucal apply` writes), the
/// two inverses computed once. A gyro axis clipped at its full scale `gyroRange` (rad/s,
/// gyroClipped) cannot be corrected: it is left at full scale, so that the corrected log
/// shows it clipped where the raw one did (0: no range given).
class SampleCompensation {
 public:
  explicit SampleCompensation(const ErrorTerms& terms, double gyroRange = 0.0);
  ImuSample operator()(ImuSample sample) const;
  /// The specific force (I + dKa)^-1 (f~ - Ba).
  Eigen::Vector3d force(const Eigen::Vector3d& accel) const { return accelInverse_ * (accel - terms_.accelBias); }
  /// The rate (I + dKg)^-1 (w~ - Bg - G f), f the compensated specific force.
  Eigen::Vector3d rate(const Eigen::Vector3d& gyro, const Eigen::Vector3d& f) const {
    return gyroInverse_ * (gyro - terms_.gyroBias - terms_.gSensitivity * f);
  }
  const Eigen::Matrix3d& gyroInverse() const { return gyroInverse_; }  ///< (I + dKg)^-1

 private:
  ErrorTerms terms_;
  double gyroRange_;
  Eigen::Matrix3d gyroInverse_, accelInverse_;
};

/// The terms of a unit from two calibrations in series (DESIGN.md section 12.3):
/// `first` of the raw output, `second` of the output compensated with `first`. With
/// m = (I + K) x + b: I + K = (I + K1)(I + K2) and b = b1 + (I + K1) b2, exactly; a
/// lower-triangular dKa stays lower triangular. The gyro's G f term sees the specific
/// force compensated by `first`, (I + Ka2) f + ba2, so that
///     bg = bg1 + (I + Kg1) bg2 + G1 ba2,   G = (I + Kg1) G2 + G1 (I + Ka2).
ErrorTerms compose(const ErrorTerms& first, const ErrorTerms& second);

using TermMatrix = Eigen::Matrix<double, kTermCount, kTermCount>;
/// d compose(first, second) / d second in state order. compose() is affine in
/// `second`, so this carries a covariance of `second` exactly: J P J'.
TermMatrix composeJacobian(const ErrorTerms& first);

}  // namespace imucal
