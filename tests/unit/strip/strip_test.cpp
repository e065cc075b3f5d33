// Strip theory (STF 1970) identities and limits: the speed terms against STF's Table 1 and the
// Timman-Newman symmetry, B_jj >= 0, Haskind = direct diffraction, head = following seas for a
// fore-aft symmetric hull at U = 0, long-wave limits, the omega_e < 0 branch, roll damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "seastrip/core/error.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/strip/added_resistance.hpp"
#include "seastrip/strip/irregular.hpp"
#include "seastrip/strip/seakeeping.hpp"
#include "../../support/box_barge.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::strip;

constexpr double g = 9.81;

ShipModel wigley(const char* model = "III", int stations = 31) {
  return seastrip::testing::wigley_ship(model, stations, 16, 25);
}

WaveCondition head_wave(double wave_length, double speed, double heading = 180.0) {
  return {speed, heading, std::sqrt(g * 2.0 * pi / wave_length)};
}

TEST(StripCoefficients, SpeedTermsAreThoseOfSalvesenTuckFaltinsenTable1) {
  const ShipModel ship = wigley();
  const double omega = 5.0;
  const double speed = 1.2;
  std::vector<bem2d::Matrix3> a, b;
  double a33 = 0, b33 = 0, xa33 = 0, xb33 = 0, x2a33 = 0, x2b33 = 0, a22 = 0, b22 = 0, xa22 = 0, xb22 = 0, x2a22 = 0,
         x2b22 = 0, a24 = 0, b24 = 0, xa24 = 0, xb24 = 0;
  for (const auto& st : ship.stations()) {
    auto r = st.solver->solve({omega, {90.0}, {}, {}});
    // The section's a24 and a42 agree only to the BEM's discretisation error; symmetrise so that
    // this test checks the strip assembly alone (section symmetry is tested in bem2d).
    r.added_mass = 0.5 * (r.added_mass + r.added_mass.transpose()).eval();
    r.damping = 0.5 * (r.damping + r.damping.transpose()).eval();
    a.push_back(r.added_mass);
    b.push_back(r.damping);
    const double w = st.weight, x = st.x;
    a33 += w * r.added_mass(1, 1), b33 += w * r.damping(1, 1);
    xa33 += w * x * r.added_mass(1, 1), xb33 += w * x * r.damping(1, 1);
    x2a33 += w * x * x * r.added_mass(1, 1), x2b33 += w * x * x * r.damping(1, 1);
    a22 += w * r.added_mass(0, 0), b22 += w * r.damping(0, 0);
    xa22 += w * x * r.added_mass(0, 0), xb22 += w * x * r.damping(0, 0);
    x2a22 += w * x * x * r.added_mass(0, 0), x2b22 += w * x * x * r.damping(0, 0);
    a24 += w * r.added_mass(0, 2), b24 += w * r.damping(0, 2);
    xa24 += w * x * r.added_mass(0, 2), xb24 += w * x * r.damping(0, 2);
  }
  const auto c = strip_coefficients(ship, a, b, omega, speed);
  const double U = speed, w2 = omega * omega;
  const auto near = [](double value, double expected, int line = __builtin_LINE()) {
    EXPECT_NEAR(value, expected, 1e-9 * (1.0 + std::abs(expected))) << "line " << line;
  };
  // STF (1970) Table 1, no transom terms (pitch bow down, yaw bow to port).
  near(c.added_mass(2, 2), a33);
  near(c.damping(2, 2), b33);
  near(c.added_mass(2, 4), -xa33 - U / w2 * b33);
  near(c.damping(2, 4), -xb33 + U * a33);
  near(c.added_mass(4, 2), -xa33 + U / w2 * b33);
  near(c.damping(4, 2), -xb33 - U * a33);
  near(c.added_mass(4, 4), x2a33 + U * U / w2 * a33);
  near(c.damping(4, 4), x2b33 + U * U / w2 * b33);
  near(c.added_mass(1, 5), xa22 + U / w2 * b22);
  near(c.damping(1, 5), xb22 - U * a22);
  near(c.added_mass(5, 1), xa22 - U / w2 * b22);
  near(c.damping(5, 1), xb22 + U * a22);
  near(c.added_mass(5, 5), x2a22 + U * U / w2 * a22);
  near(c.damping(5, 5), x2b22 + U * U / w2 * b22);
  near(c.added_mass(3, 5), xa24 + U / w2 * b24);
  near(c.added_mass(5, 3), xa24 - U / w2 * b24);
  near(c.damping(3, 5), xb24 - U * a24);
  near(c.damping(5, 3), xb24 + U * a24);
  // Timman-Newman: A_kj(U) = A_jk(-U), so the speed parts of A35 and A53 are opposite.
  const auto zero = strip_coefficients(ship, a, b, omega, 0.0);
  near(c.added_mass(2, 4) - zero.added_mass(2, 4), -(c.added_mass(4, 2) - zero.added_mass(4, 2)));
  near(c.damping(2, 4) - zero.damping(2, 4), -(c.damping(4, 2) - zero.damping(4, 2)));
  const auto reverse = strip_coefficients(ship, a, b, omega, -speed);
  EXPECT_LT((c.added_mass - reverse.added_mass.transpose()).norm(), 1e-10 * c.added_mass.norm())
      << c.added_mass << "\n\n" << reverse.added_mass.transpose();
  EXPECT_LT((c.damping - reverse.damping.transpose()).norm(), 1e-10 * c.damping.norm());
}

TEST(StripTheory, DiagonalDampingIsNonNegativeAndHaskindEqualsDirect) {
  const ShipModel ship = wigley();
  std::vector<WaveCondition> conditions;
  for (double speed : {0.0, 1.63}) {
    for (double heading : {180.0, 135.0, 90.0, 45.0}) {
      for (double lambda_over_l : {0.6, 1.0, 1.5, 2.5}) conditions.push_back(head_wave(3.0 * lambda_over_l, speed, heading));
    }
  }
  const auto results = compute_hydrodynamics(ship, conditions);
  for (const auto& r : results) {
    if (!r.valid) continue;
    for (int j = 1; j < 6; ++j) EXPECT_GE(r.damping(j, j), 0.0) << j;
    // Antisymmetric modes in head or following seas are zero to round-off: measure every error
    // against the mode's own force plus 1e-9 of the heave force.
    const double floor = 1e-9 * std::abs(r.froude_krylov(2));
    const double heave_scale = std::abs(r.froude_krylov(2)) + std::abs(r.diffraction(2));
    const double pitch_scale = std::abs(r.froude_krylov(4)) + std::abs(r.diffraction(4)) + floor;
    EXPECT_LT(std::abs(r.diffraction(2) - r.diffraction_haskind(2)), 0.02 * heave_scale);
    EXPECT_LT(std::abs(r.diffraction(4) - r.diffraction_haskind(4)), 0.02 * pitch_scale);
    {
      for (int j : {1, 3, 5}) {
        const double scale = std::abs(r.froude_krylov(j)) + std::abs(r.diffraction(j)) + floor;
        EXPECT_LT(std::abs(r.diffraction(j) - r.diffraction_haskind(j)), 0.02 * scale) << j;
      }
    }
  }
}

TEST(StripTheory, SymmetricHullHasEqualHeaveAndPitchInHeadAndFollowingSeasAtZeroSpeed) {
  const ShipModel ship = wigley();
  const auto results = solve_conditions(ship, {head_wave(3.0, 0.0, 180.0), head_wave(3.0, 0.0, 0.0),
                                               head_wave(4.5, 0.0, 180.0), head_wave(4.5, 0.0, 0.0)},
                                        {}, {});
  for (int i = 0; i < 4; i += 2) {
    EXPECT_NEAR(std::abs(results[i].motions_at_g(2)), std::abs(results[i + 1].motions_at_g(2)), 1e-6);
    EXPECT_NEAR(std::abs(results[i].motions_at_g(4)), std::abs(results[i + 1].motions_at_g(4)), 1e-6);
  }
}

TEST(StripTheory, LongWavesGiveUnitHeaveAndPitchPerWaveSlope) {
  const ShipModel ship = wigley();
  for (double speed : {0.0, 1.08}) {
    const auto r = solve_conditions(ship, {head_wave(3.0 * 40.0, speed)}, {}, {})[0];
    EXPECT_NEAR(std::abs(r.motions_at_g(2)), 1.0, 0.01) << speed;
    EXPECT_NEAR(std::abs(r.motions_at_g(4)) / r.wave_number, 1.0, 0.02) << speed;
    // Phases: heave follows the crest at O, pitch (bow down +) lags the slope: -90 deg in head seas.
    EXPECT_NEAR(std::arg(r.motions_at_g(2)), 0.0, 0.05);
    EXPECT_NEAR(std::arg(r.motions_at_g(4)), -0.5 * pi, 0.05);
  }
}

TEST(StripTheory, EncounterFrequencyFollowsTheHeadingConvention) {
  EXPECT_GT(encounter_frequency(0.8, 5.0, 180.0), 0.8);  // head seas
  EXPECT_DOUBLE_EQ(encounter_frequency(0.8, 5.0, 90.0), 0.8 - 0.8 * 0.8 / default_gravity * 5.0 * std::cos(pi / 2));
  EXPECT_LT(encounter_frequency(0.8, 5.0, 0.0), 0.8);    // following seas
  EXPECT_LT(encounter_frequency(3.0, 5.0, 0.0), 0.0);    // overtaking waves
}

TEST(StripTheory, ResponseIsContinuousThroughZeroEncounterFrequency) {
  // Following seas: omega_e = 0 at omega_c = g / U. Just either side the complex RAO (relative to
  // e^{i omega_e t} with the signed omega_e) tends to the same quasi-static response.
  // Speed chosen so that the riding wave is 2 L long (the forces change slowly with k there).
  const ShipModel ship = wigley();
  const double heading = 20.0;
  const double speed = std::sqrt(6.0 * g / (2.0 * pi)) / std::cos(heading * pi / 180.0);
  const double critical = g / (speed * std::cos(heading * pi / 180.0));
  const auto r = solve_conditions(ship, {{speed, heading, critical * 0.985}, {speed, heading, critical * 1.015}}, {}, {});
  ASSERT_TRUE(r[0].valid && r[1].valid);
  EXPECT_GT(r[0].encounter_frequency, 0.0);
  EXPECT_LT(r[1].encounter_frequency, 0.0);
  for (int j : {2, 3, 4}) {
    const double scale = std::max(std::abs(r[0].motions_at_g(j)), std::abs(r[1].motions_at_g(j)));
    EXPECT_LT(std::abs(r[0].motions_at_g(j) - r[1].motions_at_g(j)), 0.1 * scale) << j;
  }
  // Exactly riding with the waves is rejected clearly, not crashed.
  const auto riding = solve_conditions(ship, {{speed, heading, critical}}, {}, {});
  EXPECT_FALSE(riding[0].valid);
  EXPECT_NE(riding[0].message.find("encounter frequency"), std::string::npos);
}

TEST(StripTheory, ViscousRollDampingLowersTheBeamSeaRollPeakAndGrowsWithSpeed) {
  // S-175 (examples/s175/s175.seaway), GM 1 m: the undamped roll peak is set by the small wave damping.
  const geometry::Hull hull(io::read_seaway_hull(SEASTRIP_SOURCE_DIR "/examples/s175/s175.seaway"));
  const geometry::LoadingCondition loading{9.5, 0.0};
  const auto h = geometry::compute_hydrostatics(hull, loading, 9.5, 1025.0);
  auto mass = ShipModel::default_mass_properties(hull, loading, h.km_transverse - 1.0, 1025.0);
  mass.roll_gyradius = 0.38 * 25.4;
  const ShipModel s175(hull, loading, mass, StripOptions{});
  double omega_n = 0.4;
  for (int i = 0; i < 4; ++i) {
    const auto r = compute_hydrodynamics(s175, {{0.0, 90.0, omega_n}})[0];
    const double zg = mass.centre_of_gravity.z();
    const double inertia_g = mass.mass * mass.roll_gyradius * mass.roll_gyradius;
    const double a44_g = r.added_mass(3, 3) + 2.0 * zg * r.added_mass(1, 3) + zg * zg * r.added_mass(1, 1);
    omega_n = std::sqrt(1025.0 * default_gravity * h.volume * 1.0 / (inertia_g + a44_g));
  }
  // The undamped peak is sharp (wave damping ~0.05 % of critical): compare the peaks of a fine
  // scan around the estimate, one hydrodynamic pass, motions solved with and without Ikeda.
  std::vector<WaveCondition> scan;
  for (int i = 0; i < 41; ++i) scan.push_back({0.0, 90.0, omega_n * (0.92 + 0.16 * i / 40.0)});
  auto inviscid = compute_hydrodynamics(s175, scan);
  auto viscous = inviscid;
  ShipRollDampingModel none;
  none.kind = ShipRollDampingModel::Kind::none;
  solve_motions(s175, inviscid, none, {});
  solve_motions(s175, viscous, {}, {});
  double peak_inviscid = 0.0, peak_viscous = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    peak_inviscid = std::max(peak_inviscid, std::abs(inviscid[i].motions_at_g(3)));
    peak_viscous = std::max(peak_viscous, std::abs(viscous[i].motions_at_g(3)));
    EXPECT_GT(viscous[i].roll_damping.added(), 0.0);
  }
  EXPECT_LT(peak_viscous, 0.7 * peak_inviscid);
  const ShipModel ship = wigley("IV");
  // Ikeda's speed effects: friction grows as (1 + 4.1 U/(omega L)), eddy falls, lift appears.
  const ShipRollDampingModel ikeda;
  const auto at_rest = ship_roll_damping(ship, ikeda, 0.1, 6.0, 0.0, 1.0);
  const auto moving = ship_roll_damping(ship, ikeda, 0.1, 6.0, 1.08, 1.0);
  EXPECT_NEAR(moving.friction / at_rest.friction, 1.0 + 4.1 * 1.08 / (6.0 * 3.0), 1e-12);
  EXPECT_LT(moving.eddy, at_rest.eddy);
  EXPECT_EQ(at_rest.lift, 0.0);
  EXPECT_GT(moving.lift, 0.0);
  EXPECT_DOUBLE_EQ(at_rest.wave_speed_correction, 0.0);
}

TEST(StripTheory, IteratedRollAmplitudeReproducesItself) {
  const ShipModel ship = wigley("IV");
  RollLinearisation lin;
  lin.wave_amplitude = 0.01;
  const auto r = solve_conditions(ship, {{0.0, 90.0, 4.4}}, {}, lin)[0];
  EXPECT_NEAR(r.roll_amplitude, lin.wave_amplitude * std::abs(r.motions(3)), 1e-6 * r.roll_amplitude);
  EXPECT_GT(r.roll_iterations, 1);
}

TEST(IrregularSeas, LongWavesGiveHeaveOfHalfTheSignificantWaveHeight) {
  const ShipModel ship = wigley();
  SeaState sea;
  sea.name = "swell";
  sea.spectrum.kind = waves::SeaSpectrum::Kind::pierson_moskowitz;
  sea.spectrum.significant_height = 0.05;
  sea.spectrum.peak_period = 8.0;  // lambda_p = 100 m = 33 L
  std::vector<double> omegas;
  for (int i = 0; i < 60; ++i) omegas.push_back(0.3 + 0.05 * i);
  ShipRollDampingModel none;
  none.kind = ShipRollDampingModel::Kind::none;
  const auto result = evaluate_sea_states(ship, {sea}, omegas, none)[0];
  EXPECT_NEAR(result.wave_significant_height, 0.05, 0.002);
  const auto& heave = result.responses[2];
  EXPECT_EQ(heave.quantity, "heave");
  EXPECT_NEAR(heave.significant_amplitude() / (0.5 * result.wave_significant_height), 1.0, 0.02);
  // Tz of heave = Tz of the waves at zero speed when the RAO is flat (PM: Tp / 1.4077).
  EXPECT_NEAR(heave.zero_crossing_period(), 8.0 / waves::pierson_moskowitz_peak_to_zero_crossing(), 0.3);
}

TEST(IrregularSeas, SpectralRollLinearisationConverges) {
  const ShipModel ship = wigley("IV");
  SeaState sea;
  sea.name = "beam";
  sea.spectrum.significant_height = 0.04;
  sea.spectrum.peak_period = 1.4;
  sea.spectrum.mean_direction_deg = 90.0;
  std::vector<double> omegas;
  for (int i = 0; i < 50; ++i) omegas.push_back(2.0 + 0.12 * i);
  const auto ikeda = evaluate_sea_states(ship, {sea}, omegas, {})[0];
  ShipRollDampingModel none;
  none.kind = ShipRollDampingModel::Kind::none;
  const auto inviscid = evaluate_sea_states(ship, {sea}, omegas, none)[0];
  EXPECT_GT(ikeda.roll_velocity_std, 0.0);
  EXPECT_NEAR(std::sqrt(ikeda.responses[3].m2), ikeda.roll_velocity_std, 1e-4 * ikeda.roll_velocity_std);
  EXPECT_LT(ikeda.responses[3].significant_amplitude(), inviscid.responses[3].significant_amplitude());
}

TEST(IrregularSeas, MeanAddedResistanceIsTheSpectralIntegralOfTheRegularWaveOne) {
  // R_bar = 2 int S(omega) R_aw(omega) d omega: against the regular-wave R_aw on an independent,
  // four times finer grid (Simpson), and exactly quadratic in Hs.
  const ShipModel ship = wigley();
  SeaState sea;
  sea.name = "head";
  sea.spectrum.significant_height = 0.05;
  sea.spectrum.peak_period = 1.4;  // lambda_p / L = 1.0
  sea.spectrum.mean_direction_deg = 180.0;
  sea.speed = 0.3 * std::sqrt(9.81 * 3.0);
  std::vector<double> omegas;
  for (int i = 0; i < 80; ++i) omegas.push_back(2.0 + 0.1 * i);
  ShipRollDampingModel none;
  none.kind = ShipRollDampingModel::Kind::none;
  const double mean = evaluate_sea_states(ship, {sea}, omegas, none)[0].mean_added_resistance;
  std::vector<WaveCondition> fine;
  const int n = 320;
  for (int i = 0; i <= n; ++i) fine.push_back({sea.speed, 180.0, omegas.front() + (omegas.back() - omegas.front()) * i / n});
  const auto results = solve_conditions(ship, fine, none, {});
  double integral = 0.0;
  const double h = (omegas.back() - omegas.front()) / n;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    integral += weight * h / 3.0 * 2.0 * sea.spectrum(fine[static_cast<std::size_t>(i)].omega) *
                added_resistance(ship, results[static_cast<std::size_t>(i)]);
  }
  EXPECT_GT(mean, 0.0);
  EXPECT_NEAR(mean / integral, 1.0, 0.01);
  sea.spectrum.significant_height = 0.1;
  EXPECT_NEAR(evaluate_sea_states(ship, {sea}, omegas, none)[0].mean_added_resistance / mean, 4.0, 1e-9);
}

// A box barge, L 20 m, B 4 m, T 1 m: flat bow and transom.
ShipModel box_barge() { return seastrip::testing::box_barge(); }

TEST(AddedResistance, ShortWavesOnAFlatBowGiveTheWallsReflection) {
  // Head seas, zero speed, k T = 20: the flat bow of beam B reflects rho g zeta^2 B / 2, the sides
  // (parallel to the waves' travel) and the transom (in the shadow) nothing.
  const ShipModel ship = box_barge();
  ConditionResult r;
  r.condition = {0.0, 180.0, std::sqrt(9.81 * 20.0)};
  r.wave_number = 20.0;
  const double wall = 0.5 * default_water_density * 9.81 * 4.0;
  EXPECT_NEAR(added_resistance_short_wave(ship, r) / wall, 1.0, 1e-6);
  // At speed the reflection grows by 1 + 2 omega U / g (t_x = 0 on the bow).
  r.condition.speed = 2.0;
  EXPECT_NEAR(added_resistance_short_wave(ship, r) / wall, 1.0 + 2.0 * r.condition.omega * 2.0 / 9.81, 1e-6);
  // Following seas: the transom reflects, pushing the barge ahead.
  r.condition = {0.0, 0.0, std::sqrt(9.81 * 20.0)};
  EXPECT_NEAR(added_resistance_short_wave(ship, r) / wall, -1.0, 1e-6);
  // Beam seas: the side wall's reflection pushes sideways, not against the motion.
  r.condition = {0.0, 90.0, std::sqrt(9.81 * 20.0)};
  EXPECT_NEAR(added_resistance_short_wave(ship, r), 0.0, 1e-9 * wall);
  // Very short waves (k T = 1000, where I1 overflows a double): still the wall.
  r.condition = {0.0, 180.0, std::sqrt(9.81 * 1000.0)};
  r.wave_number = 1000.0;
  EXPECT_NEAR(added_resistance_short_wave(ship, r) / wall, 1.0, 1e-9);
  // Long waves pass under the keel: alpha_d(kT) -> 0.
  r.condition = {0.0, 180.0, std::sqrt(9.81 * 0.01)};
  r.wave_number = 0.01;
  EXPECT_LT(added_resistance_short_wave(ship, r), 1e-3 * wall);
}

TEST(ReflectionDrift, ShortWavesPushTheSideWallAsThe2DWall) {
  // Zero speed, k T = 20 (alpha_d = 1). The starboard side of the box (L 20 m) reflects a wave
  // travelling towards port with (rho g / 2) L sin^2(beta), the 2D wall of docs/theory/bem2d.md
  // at beam incidence; a wave from the bow quarter also meets the flat bow (B 4 m), which pushes
  // aft with (rho g / 2) B cos^2(beta). The box is fore-aft symmetric: no yaw moment.
  const ShipModel ship = box_barge();
  const double side = 0.5 * default_water_density * 9.81 * 20.0, bow = 0.5 * default_water_density * 9.81 * 4.0;
  ConditionResult r;
  r.wave_number = 20.0;
  for (double heading : {90.0, 120.0, 270.0}) {
    r.condition = {0.0, heading, std::sqrt(9.81 * 20.0)};
    const auto drift = short_wave_drift(ship, r);
    const double beta = heading * pi / 180.0;
    const double s = std::sin(beta), c = std::cos(beta);
    EXPECT_NEAR(drift.sway / side, (s > 0.0 ? 1.0 : -1.0) * s * s, 1e-6) << heading;
    EXPECT_NEAR(drift.surge / bow, c < 0.0 ? -c * c : 0.0, 1e-6) << heading;
    EXPECT_NEAR(drift.yaw / (side * 10.0), 0.0, 1e-9) << heading;
    EXPECT_NEAR(added_resistance_short_wave(ship, r), -drift.surge, 1e-9 * bow);
  }
}

TEST(ReflectionDrift, TheYawMomentOfAForeAftSymmetricHullChangesSignWithTheMirroredHeading) {
  // Wigley III at zero speed, k T = 20. Mirroring x -> -x maps heading beta to 180 - beta and
  // changes the sign of the yaw moment, not of the sway force. Waves from the starboard bow
  // (beta = 120 deg, travelling towards -x and +y) push the forebody to port: bow to port, M_z > 0.
  const ShipModel ship = wigley();
  ConditionResult r;
  r.wave_number = 20.0 / 0.1875;
  const auto at = [&](double heading) {
    r.condition = {0.0, heading, std::sqrt(9.81 * r.wave_number)};
    return short_wave_drift(ship, r);
  };
  const auto bow_quarter = at(120.0), stern_quarter = at(60.0);
  EXPECT_GT(bow_quarter.sway, 0.0);
  EXPECT_GT(bow_quarter.yaw, 0.0);
  EXPECT_NEAR(stern_quarter.sway / bow_quarter.sway, 1.0, 1e-9);
  EXPECT_NEAR(stern_quarter.yaw / bow_quarter.yaw, -1.0, 1e-9);
  EXPECT_NEAR(stern_quarter.surge / bow_quarter.surge, -1.0, 1e-9);
}

TEST(Spectra, MomentsAndSpreadingAreNormalised) {
  for (auto kind : {waves::SeaSpectrum::Kind::pierson_moskowitz, waves::SeaSpectrum::Kind::jonswap}) {
    waves::SeaSpectrum s;
    s.kind = kind;
    s.significant_height = 3.0;
    s.peak_period = 9.0;
    double m0 = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double w = 0.05 + i * 0.0005;
      m0 += s(w) * 0.0005;
    }
    EXPECT_NEAR(4.0 * std::sqrt(m0), 3.0, 0.03);
  }
  waves::SeaSpectrum spread;
  spread.spreading_exponent = 1.0;
  spread.direction_count = 181;
  const auto dirs = waves::spreading_directions(spread);
  double total = 0.0, second = 0.0;
  for (const auto& d : dirs) {
    total += d.weight;
    const double offset = (d.heading_deg - spread.mean_direction_deg) * pi / 180.0;
    second += d.weight * offset * offset;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  // (2/pi) cos^2: variance of the direction pi^2/12 - 1/2.
  EXPECT_NEAR(second, pi * pi / 12.0 - 0.5, 1e-3);
}

TEST(ShipModel, RejectsAnUnstableLoading) {
  const auto hull = geometry::Hull::wigley_model("III");
  const geometry::LoadingCondition loading{0.1875, 0.0};
  const auto mass = ShipModel::default_mass_properties(hull, loading, 0.25, 1000.0);
  EXPECT_THROW(ShipModel(hull, loading, mass, StripOptions{}), InputError);
}

}  // namespace

namespace {

TEST(StripTheory, FrequencyGridInterpolationMatchesExactSolves) {
  // Many distinct encounter frequencies switch the sections to a geometric grid with linear
  // interpolation in ln(omega_e); it must reproduce exact solves closely.
  const auto hull = geometry::Hull::wigley_model("III", 31, 25);
  const geometry::LoadingCondition loading{0.1875, 0.0};
  auto mass = ShipModel::default_mass_properties(hull, loading, 0.12, 1000.0);
  mass.pitch_gyradius = 0.75;
  StripOptions exact_options;
  exact_options.water_density = 1000.0;
  exact_options.panels = 16;
  exact_options.frequency_grid_count = 1000;
  StripOptions grid_options = exact_options;
  grid_options.frequency_grid_count = 48;
  const ShipModel exact_ship(hull, loading, mass, exact_options);
  const ShipModel grid_ship(hull, loading, mass, grid_options);
  std::vector<WaveCondition> conditions;
  for (double speed : {0.0, 0.8, 1.6}) {
    for (double heading : {180.0, 120.0}) {
      for (int i = 0; i < 20; ++i) conditions.push_back({speed, heading, 3.0 + 0.2 * i});
    }
  }
  const auto exact = solve_conditions(exact_ship, conditions, {}, {});
  const auto grid = solve_conditions(grid_ship, conditions, {}, {});
  double worst = 0.0;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    for (int j : {2, 3, 4}) {
      const double scale = std::abs(exact[c].motions_at_g(j)) + 1e-3 * std::abs(exact[c].motions_at_g(2));
      worst = std::max(worst, std::abs(grid[c].motions_at_g(j) - exact[c].motions_at_g(j)) / scale);
    }
  }
  EXPECT_LT(worst, 0.005);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

}  // namespace

namespace {

TEST(StripTheory, SideDiffractedElevationIsTheSectionsOwnAndLargerOnTheWeatherSide) {
  // compute_hydrodynamics(side_elevations) hands on the 2D solver's diffracted elevation beside
  // each station (with the station's incident phase); in beam waves from starboard the incident +
  // diffracted wave is higher on the weather (starboard) side than on the lee side.
  const ShipModel ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  const double omega = std::sqrt(g * 2.0 * pi / 0.6);  // lambda 0.6 m over a 0.3 m beam
  const auto results = compute_hydrodynamics(ship, {{0.0, 90.0, omega}, {0.0, 135.0, omega}}, {}, {.side_elevations = true});
  const std::size_t mid = ship.stations().size() / 2;
  const auto& station = ship.stations()[mid];
  const double y = station_side_offset(ship, station.hull_index);
  bem2d::FrequencyRequest request;
  request.omega = omega;
  request.headings_deg = {90.0};
  request.elevation_points_y = {-y, y};
  const auto direct = station.solver->solve(request);
  ASSERT_EQ(results[0].section_side_diffracted_elevation.size(), ship.stations().size());
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(std::abs(results[0].section_side_diffracted_elevation[mid][side] - direct.excitation[0].diffracted_elevation[side]),
                0.0, 1e-9);
  }
  const double k = omega * omega / g;
  const auto total = [&](const ConditionResult& r, int side) {
    const double y_side = side == 0 ? -y : y;
    const double beta = r.condition.heading_deg * pi / 180.0;
    const std::complex<double> incident = std::polar(1.0, -k * (station.x * std::cos(beta) + y_side * std::sin(beta)));
    return std::abs(incident + r.section_side_diffracted_elevation[mid][side]);
  };
  for (const auto& r : results) {
    EXPECT_GT(total(r, 0), total(r, 1) + 0.2) << r.condition.heading_deg;
    EXPECT_GT(std::abs(r.section_side_diffracted_elevation[mid][1]), 0.1) << r.condition.heading_deg;
  }
  // Without the flag nothing extra is computed.
  EXPECT_TRUE(compute_hydrodynamics(ship, {{0.0, 90.0, omega}})[0].section_side_diffracted_elevation.empty());
}

}  // namespace

namespace {

#ifdef _OPENMP
// The sections are solved as one batch over stations x frequency nodes, cut into as many runs of
// nodes per station as the thread count asks for, and a condition between two runs gets its two
// nodes' terms in either order. Its results must not depend on the thread count: one thread (a
// run per station) against sixteen (5 runs of 10 nodes on 31 stations), every sectional and
// global output to the bit, with the side elevations and hull pressures.
TEST(StripTheory, SectionResultsAreTheSameOnAnyNumberOfThreads) {
  StripOptions options;
  options.water_density = 1000.0;
  options.panels = 12;
  options.frequency_grid_count = 48;
  const auto hull = geometry::Hull::wigley_model("III", 31, 25);
  const geometry::LoadingCondition loading{0.1875, 0.0};
  const ShipModel ship(hull, loading, ShipModel::default_mass_properties(hull, loading, 0.12, 1000.0), options);
  std::vector<WaveCondition> conditions;
  for (double speed : {0.0, 1.2}) {
    for (double heading : {180.0, 135.0, 30.0}) {
      for (int i = 0; i < 30; ++i) conditions.push_back({speed, heading, 2.0 + 0.17 * i});
    }
  }
  const SectionOutputs outputs{true, true};
  const int before = omp_get_max_threads();
  std::vector<std::vector<ConditionResult>> runs;
  for (int threads : {1, 16}) {
    omp_set_num_threads(threads);
    runs.push_back(compute_hydrodynamics(ship, conditions, {}, outputs));
  }
  omp_set_num_threads(before);
  const auto same = [](const auto& a, const auto& b) { return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0; };
  int compared = 0;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    const auto& one = runs[0][c];
    const auto& many = runs[1][c];
    ASSERT_EQ(one.valid, many.valid) << c;
    if (!one.valid) continue;
    EXPECT_TRUE((one.added_mass.array() == many.added_mass.array()).all()) << c;
    EXPECT_TRUE((one.damping.array() == many.damping.array()).all()) << c;
    EXPECT_TRUE((one.excitation.array() == many.excitation.array()).all()) << c;
    EXPECT_TRUE((one.diffraction.array() == many.diffraction.array()).all()) << c;
    EXPECT_TRUE(same(one.section_froude_krylov, many.section_froude_krylov)) << c;
    EXPECT_TRUE(same(one.section_diffraction, many.section_diffraction)) << c;
    EXPECT_TRUE(same(one.section_side_diffracted_elevation, many.section_side_diffracted_elevation)) << c;
    ASSERT_EQ(one.section_hull_pressures.size(), many.section_hull_pressures.size());
    for (std::size_t s = 0; s < one.section_hull_pressures.size(); ++s) {
      EXPECT_TRUE((one.section_hull_pressures[s].diffraction.array() == many.section_hull_pressures[s].diffraction.array()).all()) << c;
    }
    ++compared;
  }
  EXPECT_GT(compared, 150);
}
#endif

}  // namespace
