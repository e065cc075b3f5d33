// The finite-depth Green function (bem2d/finite_depth_green_function.hpp) against properties it
// must have whatever its representation: John's eigenfunction series away from the source's
// vertical, the free-surface and bottom conditions and reciprocity near it, and its limits.
#include "seastrip/bem2d/finite_depth_green_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../support/finite_depth_series.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;

double largest_difference(const GreenValue& a, const GreenValue& b) {
  return std::max({std::abs(a.value - b.value), std::abs(a.d_dy - b.d_dy), std::abs(a.d_dz - b.d_dz)});
}

TEST(FiniteDepthDispersion, RootsSatisfyTheDispersionRelation) {
  for (double kh : {1e-4, 0.01, 0.3, 1.0, 3.0, 10.0, 19.9, 50.0}) {
    const double h = 7.0;
    const double big_k = kh / h;
    const double k0 = waves::propagating_wave_number(big_k, h);
    EXPECT_NEAR(k0 * std::tanh(k0 * h), big_k, 1e-14 * big_k) << "K h = " << kh;
    EXPECT_GE(k0, big_k);
  }
  // Shallow water: omega = k sqrt(g h) (1 - (kh)^2 / 6 + ...), so k = omega / sqrt(g h) (1 + (kh)^2 / 6);
  // deep water: K.
  const double shallow = 0.01 / std::sqrt(9.81 * 2.0);
  const double kh = shallow * 2.0;
  EXPECT_NEAR(waves::wave_number(0.01, 2.0, 9.81), shallow * (1.0 + kh * kh / 6.0), 1e-9 * shallow);
  EXPECT_EQ(waves::wave_number(1.0, waves::deep_water, 9.81), 1.0 / 9.81);
  EXPECT_NEAR(waves::group_velocity(0.5, 1e-3, 9.81), std::sqrt(9.81 * 1e-3), 1e-6);
}

// Away from the source's vertical the series converges fast and is an independent reference
// (its terms use none of the integral's parts): value and gradient agree to 1e-9.
TEST(FiniteDepthGreenFunction, AgreesWithJohnsSeriesAwayFromTheSource) {
  const double h = 1.0;
  double worst = 0.0;
  for (double big_k : {0.05, 0.7, 3.0, 12.0}) {
    const FiniteDepthGreenFunction green(big_k, h, 3.0, 1.0);
    for (double z : {-0.02, -0.5, -0.97}) {
      for (double zeta : {-0.1, -0.6, -0.9}) {
        for (double dy : {0.25, 1.0, -2.5}) {
          const Point2 field{dy + 0.4, z}, source{0.4, zeta};
          const auto reference = testing::finite_depth_green_series(field, source, big_k, h);
          const double difference = largest_difference(green.value(field, source), reference);
          worst = std::max(worst, difference);
          EXPECT_LT(difference, 1e-9) << "K " << big_k << " z " << z << " zeta " << zeta << " dy " << dy;
        }
      }
    }
  }
  std::printf("finite-depth G against the series: largest difference %.2e\n", worst);
}

// Near the source's vertical, where the series fails, the function still satisfies the
// boundary conditions: G_z = K G on z = 0, G_z = 0 on z = -h, and G(p, q) = G(q, p).
TEST(FiniteDepthGreenFunction, SatisfiesTheBoundaryConditionsAndReciprocityNearTheSource) {
  for (double h : {1.2, 3.0}) {
    for (double big_k : {0.1, 1.0, 6.0}) {
      const FiniteDepthGreenFunction green(big_k, h, 2.0, h);
      for (double dy : {0.0, 0.01, 0.2}) {
        const Point2 source{0.3, -0.8};
        const auto surface = green.value({0.3 + dy, 0.0}, source);
        EXPECT_LT(std::abs(surface.d_dz - big_k * surface.value), 1e-9 * std::max(1.0, std::abs(surface.value)))
            << "h " << h << " K " << big_k << " dy " << dy;
        const auto bottom = green.value({0.3 + dy, -h}, source);
        EXPECT_LT(std::abs(bottom.d_dz), 1e-9) << "h " << h << " K " << big_k << " dy " << dy;
        const Point2 field{0.3 + dy, -0.35};
        EXPECT_LT(std::abs(green.value(field, source).value - green.value(source, field).value), 1e-11);
      }
    }
  }
}

// The infinite-frequency limit: G = 0 on the free surface, G_z = 0 on the bottom.
TEST(FiniteDepthGreenFunction, InfiniteFrequencyLimitVanishesOnTheFreeSurface) {
  const double h = 1.5;
  const FiniteDepthGreenFunction green(std::numeric_limits<double>::infinity(), h, 2.0, h);
  for (double dy : {0.0, 0.05, 0.7}) {
    const Point2 source{0.0, -1.1};
    EXPECT_LT(std::abs(green.value({dy, 0.0}, source).value), 1e-10) << dy;
    EXPECT_LT(std::abs(green.value({dy, -h}, source).d_dz), 1e-10) << dy;
  }
}

// Deep water: the finite-depth additions ln(r3 / 2h) + R vanish as h grows, as O(1/h^2).
TEST(FiniteDepthGreenFunction, TendsToTheDeepWaterFunction) {
  const Point2 field{0.5, -0.3}, source{-0.2, -0.6};
  const double big_k = 1.0;
  double previous = 0.0;
  for (double h : {10.0, 20.0, 40.0}) {
    const FiniteDepthGreenFunction green(big_k, h, 1.0, 1.0);
    const double difference = largest_difference(green.value(field, source), free_surface_green_function(field, source, big_k));
    std::printf("h = %4.0f: |G_h - G| = %.3e\n", h, difference);
    if (previous > 0.0) EXPECT_LT(difference, 0.3 * previous) << h;
    previous = difference;
  }
  EXPECT_LT(previous, 1e-3);
}

}  // namespace
}  // namespace seastrip::bem2d
