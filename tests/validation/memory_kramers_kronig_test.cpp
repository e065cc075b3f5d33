// Kramers-Kronig consistency of the retardation functions: a(omega) and b(omega) rebuilt from
// K(t) against the BEM values for a semicircle and a rectangle (issue 5: within 2 % of the BEM
// values for omega >= 0.1 omega_peak), and K(0) against the integral of the damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "seastrip/core/constants.hpp"
#include "seastrip/memory/retardation.hpp"
#include "seastrip/memory/state_space.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace {

using namespace seastrip;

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
  // For docs/validation (scripts/plot_validation.py): K(t) and the rebuilt coefficients.
  if (const char* dir = std::getenv("SEASTRIP_VALIDATION_OUTPUT")) {
    std::filesystem::create_directories(dir);
    std::ofstream kernel(std::filesystem::path(dir) / (std::string(name) + "_kernels.csv"));
    kernel << "t,K22,K33,K44,K24\n";
    for (std::size_t n = 0; n < k.samples(); n += 4) {
      kernel << static_cast<double>(n) * k.time_step() << ',' << k.sample(0, 0, n) << ',' << k.sample(1, 1, n) << ',' << k.sample(2, 2, n)
             << ',' << k.sample(0, 2, n) << '\n';
    }
    std::ofstream coefficients(std::filesystem::path(dir) / (std::string(name) + "_kramers_kronig.csv"));
    coefficients << "omega,a22,a22_rebuilt,b22,b22_rebuilt,a33,a33_rebuilt,b33,b33_rebuilt\n";
    for (std::size_t i = 0; i < data.omegas.size(); i += 3) {
      const auto a = k.rebuilt_added_mass(data.omegas[i]);
      const auto b = k.rebuilt_damping(data.omegas[i]);
      coefficients << data.omegas[i] << ',' << data.added_mass[i](0, 0) << ',' << a(0, 0) << ',' << data.damping[i](0, 0)
                   << ',' << b(0, 0) << ',' << data.added_mass[i](1, 1) << ',' << a(1, 1) << ','
                   << data.damping[i](1, 1) << ',' << b(1, 1) << '\n';
    }
  }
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

// The state-space engine: each K_kj fitted to 0.1 % (L2, the default target) by a stable realisation of automatic
// order; its transfer function rebuilds b(omega) and, with a_inf, a(omega).
void check_state_space(const geometry::Section& section, const char* name) {
  bem2d::SolverOptions options;
  options.water_density = 1000.0;
  const bem2d::SectionSolver solver(section, options);
  const auto data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver, 300));
  const memory::RetardationFunctions k(data);
  const memory::StateSpaceRadiation ss(k, {}, data.omegas);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (!k.active(i, j)) continue;
      const auto& e = ss.entry(i, j);
      double b_error = 0.0, b_scale = 0.0, a_error = 0.0, a_scale = 0.0;
      for (std::size_t f = 0; f < data.omegas.size(); ++f) {
        const auto h = e.transfer(data.omegas[f]);
        b_error = std::max(b_error, std::abs(h.real() - data.damping[f](i, j)));
        b_scale = std::max(b_scale, std::abs(data.damping[f](i, j)));
        const double a = data.added_mass_infinite(i, j) + h.imag() / data.omegas[f];
        a_error = std::max(a_error, std::abs(a - data.added_mass[f](i, j)));
        a_scale = std::max(a_scale, std::abs(data.added_mass[f](i, j)));
      }
      std::printf("  %s K%d%d: order %d, fit error %.2f %%, b error %.2f %%, a error %.2f %%, min b %.3f\n", name,
                  i + 2, j + 2, e.order(), 100.0 * e.fit_error, 100.0 * b_error / b_scale,
                  100.0 * a_error / a_scale, e.minimum_damping);
      EXPECT_TRUE(e.stable);
      EXPECT_LE(e.fit_error, 0.001);
      EXPECT_GT(e.minimum_damping, -0.01);  // passive to 1 % of the damping scale
      EXPECT_LT(b_error / b_scale, 0.02) << name << i << j;
      EXPECT_LT(a_error / a_scale, 0.05) << name << i << j;
    }
  }
}

TEST(StateSpace, SemicircleAndRectangle) {
  check_state_space(geometry::Section::semicircle(1.0), "semicircle");
  check_state_space(geometry::Section::rectangle(2.0, 1.0), "rectangle");
}

TEST(KramersKronig, SemicircleAndRectangle) {
  check_kramers_kronig(geometry::Section::semicircle(1.0), "semicircle");
  check_kramers_kronig(geometry::Section::rectangle(2.0, 1.0), "rectangle");
}

}  // namespace

namespace {

// In finite depth heave's damping does not vanish as omega -> 0, and the kernel's integral
// int_0^inf K(t) dt, the limit of Lambda(t) = int_0^t K (the final value of Lambda's transform
// m(omega) - a_inf = a - a_inf - i b / omega), is b(0): Lambda does not decay, which is why the
// ship's time domain at speed is refused in finite depth (docs/theory/timedomain.md, "Finite
// depth"). Sway's b vanishes like K there, and in deep water both vanish with b(0): their
// integrals are zero. A 2 m x 1 m box at h/T 1.5 against the largest b: heave within 0.07 % of
// the b(0) the solver gives far below the grid; deep water sway 4e-7 %, heave 1.2 % (its b falls
// slowly to 0 below the grid's lowest frequency).
TEST(KramersKronig, TheKernelsIntegralIsTheZeroFrequencyDamping) {
  const auto section = geometry::Section::rectangle(2.0, 1.0);
  for (double depth : {waves::deep_water, 1.5}) {
    bem2d::SolverOptions options;
    options.water_density = 1000.0;
    options.water_depth = depth;
    options.reference_point = {0.0, section.properties().centroid_z};
    const bem2d::SectionSolver solver(section, options);
    const auto data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver, 300));
    const memory::RetardationFunctions k(data);
    for (int mode : {0, 1}) {
      double integral = 0.0, largest = 0.0;
      for (std::size_t n = 0; n + 1 < k.samples(); ++n) {
        integral += 0.5 * (k.sample(mode, mode, n) + k.sample(mode, mode, n + 1)) * k.time_step();
      }
      for (const auto& b : data.damping) largest = std::max(largest, b(mode, mode));
      SCOPED_TRACE(::testing::Message() << "depth " << depth << " mode " << mode + 2);
      if (depth < waves::deep_water && mode == 1) {
        // b(0) from the solver itself far below the grid (K T = 3e-4; the grid starts at 2.5e-3).
        const double b_zero = solver.solve({std::sqrt(9.81 * 3e-4), {90.0}, {}, {}}).damping(mode, mode);
        std::printf("  h/T 1.5 heave: int K dt = %.2f, b(0) = %.2f (largest b %.2f)\n", integral, b_zero, largest);
        EXPECT_GT(b_zero, 0.5 * largest);  // heave's b(0) > 0: the case in point
        EXPECT_NEAR(integral, b_zero, 2e-3 * largest);
      } else {  // deep water, and sway in finite depth (b22 vanishes like K)
        EXPECT_NEAR(integral, 0.0, 0.02 * largest);
      }
    }
  }
}

}  // namespace
