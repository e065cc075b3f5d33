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
    if (previous > 0.0) {
      EXPECT_LT(difference, 0.3 * previous) << h;
    }
    previous = difference;
  }
  EXPECT_LT(previous, 1e-3);
}

// The panel-integrated terms (separated into feature matrices and one matrix product) against a
// direct quadrature of the point values: 400 midpoints along each panel, R from smooth_part and the
// bottom image from its closed form. Panels 0.2 m long in a depth of 1.2 m, the shortest
// distance to the keel of the solver's use at h/T = 1.2 with T = 1 m.
TEST(FiniteDepthGreenFunction, PanelInfluenceIsTheIntegralOfThePointValues) {
  const double h = 1.2, big_k = 1.3;
  const std::vector<Point2> fields{{0.1, -0.95}, {-0.8, 0.0}, {0.9, -0.4}};
  const std::vector<Point2> normals{{0.0, -1.0}, {0.0, 1.0}, {0.6, -0.8}};
  const std::vector<SourcePanel> sources{{{0.3, -1.0}, {0.5, -1.0}}, {{1.0, -0.2}, {1.0, -0.4}}, {{-0.7, -0.5}, {-0.9, -0.45}}};
  const auto influence = finite_depth_influence(big_k, h, fields, normals, sources);
  const FiniteDepthGreenFunction green(big_k, h, 2.0, 1.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    for (std::size_t j = 0; j < sources.size(); ++j) {
      complex potential = 0.0, derivative = 0.0;
      const int steps = 400;
      const double length = norm(sources[j].end - sources[j].start);
      for (int k = 0; k < steps; ++k) {
        const double f = (k + 0.5) / steps;
        const Point2 q{sources[j].start.y + f * (sources[j].end.y - sources[j].start.y),
                       sources[j].start.z + f * (sources[j].end.z - sources[j].start.z)};
        const auto r = green.smooth_part(fields[i], q);
        const double dy = fields[i].y - q.y, dz = fields[i].z + 2.0 * h + q.z;
        const double r3_squared = dy * dy + dz * dz;
        potential += (length / steps) * (r.value + 0.5 * std::log(r3_squared / (4.0 * h * h)));
        derivative += (length / steps) * (normals[i].y * (r.d_dy + dy / r3_squared) + normals[i].z * (r.d_dz + dz / r3_squared));
      }
      const auto row = static_cast<Eigen::Index>(i), col = static_cast<Eigen::Index>(j);
      worst = std::max({worst, std::abs(influence.potential(row, col) - potential) / length,
                        std::abs(influence.normal_derivative(row, col) - derivative) / length});
    }
  }
  // The midpoint rule's own error at 400 points, (L/400)^2 / 24 times the second derivative, is
  // about 2e-8 here; the 3-point Gauss rule's on R is smaller still.
  EXPECT_LT(worst, 1e-7);
  std::printf("panel influence against 400-point quadrature of the point values: %.2e per unit length\n", worst);
}

}  // namespace
}  // namespace seastrip::bem2d
