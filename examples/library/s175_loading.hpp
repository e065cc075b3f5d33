#pragma once
// The S-175 container ship of examples/s175 (Lpp 175 m, B 25.4 m, T 9.5 m) in the typical ITTC
// seakeeping loading, shared by the ship examples. EXAMPLES_DIR is the examples/ folder.
#include <seastrip/io/hull_files.hpp>
#include <seastrip/scenario/ship.hpp>

#include <filesystem>

inline seastrip::scenario::ShipScenario s175(const std::filesystem::path& examples) {
  seastrip::scenario::ShipScenario s;
  s.hull.offsets = seastrip::io::read_seaway_hull(examples / "s175/s175.seaway");
  s.loading.draft = 9.5;             // [m] at midship, even keel
  s.loading.gm = 1.0;                // [m] transverse metacentric height (KG follows from KM)
  s.loading.roll_gyradius = 9.652;   // 0.38 B [m]
  s.loading.pitch_gyradius = 42.0;   // 0.24 Lpp [m]
  s.loading.yaw_gyradius = 42.0;
  s.roll_damping.model = seastrip::strip::ShipRollDampingModel::Kind::ikeda;
  return s;
}
