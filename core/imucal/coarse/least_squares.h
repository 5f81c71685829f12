#pragma once
// Weighted non-linear least squares with a Gaussian prior on each parameter, for the
// coarse stage (multi_position.h): Levenberg-Marquardt (Eigen's unsupported module)
// on the whitened residuals r(x) / sigma stacked over x_i / prior_i, and the
// covariance from the normal matrix at the solution, (J' J)^-1.
//
// The prior keeps the parameters that the data leaves undetermined at 0 with their
// prior sigma, instead of letting them wander along a flat direction.

#include <functional>

#include <Eigen/Core>

namespace imucal {

struct LeastSquaresProblem {
  int parameterCount = 0;
  int residualCount = 0;
  /// Whitened residuals (each divided by its 1-sigma) at x and, when `jacobian` is not
  /// null, their Jacobian d r / d x (residualCount x parameterCount).
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian)> evaluate;
  /// Prior 1-sigma of each parameter around 0; 0 or less: no prior on it.
  Eigen::VectorXd priorSigma;
  /// The independent pieces of information the residuals hold, when fewer than
  /// residualCount (a unit vector's three differences hold two); 0: residualCount.
  double dataDegreesOfFreedom = 0.0;
};

struct LeastSquaresFit {
  Eigen::VectorXd x;
  Eigen::MatrixXd covariance;  ///< (J' J)^-1 with the prior rows, not scaled
  double chiSquare = 0.0;      ///< sum of the data's whitened residuals squared
  /// Data residuals less the parameters the data determines: n - (p - tr(P Lambda0)),
  /// Lambda0 the prior's information.
  double degreesOfFreedom = 0.0;

  /// chi^2 / degrees of freedom: about 1 when the sigmas of the residuals are right.
  double varianceFactor() const;
};

/// Solves from x0. Residual sigmas are the caller's; the covariance is not scaled by the
/// variance factor (the caller decides).
LeastSquaresFit solveLeastSquares(const LeastSquaresProblem& problem, const Eigen::VectorXd& x0);

/// The fit's covariance, chi-square and degrees of freedom at x, as solveLeastSquares
/// gives them at its solution.
LeastSquaresFit leastSquaresAt(const LeastSquaresProblem& problem, const Eigen::VectorXd& x);

/// The objective at x: the whitened residuals and the prior rows, squared and summed.
double leastSquaresCost(const LeastSquaresProblem& problem, const Eigen::VectorXd& x);

}  // namespace imucal
