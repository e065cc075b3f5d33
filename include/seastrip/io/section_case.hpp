#pragma once
/// \file
/// TOML case files of a 2D section, read into a scenario::SectionScenario: for `seastrip hydro2d
/// --case`, `seastrip motions2d` and `seastrip simulate2d`. Every key is documented in
/// docs/user-guide.md; types, unknown keys and names are checked here, the values' rules by the
/// scenario (`SectionScenario::validate`), and all problems are reported at once, each with the
/// file, line and key.
///
/// hydro2d:
/// ```toml
/// [section]
/// file = "midship.csv"          # relative to the case file; or inline:
/// # points = [[10.0, 0.0], [10.0, -8.0], [0.0, -8.0]]
/// symmetric = true
/// [frequencies]
/// omega = "0.2:2.0:46"          # START:STOP:COUNT in rad/s; or values = [0.3, 0.6, 0.9]
/// [waves]
/// heading_deg = 90.0
/// [numerics]
/// panels = 60                   # 0 = default
/// lid = true
/// lid_panels = 0                # 0 = automatic
/// richardson = true
/// [environment]
/// rho = 1025.0
/// g = 9.81
/// reference_point = [0.0, 0.0]  # roll axis (y, z) in m
/// [output]
/// files = ["result.csv", "result.nc"]   # relative to the working directory
/// elevation_points = [12.0, -12.0]
/// ```
///
/// motions2d: [section], [frequencies], [numerics], [environment], [output] as above, plus
/// ```toml
/// [body]                        # every value is for `length` metres of body (default 1 m)
/// length = 1.5                  # [m]
/// mass = 32.19                  # [kg]; default: the displaced mass rho * area * length
/// z_g = -0.040                  # [m] above the waterline; or kg = 0.1065 (above the keel)
/// roll_inertia = 0.79           # I_xx about G [kg m^2]; or roll_radius_of_gyration [m]
/// [waves]
/// amplitude = [0.01, 0.02, 0.03]  # [m], one number or a list
/// heading_deg = 90.0
/// [roll_damping]
/// model = "ikeda"               # "ikeda" (default), "linear-quadratic" or "none"
/// bilge_radius = 0.02           # [m]; default estimated from the area coefficient
/// bilge_keel_breadth = 0.0      # [m]; 0 = no bilge keels
/// bilge_keel_length = 0.0       # [m] of keel along the body; default the whole length
/// friction = true               # Kato skin friction
/// eddy = true                   # Ikeda eddy making
/// kinematic_viscosity = 1.14e-6 # [m^2/s]
/// linear = 0.0                  # B1 [N m s/rad] (linear-quadratic model)
/// quadratic = 0.0               # B2 [N m s^2/rad^2] (linear-quadratic model)
/// [mooring]
/// sway_stiffness = 0.0          # [N/m], soft lines holding the body in sway
/// [numerics]                    # as for hydro2d, plus:
/// max_iterations = 100          # equivalent linearisation of the roll damping
/// tolerance = 1e-9              # relative, on the roll amplitude
/// ```
///
/// simulate2d: the motions2d tables (roll_damping.model also "ikeda-quadratic"), with
/// ```toml
/// [waves]
/// type = "regular"            # or "irregular"
/// amplitude = 0.02            # regular: [m]
/// omega = 6.3                 # regular: [rad/s]
/// # irregular: spectrum = "jonswap" or "pierson-moskowitz", hs = 0.04, tp = 1.2, gamma = 3.3,
/// #            components = 200, omega_min = 0, omega_max = 0 (0 = 0.3 and 3.5 omega_p), seed = 1
/// heading_deg = 90.0
/// [simulation]
/// duration = 0.0              # [s]; 0 = 40 wave periods
/// time_step = 0.0             # [s]; 0 = shortest period / 60
/// output_interval = 0.0       # [s]; 0 = every step
/// engine = "convolution"      # or "state-space"
/// integrator = "rk4"          # or "adaptive" (state-space only)
/// restoring = "linear"        # or "nonlinear"
/// free_surface = "full"       # "still", "incident" or "full" (incident + diffracted + radiated)
/// froude_krylov = "linear"    # or "nonlinear" (over the exact wetted section)
/// start = "rest"              # or "frequency-domain" (regular waves)
/// ramp_time = -1.0            # [s]; < 0 = 4 wave periods; 0 = no ramp
/// freeboard = 0.0             # [m] hull above the waterline; 0 = the draught
/// summary_periods = 10        # periods averaged for the steady amplitudes
/// ```
/// The zeros and negative values marked "automatic" above are read as "not given" (the
/// scenario's empty optionals).

#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/scenario/section.hpp"

namespace seastrip::io {

/// A section case: the scenario and the case's output.files.
struct SectionCase {
  scenario::SectionScenario scenario;
  std::vector<std::string> output_files;
};

/// Reads and checks a hydro2d case file; throws InputError listing every problem.
[[nodiscard]] SectionCase read_hydro2d_case(const std::filesystem::path& path);
[[nodiscard]] SectionCase parse_hydro2d_case(const std::string& text, const std::string& source,
                                             const std::filesystem::path& base_directory);

/// Reads and checks a motions2d case; relative section files are taken from `base_directory`.
[[nodiscard]] SectionCase read_motions2d_case(const std::filesystem::path& path);
[[nodiscard]] SectionCase parse_motions2d_case(const std::string& text, const std::string& source,
                                               const std::filesystem::path& base_directory);

/// Reads and checks a simulate2d case.
[[nodiscard]] SectionCase read_simulate2d_case(const std::filesystem::path& path);
[[nodiscard]] SectionCase parse_simulate2d_case(const std::string& text, const std::string& source,
                                                const std::filesystem::path& base_directory);

}  // namespace seastrip::io
