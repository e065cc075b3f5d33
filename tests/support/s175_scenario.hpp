#pragma once
// The S-175 container ship (examples/s175: ITTC offsets, draught 9.5 m, GM 1.0 m, k_xx 0.4 B,
// k_yy = k_zz 0.24 Lpp) as a ship scenario, for the tests that need the bundled hull.
#include <string>

#include "seastrip/io/hull_files.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::testing {

inline scenario::ShipScenario s175_scenario(const std::string& source) {
  scenario::ShipScenario s;
  s.source = source;
  s.hull.offsets = io::read_seaway_hull(std::string(SEASTRIP_SOURCE_DIR) + "/examples/s175/s175.seaway");
  s.loading.draft = 9.5;
  s.loading.gm = 1.0;
  s.loading.roll_gyradius = 9.652;
  s.loading.pitch_gyradius = 42.0;
  s.loading.yaw_gyradius = 42.0;
  return s;
}

}  // namespace seastrip::testing
