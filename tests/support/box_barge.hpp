#pragma once
// A wall-sided box barge for the strip tests: L 20 m, B 4 m, depth 2 m, at T 1 m, 21 stations
// with flat ends (a transverse bow and transom), KG 1 m, sea water.
#include "seastrip/strip/ship.hpp"

namespace seastrip::testing {

/// `panels` = 0 keeps the default panel count per half-section.
inline strip::ShipModel box_barge(int panels = 0) {
  geometry::HullInput input;
  input.source = "box barge";
  input.length_between_perpendiculars = 20.0;
  for (int i = 0; i <= 20; ++i) input.stations.push_back({double(i), {{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}}, 0, ""});
  const geometry::Hull hull(input);
  const geometry::LoadingCondition loading{1.0, 0.0};
  strip::StripOptions options;
  if (panels > 0) options.panels = panels;
  return strip::ShipModel(hull, loading, strip::ShipModel::default_mass_properties(hull, loading, 1.0), options);
}

}  // namespace seastrip::testing
