// Pressure integration over the exact wetted section: Archimedes at rest, the linear restoring
// coefficients at small displacements, the GZ of a wall-sided box at a finite angle, and the
// Froude-Krylov force of a long wave against its linear value.
#include "seastrip/timedomain/wetted_section.hpp"

#include <gtest/gtest.h>

#include "../../support/thesis_sections.hpp"

#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/motions2d/section_body.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace {

using namespace seastrip;
constexpr double rho = 1000.0;
constexpr double g = 9.81;

geometry::Section triangle() { return seastrip::testing::thesis_triangle(); }

TEST(WettedSection, ArchimedesAtRest) {
  for (const auto& section : {triangle(), geometry::Section::rectangle(2.0, 0.8)}) {
    const auto p = section.properties();
    const timedomain::WettedSection wetted(section, {0.0, -0.05}, 0.5);
    const auto f = wetted.forces(Eigen::Vector3d::Zero(), {}, rho, g);
    EXPECT_NEAR(f.wetted_area, p.area, 1e-12 * p.area);
    EXPECT_NEAR(f.hydrostatic(0), 0.0, 1e-9 * rho * g * p.area);
    EXPECT_NEAR(f.hydrostatic(1), rho * g * p.area, 1e-9 * rho * g * p.area);
    EXPECT_NEAR(f.hydrostatic(2), 0.0, 1e-9 * rho * g * p.area);  // B below G on the centreline
    EXPECT_FALSE(f.deck_wet);
  }
}

TEST(WettedSection, SmallDisplacementsGiveTheLinearRestoring) {
  const auto section = triangle();
  const auto p = section.properties();
  const double z_g = -0.04;
  const timedomain::WettedSection wetted(section, {0.0, z_g}, 0.2);
  const double gm = motions2d::metacentric_height(p, z_g);
  const double h = 1e-5;
  const auto heave = wetted.forces({0.0, h, 0.0}, {}, rho, g);
  EXPECT_NEAR((heave.hydrostatic(1) - rho * g * p.area) / h, -rho * g * p.waterline_beam, 1e-3 * rho * g * p.waterline_beam);
  const auto roll = wetted.forces({0.0, 0.0, h}, {}, rho, g);
  EXPECT_NEAR(roll.hydrostatic(2) / h, -rho * g * p.area * gm, 1e-3 * rho * g * p.area * gm);
}

TEST(WettedSection, WallSidedBoxRightingLever) {
  // Wall-sided formula (exact until the deck or bilge emerges): GZ = sin(phi) (GM + BM tan^2(phi) / 2).
  const double beam = 2.0, draft = 0.8, z_g = -0.1;
  const auto section = geometry::Section::rectangle(beam, draft);
  const auto p = section.properties();
  const timedomain::WettedSection wetted(section, {0.0, z_g}, 1.0);
  const double gm = motions2d::metacentric_height(p, z_g);
  const double bm = beam * beam / (12.0 * draft);
  for (double phi : {0.1, 0.3}) {
    // Rolling about G lowers the centreline waterline point by -z_G (1 - cos phi): heave it back
    // so that the heel is at constant displacement.
    const auto f = wetted.forces({0.0, -z_g * (1.0 - std::cos(phi)), phi}, {}, rho, g);
    const double gz = -f.hydrostatic(2) / (rho * g * p.area);
    EXPECT_NEAR(gz, std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi)), 1e-9) << phi;
    EXPECT_NEAR(f.hydrostatic(1), rho * g * p.area, 1e-9 * rho * g * p.area);  // volume kept when wall-sided
  }
}

TEST(WettedSection, LongWaveFroudeKrylovIsTheLinearValue) {
  // lambda = 600 m over a 0.293 m beam: FK heave force -> rho g B zeta, sway -> 0.
  const auto section = triangle();
  const auto p = section.properties();
  const timedomain::WettedSection wetted(section, {0.0, -0.04}, 0.2);
  const double k = 2.0 * pi / 600.0;
  const double zeta = 1e-4;
  const std::vector<timedomain::PressureComponent> wave{{zeta, k, 0.0, 1.0, k}};
  const auto f = wetted.forces(Eigen::Vector3d::Zero(), {}, rho, g, wave);
  EXPECT_NEAR(f.froude_krylov(1), rho * g * p.waterline_beam * zeta, 2e-3 * rho * g * p.waterline_beam * zeta);
}

TEST(WettedSection, ShortWaveFroudeKrylovOfABoxIsTheClosedForm) {
  // Beam wave with k b = 1 on a box (half-beam b, draft T) wet to z = 0, p = rho g a e^{kz} cos(phi - k y):
  // F_y = int_{-T}^0 [p(-b, z) - p(b, z)] dz = -2 rho g a (1 - e^{-kT}) sin(phi) sin(kb) / k,
  // F_z = int_{-b}^{b} p(y, -T) dy = 2 rho g a e^{-kT} cos(phi) sin(kb) / k.
  // The pressure is integrated exactly along straight pieces, so 4 or 1200 pieces give the same answer.
  const double b = 1.0, draft = 0.8, k = 1.0, a = 0.3, phi = 0.7;
  const auto section = geometry::Section::rectangle(2.0 * b, draft);
  const std::vector<timedomain::PressureComponent> wave{{a, k, phi, 1.0, k}};
  const double fy = -2.0 * rho * g * a * (1.0 - std::exp(-k * draft)) * std::sin(phi) * std::sin(k * b) / k;
  const double fz = 2.0 * rho * g * a * std::exp(-k * draft) * std::cos(phi) * std::sin(k * b) / k;
  const timedomain::WettedSection coarse(section, {0.0, -0.1}, 0.5, 4);
  const timedomain::WettedSection fine(section, {0.0, -0.1}, 0.5, 1200);  // pieces short enough for the series path
  const auto f_coarse = coarse.forces(Eigen::Vector3d::Zero(), {}, rho, g, wave);
  const auto f_fine = fine.forces(Eigen::Vector3d::Zero(), {}, rho, g, wave);
  const double scale = rho * g * a;
  EXPECT_NEAR(f_coarse.froude_krylov(0), fy, 1e-12 * scale);
  EXPECT_NEAR(f_coarse.froude_krylov(1), fz, 1e-12 * scale);
  EXPECT_NEAR(f_fine.froude_krylov(0), fy, 1e-12 * scale);
  EXPECT_NEAR(f_fine.froude_krylov(1), fz, 1e-12 * scale);
  EXPECT_NEAR(f_coarse.froude_krylov(2), f_fine.froude_krylov(2), 1e-12 * scale);
  EXPECT_GT(std::abs(f_coarse.froude_krylov(2)), 0.01 * scale);  // the roll moment is not trivially zero
}

TEST(WettedSection, FiniteDepthFroudeKrylovOfABoxIsTheClosedForm) {
  // The same box in water h = 1.5 T deep, p = rho g a cosh k(z + h) / cosh(k h) cos(phi - k y):
  // F_y = -2 rho g a sin(phi) sin(kb) (sinh(kh) - sinh k(h - T)) / (k cosh kh),
  // F_z = 2 rho g a cos(phi) sin(kb) cosh k(h - T) / (k cosh kh), with k the finite-depth wave number.
  const double b = 1.0, draft = 0.8, depth = 1.2, a = 0.3, phi = 0.7;
  for (double k : {0.3, 1.0, 4.0}) {
    const auto section = geometry::Section::rectangle(2.0 * b, draft);
    std::vector<timedomain::PressureComponent> wave;
    timedomain::append_incident_pressure(wave, a, k, phi, 1.0, depth);
    ASSERT_EQ(wave.size(), 2u);  // e^{k z} and its image in the bottom, e^{-k z}
    const double profile_integral = (std::sinh(k * depth) - std::sinh(k * (depth - draft))) / (k * std::cosh(k * depth));
    const double fy = -2.0 * rho * g * a * std::sin(phi) * std::sin(k * b) * profile_integral;
    const double fz = 2.0 * rho * g * a * std::cos(phi) * std::sin(k * b) * std::cosh(k * (depth - draft)) / (k * std::cosh(k * depth));
    const timedomain::WettedSection box(section, {0.0, -0.1}, 0.5, 4);
    const auto f = box.forces(Eigen::Vector3d::Zero(), {}, rho, g, wave);
    const double scale = rho * g * a;
    EXPECT_NEAR(f.froude_krylov(0), fy, 1e-12 * scale) << k;
    EXPECT_NEAR(f.froude_krylov(1), fz, 1e-12 * scale) << k;
  }
  std::vector<timedomain::PressureComponent> deep;
  timedomain::append_incident_pressure(deep, a, 1.0, phi, 1.0, waves::deep_water);
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_EQ(deep[0].vertical_wave_number, 1.0);
}

TEST(WettedSection, DeckImmersionIsFlagged) {
  const timedomain::WettedSection wetted(triangle(), {0.0, -0.04}, 0.02);
  const auto f = wetted.forces({0.0, -0.05, 0.0}, {}, rho, g);
  EXPECT_TRUE(f.deck_wet);
}

}  // namespace

#include "seastrip/timedomain/simulation.hpp"

namespace {

TEST(QuadraticRollDamping, RecoversALinearPlusQuadraticModel) {
  // B_eq(phi_a) = B1 + 8/(3 pi) omega phi_a B2 is exactly what the fit inverts.
  seastrip::roll::RollDampingModel model;
  model.kind = seastrip::roll::RollDampingModel::Kind::linear_quadratic;
  model.linear = 2.0;
  model.quadratic = 5.0;
  const auto section = seastrip::roll::SectionParticulars::from_section(seastrip::testing::thesis_triangle(), {0.0, -0.04});
  const auto q = seastrip::timedomain::quadratic_roll_damping(model, section, 5.4, 1000.0);
  EXPECT_NEAR(q.linear, 2.0, 1e-12);
  EXPECT_NEAR(q.quadratic, 5.0, 1e-12);
}

}  // namespace
