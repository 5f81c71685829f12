#pragma once
// The accelerometer part of the coarse stage (multi_position.h): bias Ba and the lower-
// triangular dKa from still poses, where the specific force is gravity alone. No
// heading is needed. Two forms:
//
//  * Gravity norm (Tedaldi, Pretto and Menegatti, ICRA 2014): for every pose p,
//        | (I + dKa)^-1 (f~_p - Ba) | = g,
//    nine unknowns, solved by Levenberg-Marquardt with the analytic Jacobian. It needs
//    poses spread over the sphere: on faces alone the non-orthogonality enters the norm
//    only to second order and stays undetermined.
//  * Face vectors (the six-position solution, DESIGN.md section 8, for any number of
//    poses on the six faces): the pose with body axis k up has true specific force
//    +g e_k in the frame of the faces, so f~_p - g s_p e_k = Ba + g s_p S e_k with S the
//    full matrix in that frame; linear least squares in (Ba, S), then I + S = L Q and
//    dKa = L - I (lowerTriangularForm).
//
// Pose sigmas are their measured per-sample scatter over sqrt(samples); the covariance
// is that of the normal matrix, with the spec's prior on each term, scaled by the
// variance factor where the poses scatter more than that (placement, a hand).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "imucal/model/error_model.h"
#include "imucal/signal/held_poses.h"
#include "imucal/sim/rotation_sequence.h"
#include "imucal/model/sensor_spec.h"

namespace imucal {

inline constexpr int kAccelTermCount = 9;  ///< Ba (3), dKa xx yx zx yy zy zz
using AccelTermVector = Eigen::Matrix<double, kAccelTermCount, 1>;
using AccelTermMatrix = Eigen::Matrix<double, kAccelTermCount, kAccelTermCount>;

struct AccelPoseFit {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();  ///< dKa, lower triangular
  AccelTermMatrix covariance = AccelTermMatrix::Zero();
  double normRms = 0.0;          ///< RMS of |f| - g over the poses used, after the fit (m/s^2)
  double varianceFactor = 1.0;   ///< chi^2 per degree of freedom (the sigmas hold max(1, it))
  std::vector<std::size_t> poses;  ///< indices of the poses used
  /// Face-vector fit: the largest angle between a pose's fitted gravity and its face axis
  /// (rad), how far the poses were from lying on their faces. 0 for the norm fit.
  double maxFaceTilt = 0.0;

  /// The terms as a 9-vector (Ba, dKa in state order) and back.
  AccelTermVector vector() const;
  /// Prior sigma over fit sigma per term: how far the poses determine it.
  AccelTermVector determination(const SensorSpec& spec) const;
};

/// The accelerometer prior of the spec in the order of AccelTermVector.
AccelTermVector accelPrior(const SensorSpec& spec);

/// The gravity-norm residuals (|(I + dKa)^-1 (f~_p - Ba)| - g over its sigma) at the
/// terms x and, when `jacobian` is not null, d r / d x.
Eigen::VectorXd gravityNormResiduals(const std::vector<HeldPose>& poses, double gravity, const AccelTermVector& x,
                                     Eigen::MatrixXd* jacobian = nullptr);

/// Gravity-norm fit over all poses.
AccelPoseFit fitGravityNorm(const std::vector<HeldPose>& poses, double gravity, const SensorSpec& spec);

/// The face each pose sits on, where its raw specific force is within `maxTilt` of an
/// axis; nullopt for a free pose.
std::vector<std::optional<SignedAxis>> poseFaces(const std::vector<HeldPose>& poses, double maxTilt);

/// The faces (as "x up", "z down") that no pose sits on; empty when all six have one.
std::vector<std::string> missingFaces(const std::vector<std::optional<SignedAxis>>& faces);

/// Face-vector fit over the poses on a face; needs all six faces (missingFaces empty).
/// Its result holds only where the poses lie on their faces: see maxFaceTilt.
AccelPoseFit fitFaceVectors(const std::vector<HeldPose>& poses, const std::vector<std::optional<SignedAxis>>& faces,
                            double gravity);

/// RMS of |compensated mean specific force| - g over the given poses (m/s^2).
double gravityNormRms(const std::vector<HeldPose>& poses, const std::vector<std::size_t>& used,
                      const Eigen::Vector3d& bias, const Eigen::Matrix3d& matrix, double gravity);

}  // namespace imucal
