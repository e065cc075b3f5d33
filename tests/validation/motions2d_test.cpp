// 2D cylinder motions in beam waves: natural periods against Sundsdal et al. (2025), the
// physics limits of the frequency-domain solution, and the equivalent linearisation of the
// viscous roll damping.
#include <gtest/gtest.h>

#include "../support/thesis_sections.hpp"

#include <cmath>
#include <complex>

#include "seastrip/core/constants.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"

namespace {

using namespace seastrip;

constexpr double fresh_water = 1000.0;
constexpr double g = 9.81;

bem2d::SolverOptions fresh_water_options(Point2 reference = {0.0, 0.0}) {
  bem2d::SolverOptions options;
  options.water_density = fresh_water;
  options.gravity = g;
  options.reference_point = reference;
  return options;
}

geometry::Section triangle() { return seastrip::testing::thesis_triangle(); }

// Freely floating: the displaced mass (32.19 kg over 1.5 m; the model weighed 32.15 kg) so that
// the body is in equilibrium at the given draught; I_xx(G) per metre as measured.
motions2d::SectionBody triangle_body() {
  const auto properties = triangle().properties();
  const double mass = fresh_water * properties.area;
  return motions2d::SectionBody::freely_floating(properties, fresh_water, -0.040, std::sqrt(0.79 / 1.5 / mass));
}

// Sundsdal, Greco, Hanssen & Lugni (2025), tests/data/sundsdal2025-lewis: B 0.40 m,
// d 0.20 m, bilge radius 0.0512 m, KG 0.106 m (measured), roll radius of gyration 0.36 B, on soft
// sway springs of 59.2-60.9 N/m over the 0.586 m model. Decay tests: heave 1.17 s, roll 1.26 s.
// Tolerance 5 % (the issue's), on the periods with the added mass at the natural frequency.
TEST(Sundsdal2025, HeaveAndRollNaturalPeriods) {
  const auto section = geometry::Section::rounded_rectangle(0.40, 0.20, 0.0512, 24);
  const bem2d::SectionSolver solver(section, fresh_water_options());
  const auto properties = solver.section_properties();
  const double z_g = 0.106 - 0.20;
  // Mass = displaced mass (our default): 78.9 kg/m vs 46.8 kg / 0.586 m = 79.9 kg/m in the paper.
  const auto body = motions2d::SectionBody::freely_floating(properties, fresh_water, z_g, 0.36 * 0.40);
  EXPECT_NEAR(motions2d::metacentric_height(properties, z_g), 0.0629, 0.001);  // the paper's GM
  const auto model = motions2d::SectionMotionModel::build(section, body, fresh_water, g, {0.0, 0.0});
  Eigen::Matrix3d springs = Eigen::Matrix3d::Zero();
  springs(0, 0) = 60.0 / 0.586;  // N/m per metre of model
  const auto natural = motions2d::natural_frequencies(solver, model, springs);
  const double heave_period = 2.0 * pi / natural.heave;
  const double roll_period = 2.0 * pi / natural.roll;
  std::printf("  heave %.3f s (measured 1.17 s, %+.1f %%), roll %.3f s (measured 1.26 s, %+.1f %%)\n", heave_period,
              100.0 * (heave_period / 1.17 - 1.0), roll_period, 100.0 * (roll_period / 1.26 - 1.0));
  EXPECT_NEAR(heave_period / 1.17, 1.0, 0.05);
  EXPECT_NEAR(roll_period / 1.26, 1.0, 0.05);
}

TEST(TriangleCylinder, NaturalFrequenciesAreSelfConsistent) {
  const auto section = triangle();
  const bem2d::SectionSolver solver(section, fresh_water_options());
  const auto model = motions2d::SectionMotionModel::build(section, triangle_body(), fresh_water, g, {0.0, 0.0});
  const auto natural = motions2d::natural_frequencies(solver, model);
  // Heave: omega_n^2 (m + a33(omega_n)) = c33 with a33 at omega_n itself.
  const auto at_heave = solver.solve({natural.heave, {90.0}, {}, {}});
  EXPECT_NEAR(natural.heave * natural.heave * (model.mass(1, 1) + at_heave.added_mass(1, 1)) / model.restoring(1, 1),
              1.0, 1e-8);
  // Roll with free sway: omega^2 = c44 / (I44 + a44 - (m24 + a24)^2 / (m + a22)) (sway eliminated).
  const auto at_roll = solver.solve({natural.roll, {90.0}, {}, {}});
  const Eigen::Matrix3d inertia = model.mass + at_roll.added_mass;
  const double effective = inertia(2, 2) - inertia(0, 2) * inertia(2, 0) / inertia(0, 0);
  EXPECT_NEAR(natural.roll * natural.roll * effective / model.restoring(2, 2), 1.0, 1e-6);
  // And the full solution agrees: the heave motion lags its excitation by 90 deg at omega_n.
  auto heave_lag_deg = [&](double omega) {
    const auto hydro = solver.solve({omega, {90.0}, {}, {}});
    motions2d::MotionOptions options;
    const auto r = motions2d::solve_motions(hydro, 0, model, options);
    return std::arg(r.rao(1) / hydro.excitation[0].total(1)) * 180.0 / pi;
  };
  EXPECT_NEAR(heave_lag_deg(natural.heave), -90.0, 0.01);
  EXPECT_GT(heave_lag_deg(0.97 * natural.heave), -90.0);
  EXPECT_LT(heave_lag_deg(1.03 * natural.heave), -90.0);
}

TEST(TriangleCylinder, LongWavesTheBodyFollowsTheWave) {
  // lambda = 2 pi g / omega^2 = 62 m at 1 rad/s, 210 beams: heave -> zeta, roll -> wave slope k zeta,
  // sway -> the particle orbit (amplitude zeta), for a freely floating body without mooring.
  const auto section = triangle();
  const bem2d::SectionSolver solver(section, fresh_water_options());
  const auto model = motions2d::SectionMotionModel::build(section, triangle_body(), fresh_water, g, {0.0, 0.0});
  // The departures from 1 are the dynamic amplification, of order (omega / omega_n)^2.
  const auto natural = motions2d::natural_frequencies(solver, model);
  double previous_roll_error = 1.0;
  for (double omega : {1.0, 0.5, 0.25}) {
    const auto hydro = solver.solve({omega, {90.0}, {}, {}});
    motions2d::MotionOptions options;
    options.wave_amplitude = 0.03;
    const auto r = motions2d::solve_motions(hydro, 0, model, options);
    const double k = hydro.wave_number;
    const double roll_error = std::abs(std::abs(r.rao(2)) / k - 1.0);
    EXPECT_LT(roll_error, 1.5 * std::pow(omega / natural.roll, 2)) << omega;
    EXPECT_LT(roll_error, 0.3 * previous_roll_error) << omega;  // -> 0 as omega^2
    previous_roll_error = roll_error;
    EXPECT_NEAR(std::abs(r.rao(1)), 1.0, 1.5 * std::pow(omega / natural.heave, 2)) << omega;
    EXPECT_NEAR(std::abs(r.rao(0)), 1.0, 0.02 * omega) << omega;
  }
}

TEST(TriangleCylinder, MotionsDoNotDependOnTheReferencePoint) {
  const auto section = triangle();
  const motions2d::SectionBody body = triangle_body();
  const Point2 first{0.0, 0.0};
  const Point2 second{0.05, -0.10};  // off the centreline, below G
  const bem2d::SectionSolver solver_first(section, fresh_water_options(first));
  const bem2d::SectionSolver solver_second(section, fresh_water_options(second));
  const auto model_first = motions2d::SectionMotionModel::build(section, body, fresh_water, g, first);
  const auto model_second = motions2d::SectionMotionModel::build(section, body, fresh_water, g, second);
  // Motion of G from the motion of the reference point r: x2 - (z_G - z_r) x4, x3 + (y_G - y_r) x4.
  auto of_g = [&](const Eigen::Vector3cd& x, Point2 r) {
    const Point2 c = body.centre_of_gravity;
    return Eigen::Vector3cd(x(0) - (c.z - r.z) * x(2), x(1) + (c.y - r.y) * x(2), x(2));
  };
  motions2d::MotionOptions options;
  options.wave_amplitude = 0.02;
  for (double omega : {3.77, 5.4, 7.0, 8.8}) {
    const auto a = motions2d::solve_motions(solver_first.solve({omega, {90.0}, {}, {}}), 0, model_first, options);
    const auto b = motions2d::solve_motions(solver_second.solve({omega, {90.0}, {}, {}}), 0, model_second, options);
    const Eigen::Vector3cd ga = of_g(a.rao, first);
    const Eigen::Vector3cd gb = of_g(b.rao, second);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::abs(ga(k) - gb(k)), 2e-6 * ga.norm() / (k == 2 ? 0.1 : 1.0)) << "omega " << omega << " mode " << k;
    }
    EXPECT_NEAR(a.roll_damping.total(), b.roll_damping.total(), 1e-6 * a.roll_damping.total());
  }
}

// Ikeda's sharp-cornered box (model A of the eddy data: B 0.28 m, d 0.112 m) floating with G
// 30 mm below the waterline (GM = 32 mm): at roll resonance the eddy damping of the sharp bilges
// is several times the wave damping.
TEST(EquivalentLinearisation, ConvergesWhereViscousDampingDominatesTheRollPeak) {
  const auto section = geometry::Section::rectangle(0.28, 0.112);
  const bem2d::SectionSolver solver(section, fresh_water_options());
  const auto body = motions2d::SectionBody::freely_floating(solver.section_properties(), fresh_water, -0.03, 0.1);
  const auto model = motions2d::SectionMotionModel::build(section, body, fresh_water, g, {0.0, 0.0});
  const auto natural = motions2d::natural_frequencies(solver, model);
  motions2d::MotionOptions viscous;
  viscous.wave_amplitude = 0.01;
  motions2d::MotionOptions wave_only = viscous;
  wave_only.roll_damping.kind = roll::RollDampingModel::Kind::none;
  double peak_viscous = 0.0;
  double peak_wave_only = 0.0;
  int most_iterations = 0;
  for (int i = 0; i <= 40; ++i) {
    const double omega = natural.roll * (0.8 + 0.4 * i / 40.0);
    const auto hydro = solver.solve({omega, {90.0}, {}, {}});
    const auto r = motions2d::solve_motions(hydro, 0, model, viscous);
    peak_viscous = std::max(peak_viscous, std::abs(r.rao(2)) / hydro.wave_number);
    peak_wave_only = std::max(peak_wave_only,
                              std::abs(motions2d::solve_motions(hydro, 0, model, wave_only).rao(2)) / hydro.wave_number);
    most_iterations = std::max(most_iterations, r.iterations);
    // The converged amplitude reproduces itself when the damping is frozen at it.
    motions2d::MotionOptions frozen = viscous;
    frozen.roll_damping.kind = roll::RollDampingModel::Kind::linear_quadratic;
    frozen.roll_damping.linear = r.roll_damping.viscous();
    EXPECT_NEAR(motions2d::solve_motions(hydro, 0, model, frozen).roll_amplitude, r.roll_amplitude,
                1e-7 * r.roll_amplitude);
  }
  std::printf("  roll peak per wave slope: %.2f wave damping only, %.2f with Ikeda (%.0f %% lower); at most %d "
              "solutions per frequency\n",
              peak_wave_only, peak_viscous, 100.0 * (1.0 - peak_viscous / peak_wave_only), most_iterations);
  EXPECT_LT(peak_viscous, 0.7 * peak_wave_only);  // viscous damping changes the peak by > 30 %
  EXPECT_LT(most_iterations, 30);
}

}  // namespace
