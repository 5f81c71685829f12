#include "imucal/signal/allan.h"

#include <cmath>
#include <limits>

namespace imucal {

double allanDeviation(const std::vector<double>& x, double dt, int m) {
  const std::size_t n = x.size();
  const std::size_t mm = static_cast<std::size_t>(m);
  if (m < 1 || n < 2 * mm + 1) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> theta(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) theta[k + 1] = theta[k] + x[k] * dt;
  double sum = 0.0;
  const std::size_t terms = n + 1 - 2 * mm;
  for (std::size_t k = 0; k < terms; ++k) {
    const double d = theta[k + 2 * mm] - 2.0 * theta[k + mm] + theta[k];
    sum += d * d;
  }
  const double tau = m * dt;
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(terms)));
}

}  // namespace imucal
