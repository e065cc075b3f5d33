#pragma once
/// \file
/// Output of `seastrip motions2d`: RAO CSV (long format, one row per wave amplitude and
/// frequency) and netCDF. Motions are of the centre of gravity G: sway and heave per unit wave
/// amplitude [m/m], roll about G per unit wave amplitude [rad/m] (also per wave slope k zeta).
/// Phases in degrees relative to the incident wave crest at the origin, time factor e^{+i omega t}
/// (a positive phase leads the wave). Roll damping per metre of section [N m s/rad per m], about G.
/// The netCDF files are the datasets of io/dataset.hpp written by io::write_netcdf.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/scenario/section.hpp"

namespace seastrip::io {

/// Column names of the RAO CSV in order (the first 8 are the documented contract).
[[nodiscard]] std::vector<std::string> motions2d_csv_columns();

/// Writes the RAO CSV atomically.
void write_motions2d_csv(const std::filesystem::path& path, const scenario::SectionMotionsResult& run);


}  // namespace seastrip::io
