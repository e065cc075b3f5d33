// Vertical wave loads (strip/loads.hpp): the mass distribution's integrals; the distribution that
// matches a ship; the loads close to zero at the aft end (there they are the residual of the heave
// and pitch equations) with and without speed; they vanish in very long waves; bad input is named.
#include "seastrip/strip/loads.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../../support/wigley.hpp"
#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::strip;

constexpr double g = 9.81;

TEST(MassDistribution, UniformBarIntegralsAreExact) {
  const MassDistribution bar{{-2.0, 3.0}, {10.0, 10.0}};
  EXPECT_NEAR(bar.mass(), 50.0, 1e-12);
  EXPECT_NEAR(bar.centre(), 0.5, 1e-12);
  EXPECT_NEAR(bar.pitch_gyradius(), 5.0 / std::sqrt(12.0), 1e-12);
  // int_1^3 10 (x - 1) x dx = 10 [x^3/3 - x^2/2]_1^3 = 10 (6 + 1/6) = 61.667.
  EXPECT_NEAR(bar.integral(1.0, 1, 1), 10.0 * (9.0 - 4.5 - 1.0 / 3.0 + 0.5), 1e-11);
  // A triangle: int of the linear m is exact too.
  const MassDistribution wedge{{0.0, 1.0, 2.0}, {0.0, 4.0, 0.0}};
  EXPECT_NEAR(wedge.mass(), 4.0, 1e-12);
  EXPECT_NEAR(wedge.centre(), 1.0, 1e-12);
}

TEST(MassDistribution, InvalidTablesAreReportedTogether) {
  const MassDistribution bad{{0.0, 0.0, 1.0}, {1.0, -2.0}};
  try {
    bad.validate("case.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("same length"), std::string::npos) << what;
    EXPECT_NE(what.find("increase strictly"), std::string::npos) << what;
    EXPECT_NE(what.find(">= 0 kg/m"), std::string::npos) << what;
  }
}

// A Wigley III whose mass properties are exactly those of its matching distribution.
struct LoadedWigley {
  ShipModel ship;
  MassDistribution distribution;
};

LoadedWigley loaded_wigley() {
  const auto first = seastrip::testing::wigley_ship("III", 31, 16, 25);
  auto distribution = MassDistribution::matching(first);
  auto mass = first.mass();
  mass.mass = distribution.mass();
  mass.centre_of_gravity.x() = distribution.centre();
  mass.pitch_gyradius = distribution.pitch_gyradius();
  StripOptions options = first.options();
  // Surge couples into pitch through m z_G (a longitudinal force with a lever), which vertical
  // loads do not carry; without it the pitch equation holds for vertical forces alone.
  options.include_surge = false;
  return {ShipModel(first.hull(), first.loading(), mass, options), distribution};
}

TEST(VerticalLoads, MatchingDistributionHasTheShipsMassProperties) {
  const auto ship = seastrip::testing::wigley_ship("III", 31, 16, 25);
  const auto d = MassDistribution::matching(ship);
  EXPECT_NEAR(d.mass(), ship.mass().mass, 1e-9 * ship.mass().mass);
  EXPECT_NEAR(d.centre(), ship.mass().centre_of_gravity.x(), 1e-3 * ship.length());
  EXPECT_NEAR(d.pitch_gyradius(), ship.mass().pitch_gyradius, 0.01 * ship.mass().pitch_gyradius);
}

TEST(VerticalLoads, CloseToZeroAtTheAftEndAndVanishInLongWaves) {
  const auto [ship, distribution] = loaded_wigley();
  const double stern = ship.hull().stations().front().x - ship.hull().midship_x();
  const VerticalLoadModel loads(ship, distribution, {{"aft end", stern}, {"midship", 0.0}});
  for (double speed : {0.0, 0.2 * std::sqrt(g * ship.length())}) {
    std::vector<WaveCondition> conditions;
    for (double ratio : {0.75, 1.0, 1.25, 1.5}) conditions.push_back({speed, 180.0, std::sqrt(g * 2.0 * pi / (ratio * ship.length()))});
    conditions.push_back({speed, 180.0, std::sqrt(g * 2.0 * pi / (40.0 * ship.length()))});
    const auto results = solve_conditions(ship, conditions, {}, {});
    const auto raos = vertical_load_raos(ship, loads, results);
    double shear_scale = 0.0, moment_scale = 0.0;
    for (std::size_t c = 0; c + 1 < conditions.size(); ++c) {
      // Scale: the midship moment and the wave's shear rho g B L / (2 pi) per unit amplitude.
      moment_scale = std::max(moment_scale, std::abs(raos[c].moment[1]));
      shear_scale = std::max(shear_scale, std::abs(raos[c].shear[1]));
    }
    ASSERT_GT(moment_scale, 0.0);
    // What vertical forces do not carry: the pitch inertia m z_G^2 of the longitudinal inertia
    // forces and the difference between C55 and rho g int B x^2 dx (rho g V z_B - m g z_G).
    double vertical_pitch_stiffness = 0.0;
    for (const auto& st : ship.stations()) {
      vertical_pitch_stiffness += st.weight * st.x * st.x * loads.station_heave_stiffness()[st.hull_index];
    }
    const double z_g = ship.mass().centre_of_gravity.z();
    for (std::size_t c = 0; c + 1 < conditions.size(); ++c) {
      // Shear at the aft end = the heave equation's residual; moment about it = the pitch
      // equation's residual, which is exactly the part vertical forces leave out.
      const double omega_e = results[c].encounter_frequency;
      const std::complex<double> left_out =
          (omega_e * omega_e * ship.mass().mass * z_g * z_g + vertical_pitch_stiffness - ship.restoring()(4, 4)) *
          results[c].motions(4);
      EXPECT_LT(std::abs(raos[c].shear[0]), 1e-6 * shear_scale) << "U " << speed << " condition " << c;
      EXPECT_LT(std::abs(raos[c].moment[0] + left_out), 1e-3 * moment_scale) << "U " << speed << " condition " << c;
    }
    // lambda = 40 L: the ship follows the wave, the loads nearly vanish.
    EXPECT_LT(std::abs(raos.back().moment[1]), 0.05 * moment_scale) << speed;
  }
}

TEST(VerticalLoads, MismatchedDistributionIsRejectedWithTheNumbers) {
  const auto ship = seastrip::testing::wigley_ship("III", 31, 16, 25);
  auto d = MassDistribution::matching(ship);
  for (auto& m : d.mass_per_length) m *= 1.1;
  try {
    const VerticalLoadModel loads(ship, d, {{"too far forward", 10.0}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("within 1 %"), std::string::npos) << what;
    EXPECT_NE(what.find("too far forward"), std::string::npos) << what;
  }
}

}  // namespace
