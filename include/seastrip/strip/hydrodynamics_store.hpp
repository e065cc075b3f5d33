#pragma once
/// \file
/// A place that keeps a ship's strip hydrodynamics between runs (`seastrip rao --cache DIR`,
/// `seastrip sea --cache DIR`): what compute_hydrodynamics returns for a set of conditions (the
/// sections' coefficients and forces at every condition, the global A, B and exciting forces),
/// which depends on the hull, its loading, the strip options and the conditions, but not on the
/// radii of gyration, the roll damping, the external terms or the sea states' heights. The key is
/// the bytes of everything it depends on (hydrodynamics_key); a store keeps the results under it.
/// The store that writes files is io::DirectoryStripHydrodynamicsStore.

#include <optional>
#include <string>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

class HydrodynamicsStore {
 public:
  virtual ~HydrodynamicsStore() = default;
  /// The results saved under `key`, or nothing when there are none (or none this build can trust).
  [[nodiscard]] virtual std::optional<std::vector<ConditionResult>> load(const std::string& key) = 0;
  /// Keeps `results` under `key`; a store that cannot write says so in its own report, it never
  /// throws (the cache is an optimisation).
  virtual void save(const std::string& key, const std::vector<ConditionResult>& results) = 0;
};

/// The bytes of everything compute_hydrodynamics(ship, conditions, outputs) depends on: the strip
/// options, the ship's length and mass (the surge added mass is a fraction of it), every immersed
/// station (position, weight, contour, the section solver's options and panels, and the side
/// offset of the elevation points), the outputs asked for and the conditions. Equal keys give
/// equal results with the same build.
[[nodiscard]] std::string hydrodynamics_key(const ShipModel& ship, const std::vector<WaveCondition>& conditions,
                                            const SectionOutputs& outputs = {});

}  // namespace seastrip::strip
