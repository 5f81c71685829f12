#include "imucal/coarse/least_squares.h"

#include <Eigen/Cholesky>
#include <unsupported/Eigen/NonLinearOptimization>

namespace imucal {

namespace {

/// The problem in the form Eigen's Levenberg-Marquardt takes, prior rows appended.
struct Functor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const LeastSquaresProblem& problem;

  int inputs() const { return problem.parameterCount; }
  int values() const { return problem.residualCount + problem.parameterCount; }

  /// Prior rows for the parameters that have one; 0 rows (and 0 in the Jacobian) else.
  double priorWeight(int i) const {
    const double s = problem.priorSigma.size() > i ? problem.priorSigma(i) : 0.0;
    return s > 0.0 ? 1.0 / s : 0.0;
  }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    Eigen::VectorXd r;
    problem.evaluate(x, r, nullptr);
    f.resize(values());
    f.head(problem.residualCount) = r;
    for (int i = 0; i < problem.parameterCount; ++i) f(problem.residualCount + i) = priorWeight(i) * x(i);
    return 0;
  }

  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
    Eigen::VectorXd r;
    Eigen::MatrixXd dr;
    problem.evaluate(x, r, &dr);
    J.setZero(values(), problem.parameterCount);
    J.topRows(problem.residualCount) = dr;
    for (int i = 0; i < problem.parameterCount; ++i) J(problem.residualCount + i, i) = priorWeight(i);
    return 0;
  }
};

}  // namespace

double LeastSquaresFit::varianceFactor() const {
  return degreesOfFreedom > 0.0 ? chiSquare / degreesOfFreedom : 1.0;
}

LeastSquaresFit leastSquaresAt(const LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  const Functor functor{problem};
  LeastSquaresFit fit;
  fit.x = x;
  Eigen::MatrixXd J;
  functor.df(fit.x, J);
  const Eigen::MatrixXd normal = J.transpose() * J;
  fit.covariance = normal.ldlt().solve(Eigen::MatrixXd::Identity(problem.parameterCount, problem.parameterCount));
  Eigen::VectorXd r;
  problem.evaluate(fit.x, r, nullptr);
  fit.chiSquare = r.squaredNorm();
  double priorShare = 0.0;  // tr(P Lambda0): how much of each parameter the prior holds
  for (int i = 0; i < problem.parameterCount; ++i)
    priorShare += fit.covariance(i, i) * functor.priorWeight(i) * functor.priorWeight(i);
  const double data = problem.dataDegreesOfFreedom > 0.0 ? problem.dataDegreesOfFreedom : problem.residualCount;
  fit.degreesOfFreedom = data - (problem.parameterCount - priorShare);
  return fit;
}

double leastSquaresCost(const LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  const Functor functor{problem};
  Eigen::VectorXd f;
  functor(x, f);
  return f.squaredNorm();
}

LeastSquaresFit solveLeastSquares(const LeastSquaresProblem& problem, const Eigen::VectorXd& x0) {
  Functor functor{problem};
  Eigen::LevenbergMarquardt<Functor> lm(functor);
  lm.parameters.factor = 0.1;  // a small first step: the data may have far minima (a turn read as 360 deg more)
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 200 * (problem.parameterCount + 1);
  Eigen::VectorXd x = x0;
  lm.minimize(x);
  return leastSquaresAt(problem, x);
}

}  // namespace imucal
