// The analytic tail of the retardation functions against quadrature, the fast transforms behind
// K(t) and the Kramers-Kronig report against the segment-by-segment formulas they replace, and
// the radiation coefficients alone against the full radiation data.
#include "seastrip/memory/retardation.hpp"

#include "../../../src/core/vector_lanes.hpp"
#include "../../../src/memory/kernel_transforms.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstring>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/section.hpp"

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

// Re E_n(-i x) at large x, where tail_shape sums the asymptotic series, against the continued
// fraction of DLMF 8.19.17 evaluated here in long double (modified Lentz), for fit_tail's
// exponents: agreement to 1e-15 of |E_n| ~ 1/x, from the switch at x = 100 to 2e4.
TEST(Tail, ShapeAtLargeArgumentsMatchesTheContinuedFraction) {
  using long_complex = std::complex<long double>;
  const auto continued_fraction = [](int n, long double x) {
    const long_complex z(0.0L, -x);
    long_complex b = z + static_cast<long double>(n), c = 1e300L, d = 1.0L / b, h = d;
    for (int i = 1; i < 1000; ++i) {
      const long double a = -static_cast<long double>(i) * static_cast<long double>(n - 1 + i);
      b += 2.0L;
      d = 1.0L / (a * d + b);
      c = b + a / c;
      const long_complex delta = c * d;
      h *= delta;
      if (std::abs(delta - 1.0L) < 1e-19L) break;
    }
    return (h * std::exp(-z)).real();
  };
  for (int n : {2, 3, 5, 8, 12}) {
    for (double x : {100.0, 100.5, 137.0, 250.0, 999.0, 4321.0, 20000.0}) {
      const double reference = static_cast<double>(continued_fraction(n, x));
      EXPECT_NEAR(memory::detail::tail_shape(n, x), reference, 1e-15 / x) << "n " << n << " x " << x;
    }
  }
}

// A damping-like curve on a uniform grid (b rising from 0, a peak, an omega^-3 tail), as the BEM gives.
std::vector<double> damping_like(const std::vector<double>& omegas) {
  std::vector<double> b;
  for (double w : omegas) b.push_back(w * w / (1.0 + std::pow(w / 1.3, 5.0)));
  return b;
}

TEST(KernelTransforms, TelescopedCosineTransformEqualsTheSegmentSum) {
  std::vector<double> omegas;
  for (int i = 0; i < 200; ++i) omegas.push_back(0.2 + 0.05 * i);
  const auto b = damping_like(omegas);
  const memory::Tail tail = memory::fit_tail(omegas, b);
  const memory::detail::CosineTransformAtTimes fast(omegas, b, 0.0, tail);
  std::vector<double> c, s;
  double scale = 0.0, worst = 0.0;
  for (double t = 0.0; t < 300.0; t += 0.0371) {  // through the switch at t = 0.05 / 0.05 = 1 s
    memory::detail::trig_tables(omegas, t, c, s);
    const double reference = memory::detail::cosine_transform(omegas, b, 0.0, tail, t, c, s);
    scale = std::max(scale, std::abs(reference));
    worst = std::max(worst, std::abs(fast(t, c, s) - reference));
  }
  EXPECT_LT(worst, 1e-12 * scale);
}

// The bound that lets the tabulation stop early: |K(t')| <= bound_beyond(t) for every t' >= t,
// with a tail (b ~ omega^-3 fitted) and without one (b cut at the last frequency), and with a
// noisy b (what a BEM gives: the slope jumps d_i that the bound sums grow).
TEST(KernelTransforms, TheDecayBoundHoldsAtEveryLaterTime) {
  std::vector<double> omegas;
  for (int i = 0; i < 200; ++i) omegas.push_back(0.2 + 0.02 * i);
  auto noisy = damping_like(omegas);
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i] *= 1.0 + 1e-3 * std::sin(7.0 * static_cast<double>(i));
  const std::vector<std::pair<std::vector<double>, memory::Tail>> cases{
      {damping_like(omegas), memory::fit_tail(omegas, damping_like(omegas))}, {damping_like(omegas), memory::Tail{}}, {noisy, memory::fit_tail(omegas, noisy)}};
  for (std::size_t which = 0; which < cases.size(); ++which) {
    const auto& [b, tail] = cases[which];
    const memory::detail::CosineTransformAtTimes transform(omegas, b, 0.0, tail);
    std::vector<double> c, s;
    double later_largest = 0.0;  // max |K(t')| over t' >= t, from the end backwards
    std::vector<std::pair<double, double>> samples;
    for (double t = 2.6; t < 400.0; t += 0.0433) {
      memory::detail::trig_tables(omegas, t, c, s);
      samples.emplace_back(t, std::abs(transform(t, c, s)));
    }
    int checked = 0;
    for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
      later_largest = std::max(later_largest, it->second);
      ASSERT_TRUE(transform.telescopes_at(it->first));
      ASSERT_LE(later_largest, transform.bound_beyond(it->first)) << "t = " << it->first << " case " << which << " tail " << tail.coefficient << " n " << tail.exponent;
      ++checked;
    }
    EXPECT_GT(checked, 9000);
  }
}

// Stopping early keeps the same cut-off and the same kept values, to the bit.
TEST(KernelTransforms, TabulationStoppedAtTheBoundKeepsTheSameKernels) {
  std::vector<double> omegas;
  for (int i = 0; i < 200; ++i) omegas.push_back(0.2 + 0.02 * i);
  const std::array<std::vector<double>, 1> b{damping_like(omegas)};
  const std::array<memory::Tail, 1> tails{memory::fit_tail(omegas, b[0])};
  const std::array<bool, 1> active{true};
  const double dt = 0.02, cutoff = 1e-3;
  const std::size_t total = 40000;  // 800 s
  std::array<std::vector<double>, 1> full, stopped;
  memory::detail::tabulate_kernels(omegas, b, tails, active, dt, total, full);
  memory::detail::tabulate_kernels(omegas, b, tails, active, dt, total, stopped, {}, cutoff);
  ASSERT_EQ(full[0].size(), total);
  EXPECT_LT(stopped[0].size(), total / 2) << "the bound did not end the tabulation early";
  const std::size_t kept = memory::detail::cutoff_samples(full, active, cutoff);
  ASSERT_EQ(memory::detail::cutoff_samples(stopped, active, cutoff), kept);
  for (std::size_t n = 0; n < kept; ++n) ASSERT_EQ(stopped[0][n], full[0][n]) << n;
}

// Entries whose tails share exponent and start share one tail shape per sample: tabulated
// together, each kernel is the one tabulated alone, to the bit (each entry's cosine sum is its
// own, whatever the number of entries), also beside an entry with another exponent (a shape
// taken from the wrong exponent would be off by the tail's share, 1e-4 and more).
TEST(KernelTransforms, EntriesSharingATailShapeGiveTheirOwnKernels) {
  std::vector<double> omegas;
  for (int i = 0; i < 200; ++i) omegas.push_back(0.2 + 0.02 * i);
  std::array<std::vector<double>, 3> b{damping_like(omegas), damping_like(omegas), {}};
  for (double& v : b[1]) v *= -0.37;
  for (double w : omegas) b[2].push_back(w * w / (1.0 + std::pow(w / 1.1, 7.0)));
  std::array<memory::Tail, 3> tails;
  for (int e = 0; e < 3; ++e) tails[e] = memory::fit_tail(omegas, b[e]);
  ASSERT_EQ(tails[0].exponent, tails[1].exponent);
  ASSERT_NE(tails[0].exponent, tails[2].exponent);
  std::array<std::vector<double>, 3> together;
  memory::detail::tabulate_kernels(omegas, b, tails, std::array<bool, 3>{true, true, true}, 0.02, 3000, together);
  for (int e = 0; e < 3; ++e) {
    std::array<bool, 3> only{};
    only[e] = true;
    std::array<std::vector<double>, 3> alone;
    memory::detail::tabulate_kernels(omegas, b, tails, only, 0.02, 3000, alone);
    ASSERT_EQ(alone[e].size(), together[e].size());
    for (std::size_t n = 0; n < alone[e].size(); ++n) ASSERT_EQ(alone[e][n], together[e][n]) << "entry " << e << " sample " << n;
  }
}

// The loops over the frequencies at every sample (trig_lanes.hpp) have two builds, the
// four-lane one for AVX2: the kernels, with tails and early times, and the Kramers-Kronig sums
// of several series must be the same to the bit in both.
TEST(KernelTransforms, FourLaneBuildGivesTheSameKernelsAndSumsToTheBit) {
  if (!core::detail::four_lane_kernels()) GTEST_SKIP() << "this processor runs the two-lane build only";
  std::vector<double> omegas;
  for (int i = 0; i < 203; ++i) omegas.push_back(0.05 + 0.0213 * i);  // not a multiple of four
  std::array<std::vector<double>, 3> b{damping_like(omegas), damping_like(omegas), {}};
  for (double& v : b[1]) v *= -0.37;
  for (double w : omegas) b[2].push_back(w * w / (1.0 + std::pow(w / 1.1, 7.0)));
  std::array<memory::Tail, 3> tails;
  for (int e = 0; e < 3; ++e) tails[e] = memory::fit_tail(omegas, b[e]);
  const std::array<bool, 3> active{true, true, true};
  std::array<std::array<std::vector<double>, 3>, 2> kernels;
  std::array<Eigen::MatrixXd, 2> cosine, sine;
  for (int build = 0; build < 2; ++build) {
    core::detail::allow_four_lane_kernels(build == 1);
    memory::detail::tabulate_kernels(omegas, b, tails, active, 0.021, 5000, kernels[build]);
    memory::detail::fourier_of_samples_batch({&kernels[build][0], &kernels[build][1], &kernels[build][2]}, 0.021, omegas,
                                             cosine[build], sine[build]);
  }
  core::detail::allow_four_lane_kernels(true);
  for (int e = 0; e < 3; ++e) {
    ASSERT_EQ(kernels[0][e].size(), kernels[1][e].size());
    EXPECT_EQ(std::memcmp(kernels[0][e].data(), kernels[1][e].data(), sizeof(double) * kernels[0][e].size()), 0) << "entry " << e;
  }
  EXPECT_EQ(std::memcmp(cosine[0].data(), cosine[1].data(), sizeof(double) * static_cast<std::size_t>(cosine[0].size())), 0);
  EXPECT_EQ(std::memcmp(sine[0].data(), sine[1].data(), sizeof(double) * static_cast<std::size_t>(sine[0].size())), 0);
}

TEST(KernelTransforms, TrigRecurrenceStaysOnTheExactValues) {
  const std::vector<double> omegas{0.01, 0.7, 3.3, 41.0};
  memory::detail::TrigRecurrence trig(omegas, 0.013);
  std::vector<double> c, s;
  double worst = 0.0;
  for (int n = 0; n < 5000; ++n) {
    trig.next();
    memory::detail::trig_tables(omegas, n * 0.013, c, s);
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      worst = std::max({worst, std::abs(trig.cosines()[i] - c[i]), std::abs(trig.sines()[i] - s[i])});
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(KernelTransforms, BatchedFourierOfSamplesEqualsTheSegmentSum) {
  const double dt = 0.02;
  std::vector<double> first, second;
  for (int n = 0; n < 3000; ++n) {
    const double t = n * dt;
    first.push_back(std::exp(-0.3 * t) * std::cos(2.1 * t));
    second.push_back(0.5 * std::exp(-0.1 * t) * std::sin(0.9 * t) + (n == 0 ? 0.4 : 0.0));  // a jump at 0 too
  }
  const std::vector<double> omegas{0.01, 0.049, 0.06, 0.5, 2.1, 7.0, 40.0, 150.0};  // omega dt from 2e-4 to 3
  Eigen::MatrixXd cosine, sine;
  memory::detail::fourier_of_samples_batch({&first, &second}, dt, omegas, cosine, sine);
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const auto [c1, s1] = memory::detail::fourier_of_samples(first, dt, omegas[i]);
    const auto [c2, s2] = memory::detail::fourier_of_samples(second, dt, omegas[i]);
    EXPECT_NEAR(cosine(0, i), c1, 1e-12) << omegas[i];
    EXPECT_NEAR(sine(0, i), s1, 1e-12) << omegas[i];
    EXPECT_NEAR(cosine(1, i), c2, 1e-12) << omegas[i];
    EXPECT_NEAR(sine(1, i), s2, 1e-12) << omegas[i];
  }
}

// A ship's memory solves the radiation problems alone (compute_radiation_coefficients); the
// section's time domain solves them with a heading's diffraction problem and the side points
// (compute_radiation_data). The radiation solutions must not depend on the other right-hand
// sides solved with them: the same a, b and a_inf to the bit, on both parity blocks and on the
// full contour's single system.
TEST(RadiationCoefficients, EqualTheFullRadiationDataToTheBit) {
  geometry::SectionInput full;
  full.points = geometry::Section::lewis(20.0, 8.0, 0.9).full_contour();
  full.source = "Lewis form, full contour";
  for (const auto& section : {geometry::Section::lewis(20.0, 8.0, 0.9), geometry::Section(full)}) {
    bem2d::SolverOptions options;
    options.panelling.panel_count = 24;
    const bem2d::SectionSolver solver(section, options);
    const auto omegas = memory::automatic_frequency_grid(solver, 16);
    const auto reference = memory::compute_radiation_data(solver, omegas);
    const auto alone = memory::compute_radiation_coefficients(solver, omegas);
    ASSERT_EQ(alone.omegas, omegas);
    ASSERT_EQ(alone.added_mass.size(), omegas.size());
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      EXPECT_EQ(alone.added_mass[i], reference.added_mass[i]) << "omega " << omegas[i];
      EXPECT_EQ(alone.damping[i], reference.damping[i]) << "omega " << omegas[i];
    }
    EXPECT_EQ(alone.added_mass_infinite, reference.added_mass_infinite);
    EXPECT_EQ(alone.side_y, reference.side_y);
    EXPECT_EQ(alone.length_scale, reference.length_scale);
    EXPECT_TRUE(alone.excitation.empty() && alone.side_elevation.empty() && alone.side_diffracted_elevation.empty());
  }
}

// The report of one entry (what a ship's memory prints for heave) is that entry's line of the
// full report; an entry that is zero by symmetry (sway-heave of a symmetric section) has none.
TEST(RadiationCoefficients, OneEntrysKramersKronigErrorIsItsLineOfTheFullReport) {
  bem2d::SolverOptions options;
  options.panelling.panel_count = 24;
  const bem2d::SectionSolver solver(geometry::Section::lewis(20.0, 8.0, 0.9), options);
  const auto data = memory::compute_radiation_coefficients(solver, memory::automatic_frequency_grid(solver, 100));
  const memory::RetardationFunctions kernels(data);
  const auto all = kernels.kramers_kronig(data, 0.3);
  ASSERT_GE(all.size(), 3u);
  for (const auto& e : all) {
    const auto alone = kernels.kramers_kronig(data, 0.3, e.k, e.j);
    ASSERT_TRUE(alone.has_value()) << e.k << e.j;
    EXPECT_NEAR(alone->damping, e.damping, 1e-12) << e.k << e.j;
    EXPECT_NEAR(alone->added_mass, e.added_mass, 1e-12) << e.k << e.j;
  }
  EXPECT_FALSE(kernels.active(0, 1));
  EXPECT_FALSE(kernels.kramers_kronig(data, 0.3, 0, 1).has_value());
  EXPECT_THROW((void)kernels.kramers_kronig(data, 0.3, 3, 1), InputError);
}

}  // namespace
