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
/// Runs a prepared database simulation into the ship's time series (the ramped wave at O).
timedomain::ShipTimeSeries database_time_series(const PreparedShipSimulation& prepared,
                                                const std::function<void(double, double)>& progress,
                                                std::vector<std::string>& warnings);

}  // namespace seastrip::scenario::detail
