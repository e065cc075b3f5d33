// Free-surface Green function and panel integrals.
// Reference values: numerics brief 1.1 and 1.2 (checked there against direct quadrature of the
// Wehausen & Laitone PV integral). Identities: free-surface condition, reciprocity, gradient.
#include "seastrip/bem2d/green_function.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

namespace {

using namespace seastrip;
using namespace seastrip::bem2d;
using complex = std::complex<double>;

double relative_error(complex value, complex reference) {
  return std::abs(value - reference) / std::abs(reference);
}

TEST(GreenFunction, ReferenceValues) {
  const double K = 1.0;
  const auto g1 = free_surface_green_function({0.3, -0.5}, {0.0, -1.0}, K);
  EXPECT_LT(relative_error(g1.value, complex(0.5410354379212516, -1.3393513243955921)), 1e-12);
  EXPECT_LT(relative_error(g1.d_dy, complex(0.96009474431134, 0.41430991559821)), 1e-11);
  EXPECT_LT(relative_error(g1.d_dz, complex(2.33507832756050, -1.33935132439559)), 1e-11);
  EXPECT_LT(relative_error(free_surface_green_function({2.0, -0.2}, {-1.0, -0.3}, K).value,
                           complex(0.4518855050134513, 3.772806489126271)),
            1e-12);
  EXPECT_LT(relative_error(free_surface_green_function({0.0, -0.1}, {0.0, -0.4}, K).value,
                           complex(0.04017097333654995, -3.8109445294603597)),
            1e-12);
  EXPECT_LT(relative_error(free_surface_green_function({5.0, -1.0}, {0.0, -0.5}, K).value,
                           complex(-1.3426689781731782, -0.3976853476295602)),
            1e-12);
}

TEST(GreenFunction, FreeSurfaceConditionAndReciprocity) {
  for (double K : {0.05, 1.0, 7.0}) {
    for (double y : {-3.0, -0.4, 0.0, 0.2, 2.5}) {
      for (const Point2 q : {Point2{0.1, -0.3}, Point2{-1.0, -1.5}, Point2{0.0, -0.05}}) {
        const auto g = free_surface_green_function({y, 0.0}, q, K);
        EXPECT_LT(std::abs(g.d_dz - K * g.value), 1e-12 * std::abs(g.value)) << K << " " << y;
        const Point2 p{y, -0.7};
        const complex forward = free_surface_green_function(p, q, K).value;
        const complex backward = free_surface_green_function(q, p, K).value;
        EXPECT_LT(std::abs(forward - backward), 1e-13 * std::abs(forward));
      }
    }
  }
}

TEST(GreenFunction, GradientMatchesFiniteDifferences) {
  const double K = 0.8;
  const Point2 q{0.2, -0.6};
  for (const Point2 p : {Point2{1.3, -0.4}, Point2{-0.7, -1.9}, Point2{0.25, -0.1}}) {
    const double h = 1e-6;
    const auto g = free_surface_green_function(p, q, K);
    const complex dy = (free_surface_green_function({p.y + h, p.z}, q, K).value -
                        free_surface_green_function({p.y - h, p.z}, q, K).value) / (2 * h);
    const complex dz = (free_surface_green_function({p.y, p.z + h}, q, K).value -
                        free_surface_green_function({p.y, p.z - h}, q, K).value) / (2 * h);
    EXPECT_LT(std::abs(dy - g.d_dy), 1e-7 * std::abs(g.d_dy) + 1e-8);
    EXPECT_LT(std::abs(dz - g.d_dz), 1e-7 * std::abs(g.d_dz) + 1e-8);
  }
}

TEST(PanelIntegrals, ReferenceValuesOfTheE1Term) {
  const auto real_e1 = [](Point2 p, Point2 q1, Point2 q2) {
    const double K = 1.0;
    const auto t1 = node_wave_terms(p, q1, K);
    const auto t2 = node_wave_terms(p, q2, K);
    return wave_panel_integrals(p, {0.0, 1.0}, q1, q2, t1, t2, K).real_e1;
  };
  // The first panel straddles the field point (branch-cut crossing); the third touches z = 0.
  EXPECT_NEAR(real_e1({0.1, -0.2}, {-0.5, -0.3}, {0.5, -0.6}), -0.2056491548, 1e-10);
  EXPECT_NEAR(real_e1({2.0, -0.5}, {0.0, -0.1}, {0.3, -0.9}), -0.0297794417, 1e-10);
  EXPECT_NEAR(real_e1({0.0, -0.05}, {0.4, 0.0}, {-0.4, -0.2}), 0.7300803032, 1e-10);
}

// Composite Gauss-Legendre integral of the point Green function along the panel.
complex quadrature_of_green(Point2 p, Point2 q1, Point2 q2, double K) {
  const int pieces = 400;
  complex total = 0.0;
  const double length = norm(q2 - q1);
  for (int k = 0; k < pieces; ++k) {
    const auto integrand = [&](double s) {
      const Point2 q = q1 + (s / length) * (q2 - q1);
      return free_surface_green_function(p, q, K).value;
    };
    const double a = length * k / pieces;
    const double b = length * (k + 1) / pieces;
    total += boost::math::quadrature::gauss<double, 10>::integrate(
                 [&](double s) { return integrand(s).real(); }, a, b) +
             complex(0.0, 1.0) * boost::math::quadrature::gauss<double, 10>::integrate(
                                     [&](double s) { return integrand(s).imag(); }, a, b);
  }
  return total;
}

struct PanelCase {
  Point2 field, q1, q2;
  double K;
};

TEST(PanelIntegrals, PotentialMatchesQuadratureAndDerivativeMatchesFiniteDifferences) {
  const PanelCase cases[] = {
      {{0.3, -0.5}, {-0.2, -0.9}, {0.6, -1.1}, 1.0},    // panel passes below the point (crossing)
      {{1.5, -0.2}, {0.0, -0.1}, {0.2, -0.8}, 2.5},     // well to one side
      {{0.0, -0.4}, {0.0, -0.7}, {0.0, -1.2}, 0.7},     // vertical panel straight below
      {{-0.5, -0.05}, {-0.6, 0.0}, {-0.3, -0.3}, 4.0},  // waterline panel, point near surface
      {{0.2, -0.3}, {0.2, -0.6}, {0.5, -0.6}, 1.3},     // node directly below the point
      {{0.1, -0.3}, {-0.5, 0.0}, {0.5, 0.0}, 1.7},      // lid panel on z = 0 above the point
      {{0.7, 0.0}, {-0.5, 0.0}, {0.5, 0.0}, 1.7},       // lid panel seen from the waterplane
      {{-0.2, 0.0}, {-0.6, -0.4}, {0.3, -0.5}, 2.2},    // hull panel seen from the waterplane
  };
  for (const auto& c : cases) {
    const Point2 normal{0.6, -0.8};
    const auto integrals = panel_integrals(c.field, normal, c.q1, c.q2, c.K);
    const complex reference = quadrature_of_green(c.field, c.q1, c.q2, c.K);
    EXPECT_LT(std::abs(integrals.potential - reference), 1e-9 * std::abs(reference))
        << c.field.y << "," << c.field.z;
    const double h = 1e-6;
    const complex plus = panel_integrals(c.field + h * normal, normal, c.q1, c.q2, c.K).potential;
    const complex minus = panel_integrals(c.field - h * normal, normal, c.q1, c.q2, c.K).potential;
    const complex finite_difference = (plus - minus) / (2.0 * h);
    if (c.field.z == 0.0) continue;  // derivatives are not used on the waterplane (lid rows)
    EXPECT_LT(std::abs(integrals.normal_derivative - finite_difference),
              1e-6 * std::abs(finite_difference) + 1e-7)
        << c.field.y << "," << c.field.z;
  }
}

TEST(PanelIntegrals, SelfPanelRankinePart) {
  // On its own midpoint: integral of ln r = L ln(L/2) - L; principal-value derivative 0.
  const Point2 q1{-0.3, -0.2};
  const Point2 q2{0.1, -0.5};
  const double L = norm(q2 - q1);
  const Point2 mid = 0.5 * (q1 + q2);
  EXPECT_NEAR(log_distance_panel_integral(mid, q1, q2), L * std::log(L / 2) - L, 1e-14);
}

}  // namespace
