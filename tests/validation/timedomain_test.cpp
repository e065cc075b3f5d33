// 2D time domain (Cummins) against the frequency domain and physics, for the thesis triangle
// (tests/data/seed-thesis/README.md) and wall-sided sections. Tolerances are the issue's:
// TD = FD within 1 % in amplitude and 2 deg in phase; irregular significant amplitude within 5 %;
// non-linear = linear within 1 % for a wall-sided section at small amplitude; halving dt changes
// amplitudes by less than 0.5 %.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../support/thesis_sections.hpp"

#include <cmath>
#include <memory>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace {

using namespace seastrip;
using timedomain::RadiationEngine;
using timedomain::SimulationOptions;

constexpr double rho = 1000.0;
constexpr double g = 9.81;

geometry::Section triangle() { return seastrip::testing::thesis_triangle(); }

struct Body {
  geometry::Section section;
  motions2d::SectionBody body;
  double water_depth;
  timedomain::SectionHydrodynamics hydro;
  Body(geometry::Section s, double z_g, double gyradius, double depth = waves::deep_water, bool state_space = true)
      : section(std::move(s)),
        body(motions2d::SectionBody::freely_floating(section.properties(), rho, z_g, gyradius)),
        water_depth(depth),
        hydro([this, state_space] {
          bem2d::SolverOptions options;
          options.water_density = rho;
          options.gravity = g;
          options.water_depth = water_depth;
          return timedomain::prepare_hydrodynamics(section, body.centre_of_gravity, options, 90.0, state_space,
                                                   memory::section_state_space_options(water_depth));
        }()) {}
};

// The thesis triangle: z_G = -0.040 m, I_xx(G) = 0.79 kg m^2 over 1.5 m.
const Body& triangle_body() {
  static const auto instance = std::make_unique<Body>(
      triangle(), -0.040, std::sqrt(0.79 / 1.5 / (rho * triangle().properties().area)));
  return *instance;
}

// A wall-sided box 0.3 m x 0.12 m, G 10 mm below the waterline.
const Body& box_body() {
  static const auto instance = std::make_unique<Body>(geometry::Section::rectangle(0.3, 0.12), -0.01, 0.1);
  return *instance;
}

Eigen::Vector3cd frequency_domain(const Body& m, double omega, const motions2d::MotionOptions& motion) {
  bem2d::SolverOptions options;
  options.water_density = rho;
  options.water_depth = m.water_depth;
  options.reference_point = m.body.centre_of_gravity;
  const bem2d::SectionSolver solver(m.section, options);
  const auto hydro = solver.solve({omega, {90.0}, {}, {}});
  const auto fd_model = motions2d::SectionMotionModel::build(m.section, m.body, rho, g, m.body.centre_of_gravity);
  return motions2d::solve_motions(hydro, 0, fd_model, motion).rao * motion.wave_amplitude;
}

timedomain::SteadyAmplitudes simulate(const Body& m, double amplitude, double omega, SimulationOptions options,
                                      int periods = 60, int averaged = 5) {
  if (!options.duration) options.duration = periods * 2.0 * pi / omega;
  timedomain::Simulator simulator(m.section, m.body, m.hydro, {{amplitude, omega, 0.0}}, options, rho, g);
  return timedomain::steady_amplitudes(simulator.run(), 2.0 * pi / omega, averaged);
}

void expect_matches(const Eigen::Vector3cd& td, const Eigen::Vector3cd& fd, const std::string& what) {
  for (int k = 0; k < 3; ++k) {
    const double ratio = std::abs(td(k)) / std::abs(fd(k));
    const double phase = std::arg(td(k) / fd(k)) * 180.0 / pi;
    std::printf("  %s mode %d: TD/FD amplitude %.4f, phase %+.2f deg\n", what.c_str(), k + 2, ratio, phase);
    EXPECT_NEAR(ratio, 1.0, 0.01) << what << " mode " << k + 2;
    EXPECT_NEAR(phase, 0.0, 2.0) << what << " mode " << k + 2;
  }
}

TEST(TimeDomain, EqualsFrequencyDomainInTheLinearLimit) {
  const auto& m = triangle_body();
  for (auto engine : {RadiationEngine::convolution, RadiationEngine::state_space}) {
    for (double omega : {3.8, 4.8, 6.2, 7.4, 8.8}) {  // the thesis' 3.77-8.80 rad/s; roll resonance 5.41
      SimulationOptions options;
      options.engine = engine;
      const auto steady = simulate(m, 0.005, omega, options);
      motions2d::MotionOptions motion;
      motion.wave_amplitude = 0.005;
      motion.roll_damping.kind = roll::RollDampingModel::Kind::none;
      expect_matches(steady.first_harmonic, frequency_domain(m, omega, motion),
                     fmt::format("{} omega {:.2f}", engine == RadiationEngine::convolution ? "convolution" : "state-space",
                                 omega));
    }
  }
}

// The thesis triangle in water 1.5 draughts deep: the memory functions from the finite-depth
// damping, which tends to a finite value as omega -> 0, and the same tolerances as in deep water.
const Body& shallow_triangle_body() {
  static const auto instance = std::make_unique<Body>(
      triangle(), -0.040, std::sqrt(0.79 / 1.5 / (rho * triangle().properties().area)), 1.5 * triangle().properties().draft);
  return *instance;
}

void expect_equals_frequency_domain_in_finite_depth(RadiationEngine engine, const std::string& what) {
  for (double omega : {3.8, 5.4, 7.4}) {
    SimulationOptions options;
    options.engine = engine;
    const auto steady = simulate(shallow_triangle_body(), 0.005, omega, options);
    motions2d::MotionOptions motion;
    motion.wave_amplitude = 0.005;
    motion.roll_damping.kind = roll::RollDampingModel::Kind::none;
    expect_matches(steady.first_harmonic, frequency_domain(shallow_triangle_body(), omega, motion),
                   fmt::format("h/T 1.5 {} omega {:.1f}", what, omega));
  }
}

TEST(TimeDomain, EqualsFrequencyDomainInFiniteDepth) {
  expect_equals_frequency_domain_in_finite_depth(RadiationEngine::convolution, "convolution");
}

// The state-space fit of the finite-depth kernels, to its finite-depth target of 0.3 %
// (memory::section_state_space_options): the slow tail of K33 keeps a 0.1 % fit out of reach.
TEST(TimeDomain, StateSpaceEqualsFrequencyDomainInFiniteDepth) {
  const auto& kernel = shallow_triangle_body().hydro.state_space.entry(1, 1);
  EXPECT_TRUE(kernel.stable);
  EXPECT_LT(kernel.fit_error, 0.003);
  std::printf("  h/T 1.5 K33 state-space fit: order %d, error %.4f\n", kernel.order(), kernel.fit_error);
  expect_equals_frequency_domain_in_finite_depth(RadiationEngine::state_space, "state-space");
}

// Issue 19's deep limit for time series: the triangle in water 20 beams deep gives the
// deep-water record's first harmonics within 0.1 % and 0.1 deg, at wave frequencies with
// K B >= 1 (longer waves feel a bottom 20 beams down: docs/validation/bem2d.md, finite depth).
TEST(TimeDomain, TwentyBeamsDeepIsDeepWater) {
  const double beam = triangle().properties().waterline_beam;
  static const auto deep_bottom = std::make_unique<Body>(
      triangle(), -0.040, std::sqrt(0.79 / 1.5 / (rho * triangle().properties().area)), 20.0 * beam, false);
  double worst_amplitude = 0.0, worst_phase = 0.0;
  for (double kb : {1.0, 1.7}) {
    const double omega = std::sqrt(g * kb / beam);
    SimulationOptions options;
    options.engine = RadiationEngine::convolution;
    const auto deep = simulate(triangle_body(), 0.005, omega, options);
    const auto bottom = simulate(*deep_bottom, 0.005, omega, options);
    for (int k = 0; k < 3; ++k) {
      const double ratio = std::abs(bottom.first_harmonic(k)) / std::abs(deep.first_harmonic(k));
      const double phase = std::arg(bottom.first_harmonic(k) / deep.first_harmonic(k)) * 180.0 / pi;
      worst_amplitude = std::max(worst_amplitude, std::abs(ratio - 1.0));
      worst_phase = std::max(worst_phase, std::abs(phase));
      EXPECT_NEAR(ratio, 1.0, 0.001) << "K B " << kb << " mode " << k + 2;
      EXPECT_NEAR(phase, 0.0, 0.1) << "K B " << kb << " mode " << k + 2;
    }
  }
  std::printf("  h = 20 B against deep water: first harmonics within %.3f %% and %.3f deg\n", 100.0 * worst_amplitude, worst_phase);
}

TEST(TimeDomain, EqualsFrequencyDomainWithViscousRollDamping) {
  // Quadratic roll damping B2 |phi'| phi' at roll resonance against the FD equivalent
  // linearisation 8/(3 pi) omega phi_a B2 (equal energy per cycle), both engines.
  const auto& m = triangle_body();
  for (auto engine : {RadiationEngine::convolution, RadiationEngine::state_space}) {
    for (double omega : {5.2, 5.41}) {
      SimulationOptions options;
      options.engine = engine;
      options.viscous_roll = timedomain::ViscousRollModel::quadratic;
      options.roll_quadratic_damping = 0.2;
      const auto steady = simulate(m, 0.005, omega, options, 80);
      motions2d::MotionOptions motion;
      motion.wave_amplitude = 0.005;
      motion.roll_damping.kind = roll::RollDampingModel::Kind::linear_quadratic;
      motion.roll_damping.quadratic = 0.2;
      expect_matches(steady.first_harmonic, frequency_domain(m, omega, motion),
                     fmt::format("quadratic roll damping, {} omega {:.2f}",
                                 engine == RadiationEngine::convolution ? "convolution" : "state-space", omega));
    }
  }
}

// A deep box (B 0.2 m, T 0.4 m, GM 58 mm): lightly damped heave and roll.
const Body& deep_box_body() {
  static const auto instance = std::make_unique<Body>(geometry::Section::rectangle(0.2, 0.4), -0.25, 0.08);
  return *instance;
}

TEST(TimeDomain, AmplitudeDependentIkedaDampingEqualsTheFrequencyDomain) {
  // The thesis' model: B_Ikeda(phi_a, omega) with phi_a from the last period's roll extremes.
  // Ikeda's sharp box A (B 0.28 m, d 0.112 m, G 30 mm below the waterline) at roll resonance,
  // where the eddy damping dominates, against the FD equivalent linearisation.
  static const auto box = std::make_unique<Body>(geometry::Section::rectangle(0.28, 0.112), -0.03, 0.1);
  const auto fd_model = motions2d::SectionMotionModel::build(box->section, box->body, rho, g, box->body.centre_of_gravity);
  bem2d::SolverOptions options_g;
  options_g.water_density = rho;
  options_g.reference_point = box->body.centre_of_gravity;
  const double omega = motions2d::natural_frequencies(bem2d::SectionSolver(box->section, options_g), fd_model).roll;
  SimulationOptions options;
  options.viscous_roll = timedomain::ViscousRollModel::amplitude_dependent;
  options.start = timedomain::Start::frequency_domain;
  const auto steady = simulate(*box, 0.005, omega, options, 60);
  motions2d::MotionOptions motion;
  motion.wave_amplitude = 0.005;
  expect_matches(steady.first_harmonic, frequency_domain(*box, omega, motion),
                 fmt::format("amplitude-dependent Ikeda, box A at roll resonance {:.3f} rad/s", omega));
}

// A simulator runs twice to the same record: the amplitude-dependent roll damping's estimate,
// the velocity histories and the warnings belong to the run, not to the simulator (they carried
// over from one run to the next).
TEST(TimeDomain, RunningTwiceGivesTheSameRecord) {
  const auto& m = box_body();
  SimulationOptions options;
  options.viscous_roll = timedomain::ViscousRollModel::amplitude_dependent;
  options.restoring = timedomain::RestoringModel::nonlinear;
  options.duration = 20.0;
  const timedomain::Simulator simulator(m.section, m.body, m.hydro, {{0.01, 6.0, 0.0}}, options, rho, g);
  const auto first = simulator.run();
  const auto second = simulator.run();
  ASSERT_EQ(first.motion.size(), second.motion.size());
  for (std::size_t i = 0; i < first.motion.size(); ++i) ASSERT_EQ(first.motion[i], second.motion[i]) << "record " << i;
  EXPECT_EQ(first.diagnostics, second.diagnostics);
}

// Two integrators on the same case (zeta 1 cm, omega 6.2 rad/s, 40 periods): the first harmonics
// of the three modes within 1e-3 of each other.
void expect_same_first_harmonics(const Body& m, const SimulationOptions& a_options, const SimulationOptions& b_options,
                                 const char* what) {
  const auto a = simulate(m, 0.01, 6.2, a_options, 40);
  const auto b = simulate(m, 0.01, 6.2, b_options, 40);
  for (int k = 0; k < 3; ++k) {
    const double change = std::abs(b.first_harmonic(k) / a.first_harmonic(k) - 1.0);
    std::printf("  %s, mode %d: %.2e\n", what, k + 2, change);
    EXPECT_LT(change, 1e-3) << what << " mode " << k + 2;
  }
}

TEST(TimeDomain, EveryInputErrorComesAtOnce) {
  // An option's own error (a negative duration) and a cross-check of the options against the
  // waves (a frequency-domain start in two components) in one InputError, not the first alone.
  const auto& m = triangle_body();
  SimulationOptions options;
  options.duration = -1.0;
  options.start = timedomain::Start::frequency_domain;
  try {
    (void)timedomain::Simulator(m.section, m.body, m.hydro, {{0.01, 6.0, 0.0}, {0.01, 7.0, 0.0}}, options, rho, g);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 2u) << e.what();
    EXPECT_EQ(e.issues()[0].field, "duration");
    EXPECT_EQ(e.issues()[1].field, "start");
  }
}

TEST(TimeDomain, AdaptiveIntegratorAgreesWithRk4) {
  const auto& m = triangle_body();
  SimulationOptions rk4;
  rk4.engine = RadiationEngine::state_space;
  SimulationOptions adaptive = rk4;
  adaptive.integrator = timedomain::Integrator::adaptive;
  expect_same_first_harmonics(m, rk4, adaptive, "adaptive Dormand-Prince vs RK4");
}

// The section runs on the same core as the ship, so it has the ship's ABM4 too: two force
// evaluations a step instead of RK4's four, the same fourth order. With the convolution engine,
// the non-linear restoring under the full free surface and the amplitude-dependent roll damping
// (every model that looks back in time), the first harmonics agree with RK4's within 1e-3, the
// ship's integrator tolerance (ShipTimeDomain.Abm4AndRk4GiveTheSame...), ten times below the
// TD = FD one. Measured at the default step T/60: 8.8e-5, 4.6e-5, 1.3e-4 (ABM4's error
// constant is larger than RK4's).
TEST(TimeDomain, Abm4AgreesWithRk4OnEveryHistoryBasedModel) {
  const auto& m = triangle_body();
  SimulationOptions rk4;
  rk4.restoring = timedomain::RestoringModel::nonlinear;
  rk4.nonlinear_froude_krylov = true;
  rk4.viscous_roll = timedomain::ViscousRollModel::amplitude_dependent;
  rk4.sway_stiffness = 40.0;  // the model's soft moorings (as in TriangleAsymmetryGrowsWithWaveAmplitude)
  SimulationOptions abm4 = rk4;
  abm4.integrator = timedomain::Integrator::abm4;
  expect_same_first_harmonics(m, rk4, abm4, "ABM4 vs RK4");
}

TEST(TimeDomain, FreeDecayPeriodsAndDecrements) {
  // Decay from an initial offset, no waves. FD: the self-consistent undamped natural frequency
  // and the damping ratio of that mode, zeta = v^T B v / (2 omega_n v^T (M + A) v) with v the mode
  // shape (roll carries sway with it), so the logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2).
  for (const Body* m : {&deep_box_body(), &triangle_body()}) {  // heave of the box, roll of the triangle
    const auto fd_model = motions2d::SectionMotionModel::build(m->section, m->body, rho, g, m->body.centre_of_gravity);
    bem2d::SolverOptions options_g;
    options_g.water_density = rho;
    options_g.reference_point = m->body.centre_of_gravity;
    const bem2d::SectionSolver solver(m->section, options_g);
    const auto natural = motions2d::natural_frequencies(solver, fd_model);
    for (int mode : {1, 2}) {
      // The triangle's heave is too heavily damped for a decay record; the deep box's roll is
      // coupled to a lightly damped sway mode.
      if ((m == &triangle_body()) == (mode == 1)) continue;
      const double omega_n = mode == 1 ? natural.heave : natural.roll;
      SimulationOptions decay;
      decay.duration = 8.0 * 2.0 * pi / omega_n;
      decay.time_step = 2.0 * pi / omega_n / 100.0;
      decay.initial_offset(mode) = mode == 1 ? 0.005 : 0.03;
      timedomain::Simulator run(m->section, m->body, m->hydro, {}, decay, rho, g);
      const auto series = run.run();
      std::vector<double> crossings;
      std::vector<double> peaks;
      for (std::size_t i = 1; i + 1 < series.time.size(); ++i) {
        const double a = series.motion[i - 1](mode), b = series.motion[i](mode), c = series.motion[i + 1](mode);
        if (a > 0.0 && b <= 0.0) crossings.push_back(series.time[i - 1] + (series.time[i] - series.time[i - 1]) * a / (a - b));
        if (b > a && b >= c && b > 0.0) peaks.push_back(b);
      }
      ASSERT_GE(crossings.size(), 4u);
      ASSERT_GE(peaks.size(), 3u);
      const double period = (crossings[3] - crossings[1]) / 2.0;
      const auto hydro = solver.solve({omega_n, {90.0}, {}, {}});
      const Eigen::Matrix3d inertia = fd_model.mass + hydro.added_mass;
      Eigen::Vector3d shape = Eigen::Vector3d::Unit(mode);
      if (mode == 2) shape(0) = -inertia(0, 2) / inertia(0, 0);  // free sway follows the roll
      const double ratio = shape.dot(hydro.damping * shape) / (2.0 * omega_n * shape.dot(inertia * shape));
      const double decrement_fd = 2.0 * pi * ratio / std::sqrt(1.0 - ratio * ratio);
      const double decrement_td = std::log(peaks[1] / peaks[2]);
      const double damped_period = 2.0 * pi / omega_n / std::sqrt(1.0 - ratio * ratio);
      std::printf("  decay %s mode %d: period %.4f s vs FD %.4f s; log decrement %.4f vs FD %.4f\n",
                  m == &triangle_body() ? "triangle" : "deep box", mode + 2, period, damped_period, decrement_td,
                  decrement_fd);
      EXPECT_NEAR(period / damped_period, 1.0, 0.02);
      EXPECT_NEAR(decrement_td / decrement_fd, 1.0, 0.10);
    }
  }
}

TEST(TimeDomain, IrregularSeaMatchesTheResponseSpectrum) {
  const auto& m = triangle_body();
  const double hs = 0.03, tp = 1.25;
  auto spectrum = [&](double w) { return waves::jonswap(w, hs, tp, 3.3); };
  const auto components = waves::discretise(spectrum, 2.5, 14.0, 300, 20261214);
  SimulationOptions options;
  options.engine = RadiationEngine::state_space;
  options.duration = 1200.0;
  options.time_step = 0.01;
  options.ramp_time = 10.0;
  timedomain::Simulator simulator(m.section, m.body, m.hydro, components, options, rho, g);
  const auto series = simulator.run();
  // Variance after the ramp against int |RAO|^2 S d omega (FD RAOs on a fine grid).
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] < 60.0) continue;
    mean += series.motion[i];
    ++count;
  }
  mean /= static_cast<double>(count);
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] < 60.0) continue;
    variance += (series.motion[i] - mean).cwiseAbs2();
  }
  variance /= static_cast<double>(count);
  Eigen::Vector3d m0 = Eigen::Vector3d::Zero();
  motions2d::MotionOptions motion;
  motion.wave_amplitude = 1.0;
  motion.roll_damping.kind = roll::RollDampingModel::Kind::none;
  const double dw = 0.01;
  for (double w = 2.5 + 0.5 * dw; w < 14.0; w += dw) {
    m0 += frequency_domain(m, w, motion).cwiseAbs2() * spectrum(w) * dw;
  }
  for (int k = 1; k < 3; ++k) {
    const double ratio = std::sqrt(variance(k) / m0(k));
    std::printf("  irregular mode %d: significant amplitude TD / FD = %.4f\n", k + 2, ratio);
    EXPECT_NEAR(ratio, 1.0, 0.05);
  }
}

void expect_nonlinear_equals_linear(const Body& m, const std::string& what) {
  for (double omega : {3.5, 5.0, 8.0}) {
    SimulationOptions linear;
    linear.sway_stiffness = 20.0;  // soft mooring: the non-linear forces have a mean (drift) part
    const auto a = simulate(m, 0.0005, omega, linear, 40);
    SimulationOptions nonlinear = linear;
    nonlinear.restoring = timedomain::RestoringModel::nonlinear;
    nonlinear.nonlinear_froude_krylov = true;
    const auto b = simulate(m, 0.0005, omega, nonlinear, 40);
    expect_matches(b.first_harmonic, a.first_harmonic, fmt::format("{} non-linear/linear omega {:.1f}", what, omega));
  }
}

TEST(TimeDomain, NonlinearEqualsLinearForAWallSidedSectionAtSmallAmplitude) { expect_nonlinear_equals_linear(box_body(), "wall-sided"); }

// The same box in water 1.5 draughts deep: the exact-surface Froude-Krylov pressure with the
// profile cosh k(z + h) / cosh k h gives the linear (finite-depth BEM) Froude-Krylov force.
TEST(TimeDomain, NonlinearEqualsLinearForAWallSidedSectionInFiniteDepth) {
  static const auto shallow_box =
      std::make_unique<Body>(geometry::Section::rectangle(0.3, 0.12), -0.01, 0.1, 1.5 * 0.12, false);
  expect_nonlinear_equals_linear(*shallow_box, "wall-sided h/T 1.5");
}

TEST(TimeDomain, TriangleAsymmetryGrowsWithWaveAmplitude) {
  // Steep V sides: positive and negative heave and roll peaks differ in steep waves (thesis 6.4),
  // and the relative difference vanishes as the wave amplitude goes to zero.
  const auto& m = triangle_body();
  const double omega = 6.3;
  double previous = 0.0;
  for (double amplitude : {0.0025, 0.01, 0.03}) {
    SimulationOptions options;
    options.restoring = timedomain::RestoringModel::nonlinear;
    options.nonlinear_froude_krylov = true;
    options.viscous_roll = timedomain::ViscousRollModel::quadratic;
    options.roll_quadratic_damping = 0.2;
    options.sway_stiffness = 40.0;  // the model's soft moorings
    const auto s = simulate(m, amplitude, omega, options, 40);
    const double heave_asymmetry = (s.positive(1) - s.negative(1)) / (s.positive(1) + s.negative(1));
    std::printf("  triangle zeta %.4f m: heave +%.4f/-%.4f m (asymmetry %.3f), roll +%.4f/-%.4f rad; drift %.2e m/s\n",
                amplitude, s.positive(1), s.negative(1), heave_asymmetry, s.positive(2), s.negative(2),
                s.mean_velocity(0));
    EXPECT_GT(std::abs(heave_asymmetry), std::abs(previous));
    previous = heave_asymmetry;
  }
  EXPECT_GT(std::abs(previous), 0.02);
}

TEST(TimeDomain, TimeStepConvergence) {
  const auto& m = triangle_body();
  for (auto restoring : {timedomain::RestoringModel::linear, timedomain::RestoringModel::nonlinear}) {
    SimulationOptions coarse;
    coarse.restoring = restoring;
    coarse.time_step = 2.0 * pi / 6.3 / 60.0;  // the default step, against half of it
    coarse.sway_stiffness = 40.0;
    SimulationOptions fine = coarse;
    fine.time_step = 0.5 * *coarse.time_step;
    const auto a = simulate(m, 0.02, 6.3, coarse, 40);
    const auto b = simulate(m, 0.02, 6.3, fine, 40);
    for (int k = 0; k < 3; ++k) {
      const double change = std::abs(std::abs(a.first_harmonic(k)) / std::abs(b.first_harmonic(k)) - 1.0);
      std::printf("  halving dt (%s): mode %d amplitude changes %.4f %%\n",
                  restoring == timedomain::RestoringModel::linear ? "linear" : "non-linear", k + 2, 100.0 * change);
      EXPECT_LT(change, 0.005);
    }
  }
}

TEST(TimeDomain, SwayDoesNotDrift) {
  // Free sway has no restoring: a constant velocity is a neutral mode (set by the start-up), but a
  // spurious mean force would make that velocity grow. (a) Linear and non-linear-hydrostatic
  // models, free: the drift velocity after 40 and after 80 periods must be the same. (b)
  // Non-linear hydrostatics and Froude-Krylov on soft moorings: there is a real second-order mean
  // sway force (part of the wave drift force), which the mooring balances; over whole periods of
  // the mooring mode the mean sway velocity vanishes.
  const auto& m = triangle_body();
  const double omega = 7.0;
  for (auto restoring : {timedomain::RestoringModel::linear, timedomain::RestoringModel::nonlinear}) {
    SimulationOptions free;
    free.restoring = restoring;
    free.free_surface = timedomain::FreeSurfaceModel::still_water;  // no physical mean sway force
    const auto early = simulate(m, 0.02, omega, free, 40, 10);
    const auto late = simulate(m, 0.02, omega, free, 80, 10);
    const double velocity_amplitude = omega * std::abs(late.first_harmonic(0));
    std::printf("  free sway (%s): drift velocity %.3e after 40 and %.3e m/s after 80 periods (%.1e of the sway "
                "velocity amplitude)\n",
                restoring == timedomain::RestoringModel::linear ? "linear" : "non-linear hydrostatics",
                early.mean_velocity(0), late.mean_velocity(0), late.mean_velocity(0) / velocity_amplitude);
    EXPECT_LT(std::abs(late.mean_velocity(0) - early.mean_velocity(0)), 1e-3 * velocity_amplitude);
  }
  SimulationOptions full;
  full.restoring = timedomain::RestoringModel::nonlinear;
  full.nonlinear_froude_krylov = true;
  full.sway_stiffness = 40.0;
  const auto b = simulate(m, 0.02, omega, full, 240, 160);  // 160 wave periods = 20 mooring periods
  std::printf("  moored, non-linear: mean sway offset %.2e m, mean velocity %.2e of the sway velocity amplitude\n",
              b.mean(0), b.mean_velocity(0) / (omega * std::abs(b.first_harmonic(0))));
  EXPECT_LT(std::abs(b.mean_velocity(0)), 1e-2 * omega * std::abs(b.first_harmonic(0)));
}

}  // namespace
