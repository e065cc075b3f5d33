// The analytic tail of the retardation functions against quadrature.
#include "seastrip/memory/retardation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/core/constants.hpp"

namespace {

using namespace seastrip;

TEST(Tail, CosineIntegralMatchesQuadrature) {
  for (int n : {2, 3, 5, 8}) {
    for (double t : {0.0, 0.3, 4.0, 25.0}) {
      const memory::Tail tail{3.0, 2.5, n};
      // Quadrature of c w^-n cos(w t) from 3 to 3 + 4000 with a fine midpoint rule; beyond that
      // the remainder is below c W^{1-n} / (n - 1) with W = 4003.
      double sum = 0.0;
      const double h = 1e-3;
      for (double w = 3.0 + 0.5 * h; w < 4003.0; w += h) sum += 2.5 * std::pow(w, -n) * std::cos(w * t) * h;
      const double remainder_bound = 2.5 * std::pow(4003.0, 1.0 - n) / (n - 1.0);
      EXPECT_NEAR(memory::tail_cosine_integral(tail, t), sum, 2e-7 + 1.2 * remainder_bound) << "n " << n << " t " << t;
    }
  }
}

}  // namespace
