#include "seastrip/strip/hydrodynamics_store.hpp"


namespace seastrip::strip {

std::string hydrodynamics_key(const ShipModel& ship, const std::vector<WaveCondition>& conditions, const SectionOutputs& outputs) {
  // A text tag first, so that a future layout of the key can never equal this one.
  std::string key{"seastrip strip hydrodynamics 1"};
  const auto add = [&](double v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const auto& o = ship.options();
  for (double v : {static_cast<double>(o.panels), o.remove_irregular_frequencies ? 1.0 : 0.0, o.transom_terms ? 1.0 : 0.0,
                   static_cast<double>(o.excitation), o.include_surge ? 1.0 : 0.0, o.surge_added_mass_fraction,
                   static_cast<double>(o.frequency_grid_count), o.min_encounter_fraction, o.water_density, o.gravity, o.water_depth,
                   ship.length(), ship.mass().mass, outputs.side_elevations ? 1.0 : 0.0, outputs.hull_pressures ? 1.0 : 0.0,
                   static_cast<double>(ship.stations().size()), static_cast<double>(conditions.size())}) {
    add(v);
  }
  for (const auto& station : ship.stations()) {
    for (double v : {station.x, station.weight, station.waterline_z, station.froude_krylov_area_scale,
                     outputs.side_elevations ? station_side_offset(ship, station.hull_index) : 0.0,
                     static_cast<double>(station.full_contour.size())}) {
      add(v);
    }
    for (const auto& p : station.full_contour) {
      add(p.y);
      add(p.z);
    }
    station.solver->append_identity(key);
  }
  for (const auto& c : conditions) {
    for (double v : {c.speed, c.heading_deg, c.omega}) add(v);
  }
  return key;
}

}  // namespace seastrip::strip
