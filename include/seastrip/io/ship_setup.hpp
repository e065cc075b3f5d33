#pragma once
/// \file
/// From a ship case (io/ship_case.hpp) to the objects the commands run: the ship model with the
/// case's mass properties (defaults in docs/user-guide.md), and for `simulate` the waves, the
/// sections' radiation memory, the options (time step T_e/100, ramp, Ikeda roll damping as
/// B1 + B2 |phi'|, course keeping at speed) and the load model. The command line and the
/// benchmarks of the main example share these, so both run the same case.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/memory/strip_memory.hpp"
#include "seastrip/strip/loads.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace seastrip::io {

struct PreparedShip {
  std::optional<strip::ShipModel> model;  ///< only when asked for (hydrostatics alone need none)
  geometry::Hydrostatics hydrostatics;
  double kg = 0.0;  ///< [m] above the keel, given or from GM
};

/// Checks the loading against the hull and builds the hydrostatics and (if `build_model`) the
/// strip-theory ship model with the case's mass, LCG and radii of gyration.
[[nodiscard]] PreparedShip prepare_ship(const ShipCase& input, bool build_model);

struct ShipSimulationSetup {
  std::vector<timedomain::ShipWave> waves;
  timedomain::ShipSimulationOptions options;
  std::unique_ptr<memory::StripMemory> memory;
  std::optional<strip::VerticalLoadModel> loads;
  double speed = 0.0;                ///< [m/s]
  double representative_period = 0.0;  ///< encounter period of the wave or of the spectral peak [s]
  double exposure = 0.0;             ///< [s] for the extreme-value estimates (0: regular wave)
  std::string wave_description;
};

/// The [simulation] table of `input` for `ship` (from prepare_ship of the same case); the memory
/// reports its progress per station. Throws InputError for waves without encounter frequency.
[[nodiscard]] ShipSimulationSetup prepare_ship_simulation(const ShipCase& input, const strip::ShipModel& ship,
                                                          const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace seastrip::io
