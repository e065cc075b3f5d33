// Ship radiation memory (numerics brief 4.2): the omega -> infinity decomposition of STF at speed,
// Kramers-Kronig at U = 0, and the residual report at U > 0.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/memory/ship_memory.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;

strip::ShipModel wigley(int stations = 31) { return seastrip::testing::wigley_ship("III", stations, 16, 25); }

TEST(ShipMemory, InfiniteFrequencyTermsAreTheHighFrequencyLimitOfStf) {
  const auto ship = wigley();
  const double speed = 1.63;  // Fn 0.3
  const auto terms = strip::infinite_frequency_terms(ship, speed);
  std::vector<bem2d::Matrix3> a_inf, zero;
  for (const auto& st : ship.stations()) {
    a_inf.push_back(st.solver->infinite_frequency_added_mass());
    zero.push_back(bem2d::Matrix3::Zero());
  }
  // With a = a_inf and b = 0 the operator form gives A_inf - C'/omega^2 and B_inf at any omega.
  for (double omega : {2.0, 7.0}) {
    const auto c = strip::strip_coefficients(ship, a_inf, zero, omega, speed);
    EXPECT_LT((c.added_mass - (terms.added_mass - terms.stiffness / (omega * omega))).norm(), 1e-9 * terms.added_mass.norm());
    EXPECT_LT((c.damping - terms.damping).norm(), 1e-9 * terms.added_mass.norm());
  }
  // King (1987): B35 = U A33_inf, B53 = -U A33_inf, C'55 = -U^2 A33_inf, C'66 = -U^2 A22_inf.
  const double a33 = terms.added_mass(2, 2);
  EXPECT_NEAR(terms.damping(2, 4), speed * a33, 1e-9 * a33);
  EXPECT_NEAR(terms.damping(4, 2), -speed * a33, 1e-9 * a33);
  EXPECT_NEAR(terms.stiffness(4, 4), -speed * speed * a33, 1e-9 * a33);
  EXPECT_NEAR(terms.stiffness(5, 5), -speed * speed * terms.added_mass(1, 1), 1e-9 * a33);
}

TEST(ShipMemory, KramersKronigAtZeroSpeedAndTheResidualReportAtSpeed) {
  const auto ship = wigley(21);
  const auto omegas = memory::ship_frequency_grid(ship, 80);
  const double omega_check = 0.5 * std::sqrt(9.81 / 3.0);  // omega_e sqrt(L/g) >= 0.5
  {
    const auto data = memory::compute_ship_radiation_data(ship, 0.0, omegas);
    const memory::ShipRetardation k(data);
    for (const auto& e : k.kramers_kronig(data, omega_check)) {
      if (e.k != e.j && !(e.k == 2 && e.j == 4) && !(e.k == 4 && e.j == 2)) continue;
      SCOPED_TRACE(::testing::Message() << "K" << e.k + 1 << e.j + 1);
      EXPECT_LT(e.damping, 0.01);
      EXPECT_LT(e.added_mass, 0.03);
    }
  }
  // At U > 0 the report is what matters: the global kernel of B(omega; U) - B_inf(U) cannot carry
  // the U^2 B33/omega^2 and U A33(omega) terms that diverge as omega -> 0 (see ship_memory.hpp).
  const auto moving = memory::compute_ship_radiation_data(ship, 1.63, omegas);
  const memory::ShipRetardation k_moving(moving);
  const auto report = k_moving.kramers_kronig(moving, omega_check);
  ASSERT_FALSE(report.empty());
  for (const auto& e : report) {
    EXPECT_TRUE(std::isfinite(e.added_mass) && std::isfinite(e.damping));
    if (e.k == 2 && e.j == 2) {
      EXPECT_LT(e.damping, 0.01);  // heave has no speed terms
    }
  }
}

}  // namespace
