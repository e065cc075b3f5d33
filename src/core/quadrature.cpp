#include "seastrip/core/quadrature.hpp"

#include <cstddef>

namespace seastrip {

std::vector<double> longitudinal_weights(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> w(n, 0.0);
  if (n < 2) return w;
  const auto trapezoid = [&](std::size_t i) {
    const double h = x[i + 1] - x[i];
    w[i] += 0.5 * h;
    w[i + 1] += 0.5 * h;
  };
  if (n == 2) {
    trapezoid(0);
    return w;
  }
  std::size_t i = 0;
  for (; i + 2 < n; i += 2) {
    const double h0 = x[i + 1] - x[i];
    const double h1 = x[i + 2] - x[i + 1];
    if (h1 > 2.0 * h0 || h0 > 2.0 * h1) {
      trapezoid(i);
      trapezoid(i + 1);
      continue;
    }
    const double span = h0 + h1;
    w[i] += span / 6.0 * (2.0 - h1 / h0);
    w[i + 1] += span * span * span / (6.0 * h0 * h1);
    w[i + 2] += span / 6.0 * (2.0 - h0 / h1);
  }
  if (i + 1 < n) {
    // Last interval [x_{n-2}, x_{n-1}] with the quadratic through the last three points.
    const double h0 = x[n - 2] - x[n - 3];
    const double h1 = x[n - 1] - x[n - 2];
    if (h1 > 2.0 * h0 || h0 > 2.0 * h1) {
      trapezoid(n - 2);
    } else {
      w[n - 3] += -h1 * h1 * h1 / (6.0 * h0 * (h0 + h1));
      w[n - 2] += h1 * (3.0 * h0 + h1) / (6.0 * h0);
      w[n - 1] += h1 * (3.0 * h0 + 2.0 * h1) / (6.0 * (h0 + h1));
    }
  }
  return w;
}

}  // namespace seastrip
