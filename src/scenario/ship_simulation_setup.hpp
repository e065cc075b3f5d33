#pragma once
// Private to the scenario module: what the strip-theory and the database simulations of a ship
// share (scenario/ship_simulation.cpp, scenario/ship_database_simulation.cpp).
#include <functional>
#include <string>
#include <vector>

#include "seastrip/scenario/ship.hpp"

namespace seastrip::scenario::detail {

/// U [m/s] of [simulation] (its froude_number or speed, else the first of [conditions]).
double simulation_speed(const ShipScenario& s);
/// The waves of [simulation] into `out` (and its wave_description, exposure); returns the
/// representative encounter frequency |omega_e| of the wave or spectral peak [rad/s].
double set_waves(const ShipScenario& s, PreparedShipSimulation& out);
/// Integrator, force model, time step (default period / 100), duration, ramp (3 periods regular,
/// 5 irregular), initial roll.
void set_time_options(const ShipScenario& s, double period, timedomain::ShipSimulationOptions& options);
/// The highest |encounter frequency| [rad/s] whose wavelength spans limits::panels_per_wavelength
/// of the longest panel of every station (the 2D commands' rule): above it the section solutions
/// go to noise and then NaN.
double highest_resolved_frequency(const strip::ShipModel& ship);
/// Throws an InputError naming `key` = `value` when |encounter_frequency| > `limit` [rad/s].
void refuse_unresolved(const ShipScenario& scenario, const std::string& key, double value, double encounter_frequency, double limit);
/// The highest encounter frequency of a sea's spectral peak at `speed` [m/s] (head seas):
/// omega_p + k(omega_p) U, with the case's water depth in k.
double peak_encounter_frequency(const ShipScenario& scenario, double peak_period, double speed);
/// Runs a prepared database simulation into the ship's time series (the ramped wave at O).
timedomain::ShipTimeSeries database_time_series(const PreparedShipSimulation& prepared,
                                                const std::function<void(double, double)>& progress,
                                                std::vector<std::string>& warnings);

}  // namespace seastrip::scenario::detail
