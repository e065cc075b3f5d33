// A frequency-domain sweep through the whole pipeline (plan, shared hydrodynamics, units,
// long-term assembly) on Journee's Wigley III:
// - held fast by stiff springs, the relative motion at the bow is the incident wave, Gaussian
//   with sigma^2 = m0 of the spectrum: its long-term levels against the closed form of the
//   Rayleigh mixture (the band-limited Pierson-Moskowitz moments by incomplete gamma functions).
// - free, at Fn 0 and 0.2 in head and bow-quartering seas, the mean added resistance of each cell
//   is quadratic in Hs (cells of one period), positive, and its expectation per heading and speed
//   is the cells' probability-weighted mean.
// - a sweep run again with a hydrodynamics store solves no section and gives the same cases.
// (tests/validation/sweep_frequency_grid_test.cpp checks the free ship's statistics on the
// sweep's grid against a fine one.)
#include <gtest/gtest.h>

#include <boost/math/special_functions/gamma.hpp>
#include <cmath>

#include "../../support/memory_hydrodynamics_store.hpp"
#include "../../support/sweep_support.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::scenario;

// Pierson-Moskowitz S = A w^-5 exp(-B w^-4): m_n over [w1, w2] = (A/4) B^((n-4)/4) Gamma(s)
// [P(s, B w1^-4) - P(s, B w2^-4)], s = 1 - n/4, P the regularised lower incomplete gamma.
double pm_moment(double hs, double tp, int n, double w1, double w2) {
  const double wp = 2.0 * pi / tp, a = 5.0 / 16.0 * hs * hs * std::pow(wp, 4), b = 1.25 * std::pow(wp, 4);
  const double s = 1.0 - n / 4.0;
  return a / 4.0 * std::pow(b, (n - 4) / 4.0) * std::tgamma(s) *
         (boost::math::gamma_p(s, b * std::pow(w1, -4)) - boost::math::gamma_p(s, b * std::pow(w2, -4)));
}

SweepSpec scatter_spec() {
  SweepSpec spec;
  spec.spectrum = waves::SeaSpectrum::Kind::pierson_moskowitz;
  spec.scatter.source = "three by two cells";
  spec.scatter.period = ScatterPeriod::peak;
  spec.scatter.hs = {0.02, 0.05, 0.1};
  spec.scatter.periods = {1.0, 1.6};
  spec.scatter.probability = {0.3, 0.25, 0.1, 0.2, 0.05, 0.1};
  spec.headings_deg = {180.0};
  spec.speeds = {0.0};
  spec.long_term = {"bow_relative_motion"};
  spec.exceedance_probabilities = {1e-3, 1e-8};
  return spec;
}

TEST(SweepPipeline, LongTermLevelsOfTheWaveAtAHeldShipAreTheClosedFormRayleighMixture) {
  auto s = seastrip::testing::wigley3_with_bow_point("sweep pipeline test");
  s.external.stiffness = strip::Matrix6::Identity() * 1e9;  // [N/m, N m/rad]: ~1e6 times the hydrostatic heave stiffness
  const auto spec = scatter_spec();
  seastrip::testing::MemorySweepStore store;
  SweepExecution one_thread;
  one_thread.threads = 1;
  const auto result = run_sweep(s, spec, store, one_thread);
  const auto& grid = result.plan.wave_frequencies;
  ASSERT_GE(grid.size(), 100u);
  // Closed form per cell: sigma^2 = m0, nu = sqrt(m2 / m0) / 2 pi (zero speed: omega_e = omega).
  std::vector<double> weight, sigma;
  for (const auto& c : result.cases) {
    const double m0 = pm_moment(c.hs, c.peak_period, 0, grid.front(), grid.back());
    const double m2 = pm_moment(c.hs, c.peak_period, 2, grid.front(), grid.back());
    const auto& r = *std::find_if(c.responses.begin(), c.responses.end(), [](const auto& x) { return x.quantity == "bow_relative_motion"; });
    EXPECT_NEAR(r.sigma / std::sqrt(m0), 1.0, 2e-3) << "Hs " << c.hs << " Tp " << c.peak_period;
    EXPECT_NEAR(r.upcrossing_rate / (std::sqrt(m2 / m0) / (2.0 * pi)), 1.0, 2e-3) << "Hs " << c.hs << " Tp " << c.peak_period;
    weight.push_back(c.probability * std::sqrt(m2 / m0) / (2.0 * pi));
    sigma.push_back(std::sqrt(m0));
  }
  const auto mixture = [&](double x) {
    double q = 0.0, total = 0.0;
    for (std::size_t i = 0; i < weight.size(); ++i) q += weight[i] * std::exp(-x * x / (2.0 * sigma[i] * sigma[i])), total += weight[i];
    return q / total;
  };
  int checked = 0;
  for (const auto& level : result.long_term) {
    if (level.quantity != "bow_relative_motion" || level.return_period_years > 0.0) continue;
    double lo = 0.0, hi = 10.0;
    for (int i = 0; i < 200; ++i) (mixture(0.5 * (lo + hi)) > level.probability ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_NEAR(level.level / (0.5 * (lo + hi)), 1.0, 0.01) << "probability " << level.probability;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(SweepPipeline, MeanAddedResistanceIsQuadraticInHsAndItsExpectationIsTheCellWeightedMean) {
  const auto s = seastrip::testing::wigley3_with_bow_point("sweep pipeline test");
  auto spec = scatter_spec();
  spec.headings_deg = {180.0, 150.0};
  spec.speeds = {0.0, 0.2 * std::sqrt(9.81 * 3.0)};
  seastrip::testing::MemorySweepStore store;
  SweepExecution one_thread;
  one_thread.threads = 1;
  const auto result = run_sweep(s, spec, store, one_thread);
  ASSERT_EQ(result.cases.size(), 24u);
  for (const auto& c : result.cases) {
    ASSERT_TRUE(c.mean_loads.has_value());
    EXPECT_GT(c.mean_loads->added_resistance, 0.0) << c.hs << " " << c.peak_period;
    // The same period and heading and speed at the smallest Hs (cases are ordered by key).
    const auto& reference = *std::find_if(result.cases.begin(), result.cases.end(), [&](const auto& r) {
      return r.key.speed == c.key.speed && r.key.heading == c.key.heading && r.key.period == c.key.period && r.key.hs == 0;
    });
    const double ratio = std::pow(c.hs / reference.hs, 2);
    EXPECT_NEAR(c.mean_loads->added_resistance / reference.mean_loads->added_resistance, ratio, 1e-9 * ratio);
  }
  ASSERT_EQ(result.expected_mean_loads.size(), 4u);
  for (const auto& e : result.expected_mean_loads) {
    double weighted = 0.0, total = 0.0;
    for (std::size_t h = 0; h < spec.scatter.hs.size(); ++h) {
      for (std::size_t t = 0; t < spec.scatter.periods.size(); ++t) {
        const auto& c = *std::find_if(result.cases.begin(), result.cases.end(), [&](const auto& r) {
          return r.speed == e.speed && r.heading_deg == e.heading_deg && r.key.hs == h && r.key.period == t;
        });
        weighted += spec.scatter.at(h, t) * c.mean_loads->added_resistance;
        total += spec.scatter.at(h, t);
      }
    }
    EXPECT_NEAR(e.expected.added_resistance, weighted / total, 1e-12 * weighted / total);
    EXPECT_NEAR(e.probability, 1.0, 1e-12);  // no cell left out
  }
}

TEST(SweepPipeline, ASweepRunAgainWithAHydrodynamicsStoreSolvesNoSectionAndGivesTheSameCases) {
  const auto s = seastrip::testing::wigley3_with_bow_point("sweep pipeline test");
  auto spec = scatter_spec();
  spec.speeds = {0.0, 0.2 * std::sqrt(9.81 * 3.0)};
  auto store = std::make_shared<seastrip::testing::MemoryHydrodynamicsStore>();
  SweepExecution execution;
  execution.threads = 2;
  execution.hydrodynamics_store = store;
  seastrip::testing::MemorySweepStore first_units, second_units;  // a new sweep: no unit to reuse
  const auto first = run_sweep(s, spec, first_units, execution);
  EXPECT_EQ(store->saves, 2);  // one per speed
  EXPECT_EQ(store->loads, 0);
  const auto second = run_sweep(s, spec, second_units, execution);
  EXPECT_EQ(store->saves, 2);
  EXPECT_EQ(store->loads, 2);
  ASSERT_EQ(first.cases.size(), second.cases.size());
  for (std::size_t c = 0; c < first.cases.size(); ++c) {
    ASSERT_EQ(first.cases[c].responses.size(), second.cases[c].responses.size());
    for (std::size_t r = 0; r < first.cases[c].responses.size(); ++r) {
      EXPECT_EQ(first.cases[c].responses[r].sigma, second.cases[c].responses[r].sigma) << c << " " << first.cases[c].responses[r].quantity;
    }
  }
}

}  // namespace
