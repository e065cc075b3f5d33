// Time-domain radiation of a ship at speed (issue 6, deliverable 1): the sectional memory model
// (memory/strip_memory.hpp) must reproduce the STF coefficients A(omega_e; U), B(omega_e; U),
// speed terms included, where the global kernel of B(omega; U) - B_inf(U) cannot (tested in
// tests/unit/memory/ship_memory_test.cpp). Wigley III at Fn 0.3 (Journee 1992 hull).
#include <gtest/gtest.h>

#include <cmath>

#include "../support/wigley.hpp"
#include "seastrip/memory/strip_memory.hpp"

namespace {

using namespace seastrip;

TEST(StripMemory, ReproducesStfWithTheSpeedTermsAtFroude03) {
  const auto ship = seastrip::testing::wigley_ship("III", 15, 16, 25);
  const double speed = 0.3 * std::sqrt(9.81 * 3.0);
  memory::StripMemoryOptions options;
  options.time_step = 0.02;  // T_e / 50 at omega_e = 6 rad/s
  options.frequencies = 100;
  options.window = 20.0;     // 20 s = 25 sqrt(L/g)
  const memory::StripMemory model(ship, speed, options);
  EXPECT_LT(model.section_kramers_kronig_damping(), 0.01);
  EXPECT_LT(model.section_kramers_kronig_added_mass(), 0.03);
  // omega_e sqrt(L/g) = 1.7 ... 4.4: through the heave/pitch and sway/yaw damping peaks.
  const std::vector<double> omegas{3.0, 4.5, 6.0, 8.0};
  const auto stf = strip::radiation_coefficients(ship, omegas, speed);
  const std::vector<std::pair<int, int>> entries{{2, 2}, {2, 4}, {4, 2}, {4, 4}, {1, 1}, {1, 5}, {5, 1}, {5, 5}, {3, 3}, {1, 3}};
  // Each entry of the model's A, B within 2 % of that entry's largest STF value.
  const auto check = [&](const auto& time_domain_model, const char* engine) {
    for (const auto& [k, j] : entries) {
      double a_scale = 0.0, b_scale = 0.0;
      for (const auto& c : stf) {
        a_scale = std::max(a_scale, std::abs(c.added_mass(k, j)));
        b_scale = std::max(b_scale, std::abs(c.damping(k, j)));
      }
      for (std::size_t i = 0; i < omegas.size(); ++i) {
        SCOPED_TRACE(::testing::Message() << engine << ", entry " << k + 1 << j + 1 << " omega_e " << omegas[i]);
        EXPECT_NEAR(time_domain_model.model_added_mass(omegas[i])(k, j), stf[i].added_mass(k, j), 0.02 * a_scale);
        EXPECT_NEAR(time_domain_model.model_damping(omegas[i])(k, j), stf[i].damping(k, j), 0.02 * b_scale);
      }
    }
  };
  check(model, "convolution");
  // The state-space engine (every active K_v, K_d entry realised) reproduces STF as well.
  const memory::ShipStateSpace state_space(model);
  RecordProperty("state_space_total_order", state_space.total_order());
  check(state_space, "state space");
  // The speed terms are really there: A55(U) differs from A55(0) by more than the tolerance.
  const auto at_rest = strip::radiation_coefficients(ship, {3.0}, 0.0);
  EXPECT_GT(std::abs(stf[0].added_mass(4, 4) - at_rest[0].added_mass(4, 4)), 0.2 * std::abs(stf[0].added_mass(4, 4)));
}

}  // namespace
