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
#include "seastrip/strip/irregular.hpp"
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

namespace {

// In a long-crested beam sea at zero speed `sea` gives the mean of the beam-sea drift,
// 2 int S(omega) F_y(omega) d omega: for the held barge against an independent quadrature of
// L times the fixed 2D section's drift over the spectrum (Simpson, 21 points), within 0.5 % (the
// sections at 48 against 120 panels and the sea's trapezoidal grid); quadratic in Hs; and none
// in oblique seas (nor in spread seas or at speed, by the same rule).
TEST(BeamSeaDrift, SeaStatesGiveTheSpectralMeanOfTheDrift) {
  const ShipModel ship = box_barge();
  ExternalTerms springs;
  springs.stiffness = 1e12 * Matrix6::Identity();
  SeaState sea;
  sea.name = "beam";
  sea.spectrum.kind = waves::SeaSpectrum::Kind::pierson_moskowitz;
  sea.spectrum.significant_height = 1.0;
  sea.spectrum.peak_period = 3.0;  // K_p T = 0.45
  sea.spectrum.mean_direction_deg = 90.0;
  SeaState higher = sea, oblique = sea;
  higher.spectrum.significant_height = 2.0;
  oblique.spectrum.mean_direction_deg = 60.0;
  const double wp = 2.0 * pi / sea.spectrum.peak_period;
  std::vector<double> omegas;
  for (int i = 0; i < 21; ++i) omegas.push_back(0.6 * wp + (3.0 * wp - 0.6 * wp) * i / 20.0);
  const auto results = evaluate_sea_states(ship, {sea, higher, oblique}, omegas, no_viscous_damping(), springs);
  ASSERT_TRUE(results[0].mean_drift_sway_beam_sea.has_value());
  double expected = 0.0;  // Simpson on the same 21 points
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const double weight = (i == 0 || i + 1 == omegas.size()) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    expected += weight * 2.0 * sea.spectrum(omegas[i]) * 20.0 * fixed_box_drift(omegas[i]);
  }
  expected *= (omegas[1] - omegas[0]) / 3.0;
  std::printf("held barge, PM Hs 1 m Tp 3 s beam sea: mean drift %.2f N, quadrature %.2f N\n", *results[0].mean_drift_sway_beam_sea, expected);
  EXPECT_NEAR(*results[0].mean_drift_sway_beam_sea / expected, 1.0, 5e-3);
  EXPECT_NEAR(*results[1].mean_drift_sway_beam_sea / *results[0].mean_drift_sway_beam_sea, 4.0, 1e-9);
  EXPECT_NEAR(*results[0].mean_drift_yaw_beam_sea, 0.0, 1e-9 * 10.0 * expected);  // fore-aft symmetric
  EXPECT_FALSE(results[2].mean_drift_sway_beam_sea.has_value());
}

}  // namespace
