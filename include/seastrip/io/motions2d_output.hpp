#pragma once
/// \file
/// Output of `seastrip motions2d`: RAO CSV (long format, one row per wave amplitude and
/// frequency) and netCDF. Motions are of the centre of gravity G: sway and heave per unit wave
/// amplitude [m/m], roll about G per unit wave amplitude [rad/m] (also per wave slope k zeta).
/// Phases in degrees relative to the incident wave crest at the origin, time factor e^{+i omega t}
/// (a positive phase leads the wave). Roll damping per metre of section [N m s/rad per m], about G.

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/geometry/section.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"

namespace seastrip::io {

/// Everything one motions2d run produced.
struct Motions2dRun {
  std::string case_source;
  std::string section_source;
  geometry::SectionProperties properties;
  motions2d::SectionBody body;           ///< per metre
  double body_length = 1.0;              ///< [m] (inputs were for this length)
  double metacentric_height = 0.0;       ///< GM [m]
  motions2d::NaturalFrequencies natural; ///< undamped, with the mooring
  double water_density = 0.0;
  double gravity = 0.0;
  Point2 reference_point;                ///< hydrodynamic reference point
  double heading_deg = 90.0;
  std::string roll_damping_model;        ///< "ikeda", "linear-quadratic" or "none"
  std::vector<double> wave_amplitudes;   ///< [m]
  std::vector<double> omegas;            ///< [rad/s]
  /// results[a][f] for wave amplitude a and frequency f (RAO about the reference point).
  std::vector<std::vector<motions2d::MotionResult>> results;
};

/// Column names of the RAO CSV in order (the first 8 are the documented contract).
[[nodiscard]] std::vector<std::string> motions2d_csv_columns();

/// Writes the RAO CSV atomically.
void write_motions2d_csv(const std::filesystem::path& path, const Motions2dRun& run);

/// Writes the RAOs and damping components to netCDF-4 classic atomically, with dimensions
/// (wave_amplitude, omega).
void write_motions2d_netcdf(const std::filesystem::path& path, const Motions2dRun& run);

}  // namespace seastrip::io
