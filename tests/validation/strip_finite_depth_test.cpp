// Strip theory in water of finite depth (StripOptions::water_depth): the sections solved in depth
// h, the wave number of omega^2 = g k tanh(kh) in the encounter frequency, the incident wave and
// its phase along the hull. Journee's Wigley III (model scale, L = 3 m, B = 0.3 m, T = 0.1875 m).
#include <gtest/gtest.h>

#include <cmath>

#include "../support/wigley.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/strip/seakeeping.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::strip;

constexpr double g = 9.81;

ShipModel wigley_in(double depth) { return seastrip::testing::wigley_ship("III", 21, 16, 25, depth); }

// A wave of length lambda in depth h: omega = sqrt(g k tanh kh), k = 2 pi / lambda.
WaveCondition wave_of_length(double wave_length, double speed, double heading, double depth) {
  return {speed, heading, waves::wave_frequency(2.0 * pi / wave_length, depth, g)};
}

TEST(StripFiniteDepth, EncounterFrequencyUsesTheFiniteDepthWaveNumber) {
  const double omega = 0.8, speed = 5.0, depth = 10.0;
  const double k = waves::wave_number(omega, depth, g);
  EXPECT_GT(k, omega * omega / g);
  EXPECT_DOUBLE_EQ(encounter_frequency(omega, speed, 180.0, g, depth), omega + k * speed);
  EXPECT_DOUBLE_EQ(encounter_frequency(omega, speed, 180.0, g), omega + omega * omega / g * speed);
}

// h = 20 B = 6 m = 32 T, head seas, Fn 0 and 0.2, lambda / L = 0.5 ... 2 (k h >= 6.3): heave and
// pitch within 0.1 % of deep water (of the RAO's own size, or of 1 % of the wave slope where
// they pass through zero).
TEST(StripFiniteDepth, TwentyBeamsDeepIsDeepWater) {
  const ShipModel deep = wigley_in(waves::deep_water);
  const ShipModel finite = wigley_in(6.0);
  double worst = 0.0;
  for (double speed : {0.0, 0.2 * std::sqrt(g * 3.0)}) {
    std::vector<WaveCondition> deep_conditions, finite_conditions;
    for (double ratio : {0.5, 0.8, 1.2, 2.0}) {
      deep_conditions.push_back(wave_of_length(ratio * 3.0, speed, 180.0, waves::deep_water));
      finite_conditions.push_back(wave_of_length(ratio * 3.0, speed, 180.0, 6.0));
    }
    const auto r_deep = solve_conditions(deep, deep_conditions, {}, {});
    const auto r_finite = solve_conditions(finite, finite_conditions, {}, {});
    for (std::size_t c = 0; c < r_deep.size(); ++c) {
      const double k = r_deep[c].wave_number;
      for (int mode : {2, 4}) {
        const double scale = mode == 2 ? 1.0 : k;
        const double size = std::max(std::abs(r_deep[c].motions_at_g(mode)), 0.01 * scale);
        const double error = std::abs(r_finite[c].motions_at_g(mode) - r_deep[c].motions_at_g(mode)) / size;
        worst = std::max(worst, error);
        EXPECT_LT(error, 0.001) << "U " << speed << " lambda " << 2.0 * pi / k << " mode " << mode;
      }
    }
  }
  std::printf("Wigley III, h = 20 B against deep water: largest RAO difference %.4f %%\n", 100.0 * worst);
}

// Long waves in shallow water (h / T = 1.5, lambda = 40 L, k h = 0.015) at zero speed: the ship
// follows the surface, heave 1 and pitch the wave slope k of the finite-depth wave number, which
// is 68 times the deep-water omega^2 / g there (1 / tanh kh). (At speed there is no such limit in shallow
// water: STF's -U^2 A33 pitch term, with the large heave added mass over a small keel clearance,
// makes pitch 1.46 times the slope at Fn 0.2, where the depth Froude number is 0.65.)
TEST(StripFiniteDepth, LongWavesInShallowWaterGiveUnitHeaveAndPitchPerWaveSlope) {
  const double depth = 1.5 * 0.1875;
  const ShipModel ship = wigley_in(depth);
  const auto condition = wave_of_length(40.0 * 3.0, 0.0, 180.0, depth);
  const auto r = solve_conditions(ship, {condition}, {}, {})[0];
  EXPECT_NEAR(r.wave_number, 2.0 * pi / 120.0, 1e-12);
  EXPECT_NEAR(r.wave_number / (condition.omega * condition.omega / g), 1.0 / std::tanh(r.wave_number * depth), 1e-9);
  EXPECT_NEAR(std::abs(r.motions_at_g(2)), 1.0, 0.01);
  EXPECT_NEAR(std::abs(r.motions_at_g(4)) / r.wave_number, 1.0, 0.02);
  EXPECT_NEAR(std::arg(r.motions_at_g(2)), 0.0, 0.05);
  EXPECT_NEAR(std::arg(r.motions_at_g(4)), -0.5 * pi, 0.05);
}

TEST(StripFiniteDepth, ADepthNotBelowTheKeelIsAnInputError) {
  try {
    (void)wigley_in(0.18);
    FAIL() << "a depth above the keel was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("water_depth"), std::string::npos) << message;
    EXPECT_NE(message.find("0.1875"), std::string::npos) << message;
  }
}

}  // namespace
