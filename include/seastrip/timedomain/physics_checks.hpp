#pragma once
/// \file
/// The time domain's physics checks, kept apart from the simulators (as Capytaine's problem
/// checks): each looks at the inputs or at what a run saw and adds a Warning with the time and a
/// hint to a Diagnostics. Input errors (a bad option, an incompatible pair of options) are not
/// here: they are thrown as InputError by the options' and models' validate()/check().

#include <vector>

#include "seastrip/timedomain/diagnostics.hpp"

namespace seastrip::timedomain {

/// Wave components outside the frequency grid the hydrodynamics were computed on (more than
/// 5 % beyond either end): their forces are taken from the nearest end. One warning per
/// component.
void check_components_in_grid(const std::vector<double>& component_omegas, double grid_low, double grid_high,
                              Diagnostics& diagnostics);

/// The exact wetted section's free surface reached its deck (green water, not modelled).
void report_deck_immersion(double first_time, long evaluations, bool ship, Diagnostics& diagnostics);

/// The radiation memory's kernels rebuild the damping b(omega) they came from only to
/// `worst_damping_error` (the Kramers-Kronig report, relative to the largest b; the frequency
/// domain's b is what the time domain then misses): warned above 2 %.
void check_memory_kramers_kronig(double worst_damping_error, Diagnostics& diagnostics);

/// The tabulated Froude-Krylov depth profiles of a ship did not cover a station's wetted points,
/// so the station was evaluated exactly (correct, only slower).
void report_exact_station_fallbacks(double first_time, long station_evaluations, Diagnostics& diagnostics);

}  // namespace seastrip::timedomain
