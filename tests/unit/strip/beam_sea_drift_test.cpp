// The beam-sea drift loads of a ship at zero speed as the sum of its sections' 2D far-field drift
// forces (strip/beam_sea_drift.hpp): a barge held in place gets its length times the fixed 2D
// section's drift force; a free one in short waves the full reflection (rho g / 2) L, as the
// short-wave reflection formula does; a ship without viscous damping takes no energy out of the
// waves; the yaw moment of a fore-aft symmetric hull vanishes and the force changes sign with the
// waves' direction.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/bem2d/drift.hpp"
#include "seastrip/strip/added_resistance.hpp"
#include "seastrip/strip/beam_sea_drift.hpp"
#include "../../support/box_barge.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::strip;

constexpr double g = 9.81;

// The box barge at 48 panels per half-section: the 2D far field of the box converges as 1/N^2
// (0.8 % from the 120-panel section at the default 24 panels and K T = 1.5, 2.3 % too much
// reflection at K T = 4).
ShipModel box_barge() { return seastrip::testing::box_barge(48); }

ShipRollDampingModel no_viscous_damping() {
  ShipRollDampingModel none;
  none.kind = ShipRollDampingModel::Kind::none;
  return none;
}

// The fixed 2D box section (B 4 m, T 1 m) at 120 panels, its far-field drift force per unit length.
double fixed_box_drift(double omega) {
  bem2d::SolverOptions options;
  options.water_density = default_water_density;
  options.gravity = g;
  options.panelling.panel_count = 120;
  const bem2d::SectionSolver solver(geometry::Section::rectangle(4.0, 1.0), options);
  const auto result = solver.solve({omega, {90.0}, {}, {}});
  return bem2d::far_field_drift_force(bem2d::fixed_section_waves(result, 0), default_water_density, g);
}

TEST(BeamSeaDrift, AHeldBargeGetsItsLengthTimesTheFixedSectionsDrift) {
  const ShipModel ship = box_barge();
  ExternalTerms springs;
  springs.stiffness = 1e12 * Matrix6::Identity();
  double worst = 0.0;
  for (double kt : {0.3, 0.8, 1.5}) {
    const double omega = std::sqrt(g * kt / 1.0);
    const auto results = solve_conditions(ship, {{0.0, 90.0, omega}}, no_viscous_damping(), {}, springs);
    const auto drift = beam_sea_drift(ship, results).front();
    ASSERT_TRUE(drift.has_value());
    const double expected = 20.0 * fixed_box_drift(omega);
    worst = std::max(worst, std::abs(drift->sway / expected - 1.0));
    EXPECT_NEAR(drift->sway / expected, 1.0, 5e-3) << "K T " << kt;  // measured 0.17 % at most
    EXPECT_NEAR(drift->yaw / (drift->sway * 10.0), 0.0, 1e-9) << "fore-aft symmetric: no yaw moment";
  }
  std::printf("held barge: worst %.3f %% from L times the fixed 2D section's drift\n", 100.0 * worst);
}

TEST(BeamSeaDrift, ShortWavesGiveTheWallsFullReflectionOnTheFreeBarge) {
  const ShipModel ship = box_barge();
  const double wall = 0.5 * default_water_density * g * 20.0;
  const double omega = std::sqrt(g * 4.0);  // K T = 4: the wave hardly reaches under the keel (alpha_d = 1 - 3e-4)
  const auto results = solve_conditions(ship, {{0.0, 90.0, omega}, {0.0, 270.0, omega}}, no_viscous_damping(), {});
  const auto drift = beam_sea_drift(ship, results);
  std::printf("K T = 4: F_y / (rho g L / 2) = %.4f, the reflection formula %.4f\n", drift[0]->sway / wall,
              short_wave_drift(ship, results[0]).sway / wall);
  // Measured 1.0036 (the reflection formula: 1.0000). Limit 1 %.
  EXPECT_NEAR(drift[0]->sway / wall, 1.0, 0.01);
  EXPECT_NEAR(drift[1]->sway / drift[0]->sway, -1.0, 1e-9);  // towards starboard
  EXPECT_NEAR(short_wave_drift(ship, results[0]).sway / drift[0]->sway, 1.0, 0.01);
}

TEST(BeamSeaDrift, AShipWithoutViscousDampingTakesNoEnergyFromTheWaves) {
  // Wigley III free in beam seas, no viscous roll damping, direct diffraction in the equations
  // (the far field is the direct problem's): the sections' energy deficits sum to zero, while
  // each section's is not zero (a section of a rigid ship is forced by its neighbours).
  auto ship = seastrip::testing::wigley_ship("III", 21, 24, 25);
  auto options = ship.options();
  options.excitation = StripOptions::Excitation::direct;
  const ShipModel direct(ship.hull(), ship.loading(), ship.mass(), options);
  // Measured: the deficit is 0.063, 0.0041 and 0.00004 % of the incident energy flux along the
  // ship (L = 3 m) at lambda / L = 0.5, 1, 2, where the sections reflect 13.8, 0.12 and 0.00007 %
  // of it. Limit 0.1 %.
  std::vector<WaveCondition> conditions;
  const std::vector<double> ratios{0.5, 1.0, 2.0};
  for (double ratio : ratios) conditions.push_back({0.0, 90.0, std::sqrt(g * 2.0 * pi / (ratio * 3.0))});
  const auto results = solve_conditions(direct, conditions, no_viscous_damping(), {});
  const auto drift = beam_sea_drift(direct, results);
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    // sum w |R|^2 = (4 F_y / (rho g) - absorbed) / 2 from F_y = (rho g / 4) sum w (1 + |R|^2 - |T|^2).
    const double reflected = 0.5 * (4.0 * drift[c]->sway / (default_water_density * g) - drift[c]->absorbed_length);
    std::printf("lambda/L %.1f: absorbed %.2e of L, reflected %.2e of L\n", ratios[c], drift[c]->absorbed_length / 3.0, reflected / 3.0);
    EXPECT_LT(std::abs(drift[c]->absorbed_length), 1e-3 * 3.0) << ratios[c];
    EXPECT_GT(drift[c]->sway, 0.0) << ratios[c];
  }
}

}  // namespace
