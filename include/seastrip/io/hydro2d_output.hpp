#pragma once
/// \file
/// Output of `seastrip hydro2d`: CSV (one row per frequency), the infinite-frequency CSV and
/// netCDF. Conventions written into every file: SI units per unit length, time factor
/// e^{+i omega t}, phases relative to the incident wave crest at the origin, moments about the
/// reference point. Complex quantities are stored as real and imaginary parts (and |.|, phase).
/// The netCDF files are the datasets of io/dataset.hpp written by io::write_netcdf.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/scenario/section.hpp"

namespace seastrip::io {

/// Column names of the hydro2d CSV, in order (the first 18 are the documented contract).
[[nodiscard]] std::vector<std::string> hydro2d_csv_columns();

/// Writes the per-frequency CSV atomically.
void write_hydro2d_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run);

/// `RESULT.csv` -> `RESULT_inf.csv`.
[[nodiscard]] std::filesystem::path infinite_frequency_csv_path(const std::filesystem::path& result);

/// Writes the infinite-frequency added mass (`a22,a24,a42,a33,a44,a23,a34,a32,a43`) atomically.
void write_hydro2d_infinite_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run);

/// `RESULT.csv` -> `RESULT_elevation.csv`.
[[nodiscard]] std::filesystem::path elevation_csv_path(const std::filesystem::path& result);

/// Writes the radiated (per unit motion amplitude) and diffracted (per unit wave amplitude)
/// free-surface elevations, one row per (omega, y), atomically.
void write_hydro2d_elevation_csv(const std::filesystem::path& path, const scenario::SectionHydrodynamicsResult& run);


}  // namespace seastrip::io
