// Irregular frequencies: rectangle B/T = 2, first irregular frequency omega sqrt(B/2g) = 1.3087
// (John 1950; numerics brief 2.1). With the lid, a33 and b33 there lie within 1 % of a smooth
// interpolation of their neighbours; without it the solution spikes.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/bem2d/section_solver.hpp"

namespace {

using namespace seastrip;
using bem2d::heave;

constexpr double g = 9.81;
constexpr double beam = 2.0;

struct Sample {
  double a33 = 0.0;
  double b33 = 0.0;
};

// Deviation of the middle sample from the cubic through the four neighbours (equal spacing:
// f(0) ~ (-f(-2h) + 4 f(-h) + 4 f(h) - f(2h)) / 6).
double deviation(const std::vector<double>& f) {
  const double interpolated = (-f[0] + 4.0 * f[1] + 4.0 * f[3] - f[4]) / 6.0;
  return std::abs(f[2] - interpolated) / std::abs(interpolated);
}

std::pair<double, double> deviations(bool lid) {
  bem2d::SolverOptions options;
  options.gravity = g;
  options.remove_irregular_frequencies = lid;
  const bem2d::SectionSolver solver(geometry::Section::rectangle(beam, 1.0), options);
  const double irregular = solver.estimated_irregular_frequencies(1).front();
  EXPECT_NEAR(irregular * std::sqrt(beam / (2.0 * g)), 1.3087, 1e-4);
  const double step = 0.02 * irregular;
  std::vector<double> omegas;
  for (int k = -2; k <= 2; ++k) omegas.push_back(irregular + k * step);
  const auto results = solver.solve_all(omegas, {90.0});
  std::vector<double> a, b;
  for (const auto& r : results) {
    a.push_back(r.added_mass(heave, heave));
    b.push_back(r.damping(heave, heave));
  }
  return {deviation(a), deviation(b)};
}

TEST(IrregularFrequency, LidRemovesTheSpikeOfARectangle) {
  const auto [a_lid, b_lid] = deviations(true);
  const auto [a_bare, b_bare] = deviations(false);
  std::printf("deviation from neighbours at omega_1: lid a33 %.3f %% b33 %.3f %%; no lid a33 %.1f %% b33 %.1f %%\n",
              100 * a_lid, 100 * b_lid, 100 * a_bare, 100 * b_bare);
  EXPECT_LT(a_lid, 0.01);
  EXPECT_LT(b_lid, 0.01);
  EXPECT_GT(std::max(a_bare, b_bare), 0.05) << "without the lid the irregular frequency should show";
}

}  // namespace
