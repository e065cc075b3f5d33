#pragma once
/// \file
/// TOML ship cases (`seastrip hydrostatics`, `rao`, `sea`, `simulate`), read into a
/// scenario::ShipScenario: a ship (hull, loading, mass), the strip-theory options, the conditions,
/// sea states, loads and the time-domain simulation. Every key is documented in
/// docs/user-guide.md ("Ship cases"); a complete example is examples/s175/s175.toml. Types,
/// unknown keys and names are checked here, the values' rules by the scenario, all problems
/// reported at once with the file, line and key.
///
/// ```toml
/// [hull]
/// file = "s175.seaway"          # SEAWAY (.seaway) or native CSV (.csv, station,x,y,z); relative
///                               # to the case file. Or: generator = "wigley" with model = "III"
///                               # (Journee 1992), or length/beam/draft/alpha/depth; generator = "box"
///                               # with length, beam, depth, bilge_radius.
/// # or inline: offsets = [{ x = 0.0, y = [0.0, 5.0], z = [0.0, 4.0] }, ...] (x from the AP,
/// #   half-breadths y, heights z above base, keel to deck; needs length)
/// length = 175.0                # Lpp [m]: required for CSV and inline offsets; overrides a SEAWAY file's value
/// stations = 41                 # stations of a generated hull
/// deck_height = 15.4            # [m above base]: extend offsets that stop lower wall-sided to it
///
/// [loading]
/// draft = 9.5                   # at midship [m above base]
/// trim = 0.0                    # aft minus forward draft [m]
/// kg = 9.52                     # [m above base]; or gm = 1.0 [m]
/// lcg = 0.0                     # [m from midship, + forward]; default LCB
/// mass = 24.0e6                 # [kg]; default the displacement
/// roll_gyradius = 9.65          # [m]; default 0.35 B
/// pitch_gyradius = 43.75        # [m]; default 0.25 Lpp
/// yaw_gyradius = 43.75          # [m]; default 0.25 Lpp
///
/// [conditions]
/// froude_numbers = [0.2]        # or speeds = [...] [m/s]; default [0]
/// headings_deg = [180, 135, 90] # 180 = head seas
/// omega = "0.2:1.6:60"          # wave frequencies START:STOP:COUNT [rad/s]; or omega = [...];
///                               # or wave_length_ratio = "0.3:3.0:40" (lambda / Lpp)
///
/// [roll_damping]
/// model = "ikeda"               # or "none"
/// roll_amplitude_deg = 5.0      # linearisation amplitude when not iterating
/// wave_amplitude = 0.0          # > 0: iterate the roll amplitude in waves of this amplitude [m]
/// bilge_keel_breadth = 0.0      # [m]; 0 = none
/// bilge_keel_x_aft = 0.0        # [m from midship]
/// bilge_keel_x_fore = 0.0
/// friction = true; eddy = true; lift = true; wave_speed_correction = true
/// linear = 0.0                  # extra linear B44 [N m s/rad]
/// kinematic_viscosity = 1.14e-6
///
/// [numerics]
/// panels = 24; lid = true; transom_terms = false; excitation = "haskind" (or "direct")
/// surge = true; surge_added_mass_fraction = 0.05; frequency_grid = 64
///
/// [environment]
/// rho = 1025.0; g = 9.81
///
/// [[points]]                    # optional points for vertical motion / acceleration / relative motion
/// name = "bow"; x = 80.0; y = 0.0; z = 2.0   # ship frame [m]
///
/// [[pressure_points]]           # optional hull points for pressure transfer functions (rao)
/// name = "bilge"; x = 0.0       # [m from midship]: the immersed station nearest to x
/// girth = 12.0                  # [m] along the hull from the keel, > 0 to port, < 0 to starboard; or
/// y = -12.5; z = -8.0           # a point within 2 % of the girth of the station's immersed hull
///
/// [external]                    # optional 6x6 matrices about the origin (surge..yaw)
/// damping = [[...], ...]; stiffness = [[...], ...]
///
/// [[sea_states]]                # for `seastrip sea`
/// name = "North Atlantic"; spectrum = "jonswap" (or "pierson-moskowitz", "bretschneider")
/// hs = 4.0; tp = 10.0 (or tz = 7.8); gamma = 3.3; heading_deg = 180.0
/// spreading = 0.0 (s of cos^2s; 0 long-crested); directions = 15; duration_h = 3.0
/// froude_number = 0.2 (or speed = ...; default the first of [conditions])
///
/// [loads]                       # optional: vertical shear force and bending moment (rao, simulate)
/// cuts = [{ name = "midship", x = 0.0 }, { name = "fore_quarter", x = 43.75 }]  # [m from midship]
/// mass_file = "weights.csv"     # CSV x,mass_per_length [m, kg/m]; or mass_x = [...] with
///                               # mass_per_length = [...]; default: shaped like the displacement
///                               # with the loading's mass, LCG and pitch gyradius
///
/// [hydrodynamics]               # optional: a database instead of the strips (zero speed)
/// database = "body.1"           # WAMIT .1 (with .3, .3fk, .3sc, .hst beside it) or netCDF .nc
/// ulen = 1.0                    # [m] length the WAMIT files are non-dimensional with
///
/// [body]                        # with [hydrodynamics] and no hull: the mass properties
/// mass = 1.0e6                  # [kg]
/// centre_of_gravity = [0.0, 0.0, -1.0]   # [m from the origin]
/// radii_of_gyration = [5.0, 10.0, 10.0]  # [m] about G; or inertia = [[Ixx, Ixy, Ixz], ...] [kg m^2]
/// length = 20.0                 # [m] reference length (lambda / L); default ulen
///
/// [output]
/// files = ["s175_rao.csv", "s175_rao.nc", "s175.1", "s175.3", "s175.hst"]
/// wamit_ulen = 1.0              # [m] ulen of the WAMIT files written
/// ```

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "seastrip/scenario/ship.hpp"
#include "seastrip/scenario/sweep.hpp"

namespace seastrip::io {

/// A ship case: the scenario and the case's output.files.
struct ShipCase {
  scenario::ShipScenario scenario;
  std::vector<std::string> output_files;
  double wamit_ulen = 1.0;  ///< output.wamit_ulen [m]
  std::optional<scenario::SweepSpec> sweep;  ///< [sweep] for `seastrip sweep`
  /// A hash of the build's version, the case's text and its scatter file's
  /// (io::sweep_case_fingerprint): the sweep store's key.
  std::string fingerprint;
};

/// Reads a ship case; throws InputError with every problem found (file, line, key, rule).
[[nodiscard]] ShipCase read_ship_case(const std::filesystem::path& path);
/// Parses a ship case from text; relative file names are taken from `base_directory`, except
/// those found in `embedded_files` (name -> content), which are read from memory (the built-in
/// example of `seastrip simulate`).
[[nodiscard]] ShipCase parse_ship_case(const std::string& text, const std::string& source,
                                       const std::filesystem::path& base_directory,
                                       const std::map<std::string, std::string>& embedded_files = {});
/// A mass distribution CSV: columns x,mass_per_length [m from midship, kg/m], header and '#'
/// comments allowed; every bad line reported.
[[nodiscard]] strip::MassDistribution parse_mass_distribution_csv(const std::string& text, const std::string& source);

}  // namespace seastrip::io
