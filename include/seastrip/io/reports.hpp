#pragma once
/// \file
/// The text reports the commands print on the terminal: fixed-width tables of a result, for a
/// person to read (the files of io/*_output.hpp are for programs). Warnings are not part of the
/// reports: every result carries its own `warnings`, which the caller prints to stderr.

#include <string>
#include <vector>

#include "seastrip/scenario/section.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::io {

/// `seastrip hydro2d`: the section, panels, irregular frequencies, A(inf) and a table of the
/// diagonal coefficients and exciting forces.
[[nodiscard]] std::string hydro2d_report(const scenario::SectionHydrodynamicsResult& run);
/// `seastrip motions2d`: section, body, natural frequencies and the RAO table per amplitude.
[[nodiscard]] std::string motions2d_report(const scenario::SectionMotionsResult& run);
/// `seastrip simulate2d`: models, memory quality, notes and the steady or significant amplitudes.
[[nodiscard]] std::string simulate2d_report(const scenario::SectionSimulationResult& run);

/// The ship of a case: hull, loading, hydrostatics, and the mass and strip model when built.
[[nodiscard]] std::string ship_report(const scenario::ShipScenario& scenario, const scenario::PreparedShip& ship);
/// The GZ table of `seastrip hydrostatics`.
[[nodiscard]] std::string righting_arm_report(const std::vector<geometry::RightingArm>& curve);
/// The RAO tables of `seastrip rao` per speed and heading, with the roll damping at the roll peak.
[[nodiscard]] std::string rao_report(const scenario::ShipScenario& scenario, const scenario::ShipRaoResult& run);
/// The statistics tables of `seastrip sea`.
[[nodiscard]] std::string sea_report(const scenario::SeaStatisticsResult& result);
/// The set-up line of `seastrip simulate` (speed, waves, models, time step, memory and its
/// Kramers-Kronig quality).
[[nodiscard]] std::string simulation_setup_report(const scenario::PreparedShipSimulation& prepared);
/// The statistics table of `seastrip simulate`.
[[nodiscard]] std::string simulation_report(const scenario::ShipSimulationResult& run);

}  // namespace seastrip::io
