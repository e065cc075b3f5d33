#pragma once
/// \file
/// Labelled arrays of a result (dimensions with coordinates, variables over them, attributes):
/// one description of each result's layout, with two sinks, the netCDF files of the commands
/// (`write_netcdf`) and the xarray Datasets of the Python module. The layout follows Capytaine's
/// (docs/conventions.md, "netCDF and xarray"): `omega`, `wave_direction` [rad],
/// `radiating_dof` / `influenced_dof` named Surge..Yaw (or Sway, Heave, Roll for a section),
/// `added_mass[.., radiating_dof, influenced_dof]`, `radiation_damping`, `excitation_force`,
/// `Froude_Krylov_force`, `diffraction_force`, scalar `rho`, `g`, `water_depth`; complex values
/// in Capytaine's time convention exp(-i omega t) (the complex conjugates of seastrip's
/// exp(+i omega t) values), written to netCDF with a leading dimension `complex` = [re, im].

#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "seastrip/scenario/section.hpp"
#include "seastrip/scenario/ship.hpp"

namespace seastrip::io {

/// A text, a number or a list of numbers.
using AttributeValue = std::variant<std::string, double, std::vector<double>>;
using Attributes = std::vector<std::pair<std::string, AttributeValue>>;

/// A dimension and its coordinate: numeric `values`, or text `labels` (the dof names).
struct Coordinate {
  std::string name;
  std::vector<double> values;
  std::vector<std::string> labels;
  Attributes attributes;  ///< units, long_name
  [[nodiscard]] std::size_t size() const { return labels.empty() ? values.size() : labels.size(); }
};

/// A variable over named dimensions, row-major (the last dimension varies fastest); complex when
/// `imaginary` is not empty. With no dimensions it is a scalar (rho, g, water_depth).
struct Variable {
  std::string name;
  std::vector<std::string> dimensions;
  std::vector<double> real;
  std::vector<double> imaginary;
  Attributes attributes;
  /// A scalar variable that describes the others (rho, g, water_depth): a coordinate in xarray.
  bool scalar_coordinate = false;
  [[nodiscard]] bool is_complex() const { return !imaginary.empty(); }
};

struct Dataset {
  std::vector<Coordinate> coordinates;
  std::vector<Variable> variables;
  Attributes attributes;  ///< global: title, provenance, conventions

  /// The variable named `name`; throws std::out_of_range.
  [[nodiscard]] const Variable& variable(const std::string& name) const;
  /// Checks the layout (every dimension a coordinate, every size matching); throws std::logic_error.
  void check() const;
};

/// Writes the dataset as netCDF-4 atomically: coordinates as dimension variables (labels as
/// strings), complex variables with a leading `complex` dimension, scalar coordinates listed in
/// each variable's `coordinates` attribute (CF), global attributes with the provenance.
void write_netcdf(const std::filesystem::path& path, const Dataset& dataset);

/// `seastrip hydro2d`: dims omega, radiating_dof, influenced_dof, wave_direction (and
/// elevation_point with free-surface points).
[[nodiscard]] Dataset hydrodynamics_dataset(const scenario::SectionHydrodynamicsResult& run);
/// `seastrip motions2d`: dims wave_amplitude, omega, radiating_dof; RAO of G and the roll damping.
[[nodiscard]] Dataset section_motions_dataset(const scenario::SectionMotionsResult& run);
/// `seastrip simulate2d`: dim time; wave, motions of G, velocities; the summary as attributes.
[[nodiscard]] Dataset section_simulation_dataset(const scenario::SectionSimulationResult& run);
/// `seastrip rao`: dims forward_speed, wave_direction, omega, radiating_dof, influenced_dof (and
/// point, load_cut, pressure_point); A, B, forces, RAO, encounter frequency, hydrostatics and
/// inertia; the pressure transfer functions of [[pressure_points]] (pressure and its parts
/// pressure_incident, _diffraction, _radiation, _hydrostatic [Pa/m]) with the points' x, y, z.
[[nodiscard]] Dataset rao_dataset(const scenario::ShipRaoResult& run);
/// `seastrip rao --hull-pressures FILE.nc`: dims forward_speed, wave_direction, omega, panel; the
/// pressure on every hull panel of every station (pressure and its parts, as rao_dataset's) with
/// the panels' station x, midpoint y, z, normal into the fluid and girth length, from which
/// -sum p n length weight gives the sectional forces (strip/hull_pressure.hpp). Needs a run with
/// scenario::RaoOptions::hull_panel_pressures (throws std::logic_error otherwise).
[[nodiscard]] Dataset hull_pressure_dataset(const scenario::ShipRaoResult& run);
/// `seastrip sea`: dims sea_state, response; significant amplitudes, periods, extremes, moments.
[[nodiscard]] Dataset sea_statistics_dataset(const scenario::SeaStatisticsResult& result);
/// `seastrip hydrostatics`: dim heel; GZ, sinkage, trim; the hydrostatic table as attributes.
[[nodiscard]] Dataset hydrostatics_dataset(const scenario::ShipHydrostaticsResult& result);
/// `seastrip simulate`: dim time; wave, six motions of O, loads; still-water loads and summary
/// as attributes.
[[nodiscard]] Dataset ship_simulation_dataset(const scenario::ShipSimulationResult& run);

}  // namespace seastrip::io
