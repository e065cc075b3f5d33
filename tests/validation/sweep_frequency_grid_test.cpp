// Convergence of a frequency-domain sweep's discretisation: the sweep evaluates every sea state
// of a scatter diagram on one geometric wave-frequency grid, with the sections solved once per
// speed on at most numerics.frequency_grid encounter frequencies (interpolated between them).
// Its short-term statistics must equal those of a reference with a grid twice as fine over the
// same range and every section solved at its own encounter frequency (no interpolation): the
// free Wigley III (Journee 1992) with Ikeda roll damping at speed, head and beam seas, JONSWAP.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "../support/sweep_support.hpp"

namespace {

using namespace seastrip;
using namespace seastrip::scenario;

TEST(SweepFrequencyGrid, GivesTheStatisticsOfAFineGridWithExactSectionsWithin05Percent) {
  auto s = seastrip::testing::wigley3_with_bow_point("sweep frequency grid test");
  SweepSpec spec;
  spec.spectrum = waves::SeaSpectrum::Kind::jonswap;
  spec.scatter.source = "two by two cells";
  spec.scatter.period = ScatterPeriod::peak;
  spec.scatter.hs = {0.02, 0.08};
  spec.scatter.periods = {1.0, 1.6};  // Wigley III, L = 3 m: lambda / L from 0.5 to 1.3 at the peak
  spec.scatter.probability = {0.3, 0.3, 0.2, 0.2};
  spec.headings_deg = {180.0, 90.0};
  spec.speeds = {0.5};  // Fn 0.09
  seastrip::testing::MemorySweepStore store;
  SweepExecution one_thread;
  one_thread.threads = 1;
  const auto result = run_sweep(s, spec, store, one_thread);
  const auto& grid = result.plan.wave_frequencies;

  ShipScenario fine = s;
  fine.numerics.frequency_grid = 1000000;  // every encounter frequency solved exactly
  for (const auto& c : result.cases) {
    ShipSeaState sea;
    sea.name = fmt::format("case {}", fine.sea_states.size());
    sea.spectrum = spec.spectrum;
    sea.hs = c.hs, sea.tp = c.peak_period, sea.heading_deg = c.heading_deg, sea.speed = c.speed;
    fine.sea_states.push_back(sea);
  }
  std::vector<double> omegas;  // geometric, steps of 1 % (the sweep's: at most 2 %)
  const auto steps = static_cast<int>(std::ceil(std::log(grid.back() / grid.front()) / std::log(1.01)));
  for (int i = 0; i <= steps; ++i) omegas.push_back(grid.front() * std::pow(grid.back() / grid.front(), static_cast<double>(i) / steps));
  const auto ship = prepare_ship(fine, true);
  const auto reference = strip::evaluate_sea_states(*ship.model, fine.strip_sea_states(), omegas, fine.roll_damping_model(), {}, fine.points);

  double worst = 0.0;
  for (std::size_t i = 0; i < result.cases.size(); ++i) {
    const auto& c = result.cases[i];
    for (const auto& r : reference[i].responses) {
      if (r.quantity == "surge" || r.quantity == "sway" || r.quantity == "yaw") continue;  // zero or second order here
      if (r.quantity == "roll" && c.heading_deg == 180.0) continue;
      const auto got = std::find_if(c.responses.begin(), c.responses.end(), [&](const auto& x) { return x.quantity == r.quantity; });
      ASSERT_NE(got, c.responses.end()) << r.quantity;
      const double error = std::abs(got->sigma / std::sqrt(r.m0) - 1.0);
      worst = std::max(worst, error);
      EXPECT_LT(error, 5e-3) << r.quantity << " Hs " << c.hs << " Tp " << c.peak_period << " heading " << c.heading_deg;
    }
  }
  RecordProperty("worst_relative_sigma_error", fmt::format("{:.2e}", worst));
  std::printf("worst relative error of sigma on the sweep's grid: %.2e\n", worst);
}

}  // namespace
