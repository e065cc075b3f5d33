// Non-linear hydrostatics of a ship strip by strip (issue 6): in still water the wetted hull
// balances the weight, its small-motion stiffness is the hydrostatics module's C, and a heeled
// ship in equilibrium of heave and pitch has the GZ of geometry::righting_arm_curve.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "../../support/wigley.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/timedomain/ship_wetted_hull.hpp"

namespace {

using namespace seastrip;

TEST(ShipWettedHull, StillWaterEquilibriumAndStiffnessAreTheHydrostatics) {
  const auto ship = seastrip::testing::wigley_ship("IV", 31, 16, 25);
  const timedomain::ShipWettedHull hull(ship);
  const double mg = ship.mass().mass * 9.81;
  const auto rest = hull.forces(strip::Vector6::Zero(), {}, false);
  EXPECT_LT(std::abs(rest.hydrostatic(2)), 2e-3 * mg);
  EXPECT_LT(std::abs(rest.hydrostatic(4)), 2e-3 * mg * 3.0);
  EXPECT_LT(rest.hydrostatic.cwiseAbs()(3), 1e-9 * mg);
  const auto& c = ship.restoring();
  for (int j : {2, 3, 4}) {
    strip::Vector6 plus = strip::Vector6::Zero(), minus = strip::Vector6::Zero();
    const double step = 1e-4;
    plus(j) = step;
    minus(j) = -step;
    const strip::Vector6 derivative =
        (hull.forces(plus, {}, false).hydrostatic - hull.forces(minus, {}, false).hydrostatic) / (2.0 * step);
    for (int k : {2, 3, 4}) {
      SCOPED_TRACE(::testing::Message() << "C" << k + 1 << j + 1);
      EXPECT_NEAR(-derivative(k), c(k, j), 0.01 * std::sqrt(std::abs(c(k, k) * c(j, j))) + 1e-9);
    }
  }
}

TEST(ShipWettedHull, HeeledEquilibriumGivesTheRightingArmCurve) {
  const auto ship = seastrip::testing::wigley_ship("IV", 31, 16, 25);
  const timedomain::ShipWettedHull hull(ship);
  const double mg = ship.mass().mass * 9.81;
  const double kg = ship.mass().centre_of_gravity.z() + 0.1875;
  const auto curve = geometry::righting_arm_curve(ship.hull(), ship.loading(), kg, ship.mass().centre_of_gravity.x(), {10.0, 25.0});
  for (const auto& point : curve) {
    strip::Vector6 eta = strip::Vector6::Zero();
    eta(3) = point.heel_deg * pi / 180.0;
    // Newton on heave and pitch for zero vertical force and pitch moment.
    for (int iteration = 0; iteration < 20; ++iteration) {
      const auto f = hull.forces(eta, {}, false).hydrostatic;
      Eigen::Matrix2d jacobian;
      for (int j = 0; j < 2; ++j) {
        strip::Vector6 shifted = eta;
        shifted(2 + 2 * j) += 1e-5;
        const auto g = hull.forces(shifted, {}, false).hydrostatic;
        jacobian(0, j) = (g(2) - f(2)) / 1e-5;
        jacobian(1, j) = (g(4) - f(4)) / 1e-5;
      }
      const Eigen::Vector2d step = jacobian.partialPivLu().solve(Eigen::Vector2d(f(2), f(4)));
      eta(2) -= step(0);
      eta(4) -= step(1);
      if (step.norm() < 1e-10) break;
    }
    const auto f = hull.forces(eta, {}, false).hydrostatic;
    ASSERT_LT(std::abs(f(2)), 1e-6 * mg);
    const double gz = -f(3) / mg;
    EXPECT_NEAR(gz, point.gz, 0.01 * std::abs(point.gz) + 1e-5) << point.heel_deg;
  }
}

}  // namespace

#include <random>

#include "seastrip/timedomain/ship_simulation.hpp"

namespace {

TEST(PeakStatistics, SteadyAsymmetricRecordGivesItsCrestAndTrough) {
  // x = cos(w t) + 0.2 cos(2 w t) + 0.5: about its mean 0.5 the crest is 1.2 (cos = 1) and the
  // trough 0.8 (d/dt = 0 where sin (1 + 0.8 cos) = 0: the minimum is at cos = -1, -1 + 0.2).
  std::vector<double> time, values;
  const double w = 1.3;
  for (int i = 0; i < 20000; ++i) {
    const double t = 0.01 * i;
    time.push_back(t);
    values.push_back(std::cos(w * t) + 0.2 * std::cos(2.0 * w * t) + 0.5);
  }
  const auto p = seastrip::timedomain::peak_statistics(time, values, 20.0);
  EXPECT_NEAR(p.mean, 0.5, 2e-3);
  EXPECT_NEAR(p.positive_mean, 1.2, 2e-3);
  EXPECT_NEAR(p.negative_mean, 0.8, 2e-3);
  EXPECT_NEAR(p.zero_crossing_period, 2.0 * seastrip::pi / w, 1e-2);
  EXPECT_NEAR(p.positive_significant, p.positive_mean, 1e-3);
}

TEST(PeakStatistics, NarrowBandGaussianRecordHasRayleighPeaks) {
  // Narrow-band Gaussian process of standard deviation sigma: peaks are Rayleigh, the mean of the
  // highest third is 2.0 sigma (H1/3 = 4 sigma) and the largest in N cycles ~ sigma sqrt(2 ln N).
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * seastrip::pi);
  const int components = 200;
  std::vector<double> omega, amplitude, phi;
  double variance = 0.0;
  for (int j = 0; j < components; ++j) {
    omega.push_back(0.95 + 0.1 * (j + 0.5) / components);
    amplitude.push_back(0.1);
    phi.push_back(phase(random));
    variance += 0.5 * 0.01;
  }
  std::vector<double> time, values;
  for (int i = 0; i < 400000; ++i) {
    const double t = 0.1 * i;
    double x = 0.0;
    for (int j = 0; j < components; ++j) x += amplitude[j] * std::cos(omega[j] * t + phi[j]);
    time.push_back(t);
    values.push_back(x);
  }
  const double sigma = std::sqrt(variance);
  const auto p = seastrip::timedomain::peak_statistics(time, values, 0.0, 3600.0);
  EXPECT_NEAR(p.positive_significant / sigma, 2.0, 0.1);
  EXPECT_NEAR(p.negative_significant / sigma, 2.0, 0.1);
  const double cycles = 3600.0 / p.zero_crossing_period;
  EXPECT_NEAR(p.positive_extreme / (sigma * std::sqrt(2.0 * std::log(cycles))), 1.0, 0.05);
  EXPECT_GT(p.cycles, 5000);
}

}  // namespace

#include "seastrip/waves/finite_depth.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace {

// 100 equal-area components of a JONSWAP head sea (Tp at lambda = L, steep: Hs = L/30) on the
// Wigley III heaving, pitching, rolling and surging: the Chebyshev depth profiles of
// prepare_waves give the exact per-vertex Froude-Krylov forces and the wetted-surface loads.
void expect_tabulated_equals_exact(double water_depth) {
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25, water_depth);
  waves::SeaSpectrum sea;
  sea.significant_height = 0.1;
  sea.peak_period = 2.0 * pi / std::sqrt(9.81 * 2.0 * pi / 3.0);
  sea.mean_direction_deg = 180.0;
  const double wp = 2.0 * pi / sea.peak_period;
  std::vector<timedomain::IncidentComponent> components;
  for (const auto& c : waves::equal_area_components(sea, 0.3 * wp, 4.0 * wp, 100, 11)) {
    components.push_back({c.amplitude, waves::wave_number(c.omega, water_depth, 9.81), -1.0, 0.0, c.phase});
  }
  const timedomain::ShipWettedHull exact(ship);
  timedomain::ShipWettedHull tabulated(ship);
  tabulated.prepare_waves(components);
  strip::Vector6 eta;
  eta << 0.01, 0.0, 0.012, 0.05, -0.02, 0.0;
  for (double t : {0.0, 0.7, 1.9}) {
    auto now = components;
    for (auto& c : now) c.phase_at_origin += waves::wave_frequency(c.wave_number, water_depth, 9.81) * t;
    std::vector<double> exact_stations, tabulated_stations;
    const auto a = exact.forces(eta, now, true, &exact_stations);
    const auto b = tabulated.forces(eta, now, true, &tabulated_stations);
    const double scale = a.froude_krylov.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_EQ(b.exact_stations, 0);
    EXPECT_GT(a.exact_stations, 15);  // the stations in the water (not the bare stem and stern)
    EXPECT_LT((a.froude_krylov - b.froude_krylov).cwiseAbs().maxCoeff(), 1e-7 * scale) << t;
    EXPECT_LT((a.hydrostatic - b.hydrostatic).cwiseAbs().maxCoeff(), 1e-9 * a.hydrostatic.cwiseAbs().maxCoeff()) << t;
    for (std::size_t i = 0; i < exact_stations.size(); ++i) {
      EXPECT_NEAR(exact_stations[i], tabulated_stations[i], 1e-7 * scale) << i;
    }
  }
}

TEST(ShipWettedHull, TabulatedLongCrestedPressureEqualsTheExactEvaluation) { expect_tabulated_equals_exact(waves::deep_water); }

// In water 1.5 draughts deep the tabulated profile is cosh k(z + h) / cosh k h, the exact
// evaluation its two exponentials (timedomain::append_incident_pressure).
TEST(ShipWettedHull, TabulatedPressureEqualsTheExactEvaluationInFiniteDepth) { expect_tabulated_equals_exact(1.5 * 0.1875); }

}  // namespace

namespace {

TEST(ShipWettedHull, KeptProfilesAndPhasorsGiveTheFreshResult) {
  // forces() keeps, per thread, the stations' depth profiles while the waves (time, amplitudes,
  // surge) stay bit for bit the same, and updates the surge phase factors by a Taylor series for
  // small surge changes; a caller may pass the phase factors e^{i phase}. Every such shortcut must
  // give what a freshly prepared hull computes from scratch: here after calls with other motions,
  // a small and a large surge change, and with the phasors passed in.
  const auto ship = seastrip::testing::wigley_ship("III", 21, 16, 25);
  waves::SeaSpectrum sea;
  sea.significant_height = 0.1;
  sea.peak_period = 2.0 * pi / std::sqrt(9.81 * 2.0 * pi / 3.0);
  const double wp = 2.0 * pi / sea.peak_period;
  std::vector<timedomain::IncidentComponent> components;
  for (const auto& c : waves::equal_area_components(sea, 0.3 * wp, 4.0 * wp, 100, 5)) {
    components.push_back({c.amplitude, c.omega * c.omega / 9.81, -1.0, 0.0, c.phase});
  }
  timedomain::ShipWettedHull kept(ship);
  kept.prepare_waves(components);
  strip::Vector6 first, second;
  first << 0.01, 0.0, 0.012, 0.05, -0.02, 0.0;
  second << 0.01, 0.0, -0.008, -0.03, 0.015, 0.0;  // other heave, roll, pitch; same surge
  (void)kept.forces(first, components, true);
  for (double surge : {0.01, 0.0101, 0.05}) {  // same, a Taylor update, an exact one
    second(0) = surge;
    auto with_phasors = components;
    for (auto& c : with_phasors) c.unit_phasor = std::polar(1.0, c.phase_at_origin);
    const auto a = kept.forces(second, surge == 0.05 ? with_phasors : components, true);
    timedomain::ShipWettedHull fresh(ship);
    fresh.prepare_waves(components);
    const auto b = fresh.forces(second, components, true);
    const double scale = b.froude_krylov.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((a.froude_krylov - b.froude_krylov).cwiseAbs().maxCoeff(), 1e-13 * scale) << surge;
    // (The surface levels differ by rounding only, ~1e-16 m, where the Taylor update was used.)
    EXPECT_LT((a.hydrostatic - b.hydrostatic).cwiseAbs().maxCoeff(), 1e-12 * b.hydrostatic.cwiseAbs().maxCoeff()) << surge;
    (void)kept.forces(first, components, true);  // and back, with the first motions' profiles kept
  }
}

}  // namespace
