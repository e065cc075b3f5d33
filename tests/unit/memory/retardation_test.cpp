// Retardation functions: the analytic tail integral against quadrature, K(0) against the
// integral of the damping, and the Kramers-Kronig reconstruction for a semicircle and a
// rectangle (issue: a and b rebuilt from K within 2 % of the BEM values, omega >= 0.1 omega_peak).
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

struct Case {
  const char* name;
  geometry::Section section;
};

void check_kramers_kronig(const geometry::Section& section, const char* name) {
  bem2d::SolverOptions options;
  options.water_density = 1000.0;
  options.reference_point = {0.0, section.properties().centroid_z};
  const bem2d::SectionSolver solver(section, options);
  const auto data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver, 300));
  const memory::RetardationFunctions k(data);
  // K(0) = (2/pi) int b d omega (trapezoid on the same grid, tail included).
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < data.omegas.size(); ++i) {
    integral += 0.5 * (data.damping[i](1, 1) + data.damping[i + 1](1, 1)) * (data.omegas[i + 1] - data.omegas[i]);
  }
  integral += 0.5 * data.damping[0](1, 1) * data.omegas[0];
  integral += memory::tail_cosine_integral(k.tail(1, 1), 0.0);
  EXPECT_NEAR(k.sample(1, 1, 0), 2.0 / pi * integral, 1e-6 * std::abs(integral));
  // Peak frequency of each damping entry; check omega >= 0.1 omega_peak.
  double peak_omega = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < data.omegas.size(); ++i) {
    if (data.damping[i](1, 1) > peak) {
      peak = data.damping[i](1, 1);
      peak_omega = data.omegas[i];
    }
  }
  for (const auto& e : k.kramers_kronig(data, 0.1 * peak_omega)) {
    std::printf("  %s K%d%d: a rebuilt %.2f %%, b rebuilt %.2f %% (cut-off %.2f s, tail n = %d)\n", name, e.k + 2,
                e.j + 2, 100.0 * e.added_mass, 100.0 * e.damping, k.cutoff_time(), k.tail(e.k, e.j).exponent);
    EXPECT_LT(e.added_mass, 0.02) << name << " a" << e.k + 2 << e.j + 2;
    EXPECT_LT(e.damping, 0.02) << name << " b" << e.k + 2 << e.j + 2;
  }
}

TEST(KramersKronig, SemicircleAndRectangle) {
  check_kramers_kronig(geometry::Section::semicircle(1.0), "semicircle");
  check_kramers_kronig(geometry::Section::rectangle(2.0, 1.0), "rectangle");
}

}  // namespace
