#pragma once
/// \file
/// TOML case files for `seastrip hydro2d --case CASE.toml`, an alternative to the flags.
///
/// ```toml
/// [section]
/// file = "midship.csv"          # relative to the case file; or inline:
/// # points = [[10.0, 0.0], [10.0, -8.0], [0.0, -8.0]]
/// symmetric = true
///
/// [frequencies]
/// omega = "0.2:2.0:46"          # START:STOP:COUNT in rad/s; or values = [0.3, 0.6, 0.9]
///
/// [waves]
/// heading_deg = 90.0
///
/// [numerics]
/// panels = 60                   # 0 = default
/// lid = true
/// lid_panels = 0                # 0 = automatic
/// richardson = true
///
/// [environment]
/// rho = 1025.0
/// g = 9.81
/// reference_point = [0.0, 0.0]  # roll axis (y, z) in m
///
/// [output]
/// files = ["result.csv", "result.nc"]   # relative to the working directory
/// elevation_points = [12.0, -12.0]
/// ```
/// Every key is optional except the section. Unknown keys, wrong types and invalid values are all
/// reported at once, each with the file, line and key.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::io {

struct Hydro2dCase {
  geometry::SectionInput section;          ///< offsets with their source (file or case file)
  std::optional<std::string> omega_range;  ///< "START:STOP:COUNT"
  std::vector<double> omega_values;        ///< explicit frequencies [rad/s]
  std::optional<double> heading_deg;
  bem2d::SolverOptions options;            ///< numerics and environment (defaults if absent)
  std::vector<std::string> output_files;
  std::vector<double> elevation_points_y;
};

/// Reads and checks a hydro2d case file; throws InputError listing every problem.
[[nodiscard]] Hydro2dCase read_hydro2d_case(const std::filesystem::path& path);

}  // namespace seastrip::io
