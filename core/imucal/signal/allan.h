#pragma once
// Allan deviation of a rate signal, the standard tool for reading ARW and bias
// instability off a still recording (IEEE Std 952, overlapping estimator).

#include <vector>

namespace imucal {

/// Overlapping Allan deviation at tau = m * dt of samples x (rate units): from the
/// cumulative sum theta, sigma^2 = sum (theta[k+2m] - 2 theta[k+m] + theta[k])^2 /
/// (2 tau^2 (N - 2m)). Returns NaN when the series is shorter than 2m + 1.
double allanDeviation(const std::vector<double>& x, double dt, int m);

}  // namespace imucal
