// The strip hydrodynamics' cache key (strip/hydrodynamics_store.hpp) and compute_hydrodynamics'
// use of a store: every input the results depend on changes the key, what they do not depend on
// leaves it; a store's results are returned as they are, and results that are not one per
// condition, of those conditions, are solved again.
#include "seastrip/strip/hydrodynamics_store.hpp"

#include <gtest/gtest.h>

#include "../../support/memory_hydrodynamics_store.hpp"
#include "../../support/wigley.hpp"

namespace {

using namespace seastrip;

const std::vector<strip::WaveCondition> conditions{{1.6, 180.0, 4.0}, {1.6, 180.0, 6.0}, {0.0, 90.0, 5.0}};

strip::ShipModel with_mass(const strip::ShipModel& ship, const strip::MassProperties& mass) {
  return {ship.hull(), ship.loading(), mass, ship.options()};
}

TEST(StripHydrodynamicsKey, ChangesWithEveryInputItDependsOnAndNoOther) {
  const auto ship = seastrip::testing::wigley_ship("III", 7, 12);
  const auto key = strip::hydrodynamics_key(ship, conditions);
  EXPECT_EQ(key, strip::hydrodynamics_key(seastrip::testing::wigley_ship("III", 7, 12), conditions));  // the same inputs
  // Changes the results: panels, hull, stations, water depth, draught, conditions, outputs, mass
  // (the surge added mass), the excitation method.
  EXPECT_NE(key, strip::hydrodynamics_key(seastrip::testing::wigley_ship("III", 7, 14), conditions));
  EXPECT_NE(key, strip::hydrodynamics_key(seastrip::testing::wigley_ship("I", 7, 12), conditions));
  EXPECT_NE(key, strip::hydrodynamics_key(seastrip::testing::wigley_ship("III", 9, 12), conditions));
  EXPECT_NE(key, strip::hydrodynamics_key(seastrip::testing::wigley_ship("III", 7, 12, 41, 0.5), conditions));
  {
    const geometry::LoadingCondition deeper{0.19, 0.0};
    const strip::ShipModel other(ship.hull(), deeper, ship.mass(), ship.options());
    EXPECT_NE(key, strip::hydrodynamics_key(other, conditions));
  }
  auto changed = conditions;
  changed[1].omega = std::nextafter(changed[1].omega, 7.0);
  EXPECT_NE(key, strip::hydrodynamics_key(ship, changed));
  changed = conditions;
  changed.pop_back();
  EXPECT_NE(key, strip::hydrodynamics_key(ship, changed));
  EXPECT_NE(key, strip::hydrodynamics_key(ship, conditions, {.side_elevations = true}));
  EXPECT_NE(key, strip::hydrodynamics_key(ship, conditions, {.hull_pressures = true}));
  auto heavier = ship.mass();
  heavier.mass *= 1.01;
  EXPECT_NE(key, strip::hydrodynamics_key(with_mass(ship, heavier), conditions));
  auto options = ship.options();
  options.excitation = strip::StripOptions::Excitation::direct;
  EXPECT_NE(key, strip::hydrodynamics_key(strip::ShipModel(ship.hull(), ship.loading(), ship.mass(), options), conditions));
  // Leaves them: the radii of gyration and G (the equations of motion's, not the sections').
  auto turned = ship.mass();
  turned.roll_gyradius *= 1.1;
  turned.pitch_gyradius *= 0.9;
  turned.centre_of_gravity.z() += 0.01;
  EXPECT_EQ(key, strip::hydrodynamics_key(with_mass(ship, turned), conditions));
}

TEST(StripHydrodynamicsStore, AStoresResultsAreReturnedAndForeignOnesSolvedAgain) {
  const auto ship = seastrip::testing::wigley_ship("III", 7, 12);
  seastrip::testing::MemoryHydrodynamicsStore store;
  std::size_t progress_calls = 0;
  const auto count = [&](std::size_t, std::size_t) { ++progress_calls; };
  const auto solved = strip::compute_hydrodynamics(ship, conditions, count, {}, &store);
  EXPECT_EQ(store.saves, 1);
  EXPECT_GT(progress_calls, 0u);
  // The store's results come back as they are, and nothing is solved (no progress).
  auto& kept = store.kept.begin()->second;
  kept[0].added_mass(2, 2) = 1234.5;
  progress_calls = 0;
  const auto read = strip::compute_hydrodynamics(ship, conditions, count, {}, &store);
  EXPECT_EQ(read[0].added_mass(2, 2), 1234.5);
  EXPECT_EQ(progress_calls, 0u);
  EXPECT_EQ(store.saves, 1);
  // Results of other conditions, or too few, are not used: solved again and saved.
  kept[1].condition.omega = 6.5;
  const auto again = strip::compute_hydrodynamics(ship, conditions, count, {}, &store);
  EXPECT_EQ(again[0].added_mass(2, 2), solved[0].added_mass(2, 2));
  EXPECT_GT(progress_calls, 0u);
  EXPECT_EQ(store.saves, 2);
  store.kept.begin()->second.pop_back();
  (void)strip::compute_hydrodynamics(ship, conditions, {}, {}, &store);
  EXPECT_EQ(store.saves, 3);
}

}  // namespace
