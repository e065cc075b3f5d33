#pragma once
/// \file
/// Hydrodynamic databases from files: WAMIT's numeric output (io/wamit.hpp) and netCDF datasets
/// in Capytaine's layout, Capytaine's own or seastrip's `rao` output at zero speed
/// (docs/conventions.md, "netCDF and xarray").
///
/// netCDF: `omega` [rad/s] (the frequency dimension may be another, e.g. `period`, with omega a
/// coordinate over it; omega = 0 and omega = inf entries are the zero- and infinite-frequency
/// limits), `wave_direction` [rad], `radiating_dof` / `influenced_dof` naming the six rigid-body
/// modes Surge..Yaw (case-insensitive; a body prefix "name__" is allowed), `added_mass` and
/// `radiation_damping` [.., radiating_dof, influenced_dof], `excitation_force` or both
/// `Froude_Krylov_force` and `diffraction_force` with a `complex` = [re, im] dimension (Capytaine:
/// `separate_complex_values` or `export_dataset`), scalar `rho`, `g` (required) and
/// `water_depth`; optional `hydrostatic_stiffness`, `inertia_matrix` [influenced_dof,
/// radiating_dof] and `infinite_frequency_added_mass`. Complex values are in Capytaine's
/// exp(-i omega t) and are conjugated to seastrip's exp(+i omega t). Any other dimension must have
/// one value (forward_speed, if present, 0); `added_mass` may also run over `wave_direction`
/// (seastrip's layout), whose first value is taken.

#include <filesystem>

#include "seastrip/hydrodb/database.hpp"

namespace seastrip::io {

/// Reads a netCDF database as described above; throws InputError naming the file and variable.
[[nodiscard]] hydrodb::HydrodynamicDatabase read_netcdf_database(const std::filesystem::path& path);

/// By extension: NAME.1 (io::read_wamit_database with `wamit_ulen` and the rho, g the files were
/// made non-dimensional with) or NAME.nc (read_netcdf_database, which has its own rho and g).
[[nodiscard]] hydrodb::HydrodynamicDatabase read_hydrodynamic_database(const std::filesystem::path& path, double wamit_ulen,
                                                                       double rho, double g);

}  // namespace seastrip::io
