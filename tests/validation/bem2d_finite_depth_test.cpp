// The 2D section hydrodynamics in water of finite depth h (SolverOptions::water_depth):
//  - a heaving rectangle against the matched eigenfunction expansion (Black, Mei & Bray 1971;
//    Porter 2008), an independent semi-analytic solution (tests/support/rectangle_finite_depth.hpp);
//  - the identities in finite depth: energy with the finite-depth group velocity
//    (b_jj = rho g c_g (|A+|^2 + |A-|^2) / omega^2), Haskind = direct diffraction, reciprocity,
//    b_jj >= 0, for a semicircle, a box and an asymmetric section at h/T = 1.2, 1.5 and 3;
//  - the deep-water limit: h = 20 B gives the deep-water section within 0.1 %;
//  - the mean drift force of the fixed box: the near field (pressure integration) against
//    Maruo's far field with the finite-depth momentum flux factor 2 c_g / c = 1 + 2kh / sinh 2kh;
//  - the zero-frequency limit: a finite A(0), tending to the squeeze film's near the bottom.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "../support/bem2d_options.hpp"
#include "../support/rectangle_finite_depth.hpp"
#include "seastrip/bem2d/drift.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace {

using namespace seastrip;
using bem2d::heave;
using bem2d::roll;
using bem2d::sway;

constexpr double rho = seastrip::testing::sea_water_density;
constexpr double g = seastrip::testing::test_gravity;

bem2d::SolverOptions in_depth(double depth) {
  auto options = seastrip::testing::sea_water_solver_options();
  options.water_depth = depth;
  return options;
}

double relative(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

struct Shape {
  std::string name;
  geometry::Section section;
};
std::vector<Shape> shapes() {
  geometry::SectionInput chine;  // asymmetric hard-chine full contour, draught 0.8 m
  chine.points = {{-1.0, 0.0}, {-1.0, -0.4}, {-0.2, -0.8}, {1.2, -0.5}, {1.3, 0.0}};
  return {{"semicircle", geometry::Section::semicircle(1.0)},
          {"box B/T=2", geometry::Section::rectangle(2.0, 1.0)},
          {"asymmetric chine", geometry::Section(chine)}};
}

// The box B/T = 2 (T = 1 m) heaving at h/T = 1.25 ... 5, K T = 0.025 ... 0.92 (omega 0.5 ... 3): the BEM with its
// default 24 panels and Richardson extrapolation against the eigenfunction expansion with 100
// gap modes (converged to 1e-4: 400 modes change the fourth digit at most).
// With SEASTRIP_VALIDATION_OUTPUT set, the pairs go to finite_depth_rectangle.csv for
// scripts/plot_validation.py (docs/validation/bem2d.md).
TEST(Bem2dFiniteDepth, HeavingRectangleAgreesWithTheEigenfunctionExpansion) {
  std::ofstream table;
  if (const char* dir = std::getenv("SEASTRIP_VALIDATION_OUTPUT")) {
    std::filesystem::create_directories(dir);
    table.open(std::filesystem::path(dir) / "finite_depth_rectangle.csv");
    table << "depth_over_draught,omega,a33,b33,a33_eigenfunction,b33_eigenfunction\n";
  }
  double worst = 0.0;
  for (double depth : {1.25, 1.5, 3.0, 5.0}) {
    const bem2d::SectionSolver solver(geometry::Section::rectangle(2.0, 1.0), in_depth(depth));
    for (double omega : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
      const auto r = solver.solve({omega, {90.0}, {}, {}});
      const auto reference = seastrip::testing::rectangle_heave_finite_depth(1.0, 1.0, depth, omega, rho, g, 100);
      if (table) {
        table << depth << ',' << omega << ',' << r.added_mass(heave, heave) << ',' << r.damping(heave, heave) << ','
              << reference.added_mass << ',' << reference.damping << '\n';
      }
      const double a_error = relative(r.added_mass(heave, heave), reference.added_mass);
      const double b_error = relative(r.damping(heave, heave), reference.damping);
      worst = std::max({worst, a_error, b_error});
      EXPECT_LT(a_error, 0.003) << "h/T " << depth << " omega " << omega;
      EXPECT_LT(b_error, 0.003) << "h/T " << depth << " omega " << omega;
    }
  }
  std::printf("heaving rectangle in finite depth vs eigenfunction expansion: largest difference %.3f %%\n", 100.0 * worst);
}

TEST(Bem2dFiniteDepth, EnergyHaskindReciprocityAndPositiveDamping) {
  double worst_energy = 0.0, worst_haskind = 0.0;
  for (const auto& shape : shapes()) {
    const double draft = shape.section.properties().draft;
    for (double depth_ratio : {1.2, 1.5, 3.0}) {
      const double depth = depth_ratio * draft;
      const bem2d::SectionSolver solver(shape.section, in_depth(depth));
      for (double kt : {0.1, 0.4, 1.0}) {
        const double omega = std::sqrt(g * kt / draft);
        const auto r = solver.solve({omega, {90.0, 60.0}, {}, {}});
        const double group_velocity = waves::group_velocity(r.propagating_wave_number, depth, g);
        const std::string where = shape.name + " h/T " + std::to_string(depth_ratio) + " KT " + std::to_string(kt);
        for (int mode = 0; mode < 3; ++mode) {
          if (mode == roll && shape.name == "semicircle") continue;  // a circle rolling about its centre makes no waves
          const double b = r.damping(mode, mode);
          const double radiated = rho * g * group_velocity *
                                  (std::norm(r.far_field_port(mode)) + std::norm(r.far_field_starboard(mode))) / (omega * omega);
          EXPECT_GE(b, 0.0) << where << " mode " << mode;
          const double energy = std::abs(radiated - b) / b;
          worst_energy = std::max(worst_energy, energy);
          EXPECT_LT(energy, 0.005) << where << " energy, mode " << mode;
          // Haskind is an identity in beam seas only: the oblique 2D "incident wave" of strip
          // theory, Z(z) e^{i k y sin(beta)}, does not satisfy the 2D Laplace equation.
          for (const auto& e : r.excitation) {
            if (e.heading_deg != 90.0) continue;
            const double magnitude = std::abs(e.diffraction(mode));
            if (magnitude < 1e-6 * std::abs(r.excitation[0].froude_krylov(heave))) continue;  // zero by symmetry
            const double haskind = std::abs(e.diffraction_haskind(mode) - e.diffraction(mode)) / magnitude;
            worst_haskind = std::max(worst_haskind, haskind);
            EXPECT_LT(haskind, 0.01) << where << " Haskind, heading " << e.heading_deg << ", mode " << mode;
          }
        }
        // Reciprocity, relative to the coupling or to 5 % of the diagonal terms' geometric mean
        // (as the deep-water identities test).
        for (const auto& [i, j] : {std::pair{sway, roll}, std::pair{sway, heave}, std::pair{heave, roll}}) {
          const double a_scale = std::max(std::abs(r.added_mass(i, j)), 0.05 * std::sqrt(std::abs(r.added_mass(i, i) * r.added_mass(j, j))));
          const double b_scale = std::max(std::abs(r.damping(i, j)), 0.05 * std::sqrt(std::abs(r.damping(i, i) * r.damping(j, j))));
          EXPECT_LT(std::abs(r.added_mass(i, j) - r.added_mass(j, i)) / a_scale, 0.02) << where << " a" << i + 2 << j + 2;
          EXPECT_LT(std::abs(r.damping(i, j) - r.damping(j, i)) / b_scale, 0.02) << where << " b" << i + 2 << j + 2;
        }
      }
    }
  }
  std::printf("finite depth: energy identity within %.3f %%, Haskind within %.3f %%\n", 100.0 * worst_energy, 100.0 * worst_haskind);
}

// h = 20 B, at K B = 1, 2 and 4 (wavelengths of 0.31 depths and shorter): the radiation
// coefficients, exciting forces and A(inf) are those of deep water within 0.1 %. Longer waves
// feel the bottom, physically: at K B = 0.5 heave differs by up to 0.16 % (semicircle), and at
// K B = 0.2 (a wavelength of 1.6 depths) the box's a33 is 1.5 % above deep water at h = 20 B,
// 0.26 % at 40 B and 0.05 % at 80 B, the O(1/h^2) approach checked below.
TEST(Bem2dFiniteDepth, TwentyBeamsDeepIsDeepWater) {
  double worst = 0.0;
  for (const auto& shape : shapes()) {
    const double beam = shape.section.properties().waterline_beam;
    const double depth = 20.0 * beam;
    const bem2d::SectionSolver deep(shape.section, in_depth(waves::deep_water));
    const bem2d::SectionSolver finite(shape.section, in_depth(depth));
    const auto check = [&](double value, double reference, double scale, const std::string& what) {
      const double error = std::abs(value - reference) / scale;
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.001) << shape.name << " " << what;
    };
    const auto a_deep = deep.infinite_frequency_added_mass();
    const auto a_finite = finite.infinite_frequency_added_mass();
    for (int mode = 0; mode < 3; ++mode) check(a_finite(mode, mode), a_deep(mode, mode), std::abs(a_deep(mode, mode)), "A(inf)");
    for (double kb : {1.0, 2.0, 4.0}) {
      const double kh = kb * depth / beam;
      const double omega = std::sqrt(g * kb / beam);
      const auto r_deep = deep.solve({omega, {90.0}, {}, {}});
      const auto r_finite = finite.solve({omega, {90.0}, {}, {}});
      for (int mode = 0; mode < 3; ++mode) {
        if (mode == roll && shape.name == "semicircle") continue;
        const std::string at = " mode " + std::to_string(mode) + " K h " + std::to_string(kh);
        const double a_scale = std::abs(r_deep.added_mass(mode, mode));
        check(r_finite.added_mass(mode, mode), r_deep.added_mass(mode, mode), a_scale, "a" + at);
        // Damping relative to its own size or 1 % of omega a (short waves radiate little).
        check(r_finite.damping(mode, mode), r_deep.damping(mode, mode), std::max(r_deep.damping(mode, mode), 0.01 * omega * a_scale), "b" + at);
        const double force = std::abs(r_deep.excitation[0].total(mode));
        check(std::abs(r_finite.excitation[0].total(mode)), force, std::max(force, 1e-3 * std::abs(r_deep.excitation[0].total(heave))), "F" + at);
      }
    }
  }
  std::printf("h = 20 B against deep water: largest difference %.4f %%\n", 100.0 * worst);
}

TEST(Bem2dFiniteDepth, LongWavesApproachDeepWaterAsTheInverseSquareOfTheDepth) {
  const auto box = geometry::Section::rectangle(2.0, 1.0);
  const double omega = std::sqrt(g * 0.2 / 2.0);  // K B = 0.2
  const auto deep = bem2d::SectionSolver(box, in_depth(waves::deep_water)).solve({omega, {90.0}, {}, {}});
  std::vector<double> difference;
  for (double depth_beams : {20.0, 40.0, 80.0}) {
    const auto r = bem2d::SectionSolver(box, in_depth(2.0 * depth_beams)).solve({omega, {90.0}, {}, {}});
    difference.push_back(relative(r.added_mass(heave, heave), deep.added_mass(heave, heave)));
    std::printf("K B = 0.2, h = %2.0f B: a33 differs from deep water by %.3f %%\n", depth_beams, 100.0 * difference.back());
  }
  EXPECT_GT(difference[0], 0.005);  // the bottom is felt
  EXPECT_GT(difference[1] / difference[2], 3.0);
  EXPECT_LT(difference[2], 0.001);
}

// The box with twice the default panels (its corners slow the near field, bem2d_drift_test.cpp),
// K T = 0.5 ... 1.5: energy |R|^2 + |T|^2 = 1 within 0.5 % and the near-field drift within 2 % of
// the far field, where without the factor 2 c_g / c (1.78 at h/T = 1.5, K T = 0.23) it would be
// up to 44 % off.
TEST(Bem2dFiniteDepth, FixedBoxDriftNearFieldEqualsTheFiniteDepthFarField) {
  for (double depth : {1.5, 3.0}) {
    auto options = in_depth(depth);
    options.panelling.panel_count = 60;
    const bem2d::SectionSolver solver(geometry::Section::rectangle(2.0, 1.0), options);
    for (double omega : {1.5, 2.5, 3.5}) {
      bem2d::FrequencyRequest request{omega, {90.0, 270.0}, {}, {}};
      request.near_field_drift = true;
      const auto r = solver.solve(request);
      for (std::size_t h = 0; h < 2; ++h) {
        const auto waves = bem2d::fixed_section_waves(r, h);
        EXPECT_NEAR(std::norm(waves.reflected) + std::norm(waves.transmitted), 1.0, 5e-3);
        const double far = waves.direction * bem2d::far_field_drift_force(waves, rho, g);
        EXPECT_NEAR(r.excitation[h].mean_drift_fixed(0), far, 0.02 * std::abs(far)) << "h/T " << depth << " omega " << omega;
        EXPECT_GT(waves.group_to_phase_velocity, 0.5);
      }
    }
  }
}

TEST(Bem2dFiniteDepth, ADepthNotBelowTheKeelIsAnInputError) {
  const auto section = geometry::Section::rectangle(2.0, 1.0);
  try {
    const bem2d::SectionSolver solver(section, in_depth(0.9));
    FAIL() << "a depth above the keel was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("water_depth"), std::string::npos) << message;
    EXPECT_NE(message.find("0.9"), std::string::npos) << message;
    EXPECT_NE(message.find("T = 1"), std::string::npos) << message;
  }
  EXPECT_THROW(bem2d::SectionSolver(section, in_depth(-3.0)), InputError);
  EXPECT_THROW(bem2d::SectionSolver(section, in_depth(std::nan(""))), InputError);
}

}  // namespace

namespace {

// The zero-frequency limit (issue 19's A(0)). In finite depth the long waves carry the heave
// flux away with a finite damping, and a33(omega) tends to a finite A(0): a 2 m x 1 m box at
// h/T 1.5 changes a33 by 0.010 % and b33 by 0.048 % from K T = 1e-3 to 3e-4, where in deep water
// a33 still grows like ln(1/omega) (18 %). Close to the bottom A(0) tends to the squeeze film's
// added mass: the flow under the flat bottom (gap delta) has u delta = -V y, so
// rho du/dt = -dp/dy gives p = rho V' (B^2/4 - y^2) / (2 delta) and a33 = rho B^3 / (12 delta);
// the ratio falls towards 1 as delta shrinks (1.80, 1.57, 1.39, 1.26 at delta = 0.4, 0.2, 0.1,
// 0.05 T: the outer flow's share decays slowly, about as delta ln(B / delta)).
TEST(Bem2dFiniteDepth, ZeroFrequencyLimitIsFiniteAndTendsToTheSqueezeFilm) {
  const auto box = geometry::Section::rectangle(2.0, 1.0);
  const auto low_frequency = [&](double depth, double kt) {
    return bem2d::SectionSolver(box, in_depth(depth)).solve({std::sqrt(g * kt), {90.0}, {}, {}});
  };
  const auto shallow_1 = low_frequency(1.5, 1e-3), shallow_2 = low_frequency(1.5, 3e-4);
  EXPECT_LT(std::abs(shallow_2.added_mass(heave, heave) / shallow_1.added_mass(heave, heave) - 1.0), 1e-3);
  EXPECT_LT(std::abs(shallow_2.damping(heave, heave) / shallow_1.damping(heave, heave) - 1.0), 1e-3);
  EXPECT_GT(shallow_2.damping(heave, heave), low_frequency(1.5, 0.1).damping(heave, heave));  // b33(0) > 0: no decay
  const auto deep_1 = low_frequency(waves::deep_water, 1e-3), deep_2 = low_frequency(waves::deep_water, 3e-4);
  EXPECT_GT(deep_2.added_mass(heave, heave) / deep_1.added_mass(heave, heave), 1.1);  // ln(1 / omega)
  double previous = std::numeric_limits<double>::infinity();
  for (double gap : {0.4, 0.2, 0.1, 0.05}) {
    const double ratio = low_frequency(1.0 + gap, 3e-4).added_mass(heave, heave) / (rho * 8.0 / (12.0 * gap));
    std::printf("  squeeze film: delta %.2f T, a33(0) / (rho B^3 / 12 delta) = %.4f\n", gap, ratio);
    EXPECT_GT(ratio, 1.0);
    EXPECT_LT(ratio, previous);
    previous = ratio;
  }
  EXPECT_LT(previous, 1.3);
}

}  // namespace
