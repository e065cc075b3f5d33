#pragma once
// Journee's (1992) Wigley models as strip-theory ships for tests: model scale (L 3 m, d 0.1875 m),
// fresh water, KG 0.12 m, k_yy = 0.25 L as in the experiments
// (tests/data/journee1992-wigley/wigley_particulars.csv).
#include <string>

#include "seastrip/strip/ship.hpp"

namespace seastrip::testing {

/// `panels` = 0 keeps the default panel count per half-section; `water_depth` [m], deep by default.
inline strip::ShipModel wigley_ship(const std::string& model, int stations, int panels = 0, int points = 41,
                                    double water_depth = waves::deep_water) {
  const auto hull = geometry::Hull::wigley_model(model, stations, points);
  const geometry::LoadingCondition loading{0.1875, 0.0};
  auto mass = strip::ShipModel::default_mass_properties(hull, loading, 0.12, 1000.0);
  mass.pitch_gyradius = 0.75;
  strip::StripOptions options;
  options.water_density = 1000.0;
  options.gravity = 9.81;
  if (panels > 0) options.panels = panels;
  options.water_depth = water_depth;
  return strip::ShipModel(hull, loading, mass, options);
}

}  // namespace seastrip::testing
