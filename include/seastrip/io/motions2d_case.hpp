#pragma once
/// \file
/// TOML case files for `seastrip motions2d CASE.toml`: a floating section in regular waves.
///
/// ```toml
/// [section]                     # as for hydro2d: file = "x.csv" or inline points
/// points = [[0.1465, 0.0], [0.0, -0.1465]]
/// symmetric = true
///
/// [body]                        # every value is for `length` metres of body (default 1 m)
/// length = 1.5                  # [m]
/// mass = 32.19                  # [kg]; default: the displaced mass rho * area * length
/// z_g = -0.040                  # [m] above the waterline; or kg = 0.1065 (above the keel)
/// roll_inertia = 0.79           # I_xx about G [kg m^2]; or roll_radius_of_gyration [m]
///
/// [waves]
/// amplitude = [0.01, 0.02, 0.03]  # [m], one number or a list
/// heading_deg = 90.0
///
/// [frequencies]
/// omega = "3.77:8.80:25"        # START:STOP:COUNT in rad/s; or values = [...]
///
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
///
/// [mooring]
/// sway_stiffness = 0.0          # [N/m], soft lines holding the body in sway
///
/// [numerics]                    # as for hydro2d, plus:
/// max_iterations = 100          # equivalent linearisation of the roll damping
/// tolerance = 1e-9              # relative, on the roll amplitude
///
/// [environment]                 # rho, g, reference_point as for hydro2d
/// [output]
/// files = ["rao.csv", "rao.nc"]
/// ```
/// Every key except the section is optional. All problems are reported at once with file,
/// line and key.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/motions2d/section_body.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace seastrip::io {

struct Motions2dCase {
  std::string source;                      ///< the case file (or "embedded example")
  geometry::SectionInput section;
  double body_length = 1.0;                ///< [m]; body values below are for this length
  std::optional<double> mass;              ///< [kg] for body_length; empty = displaced mass
  std::optional<double> z_g;               ///< [m], z of G (up from the waterline)
  std::optional<double> kg;                ///< [m], G above the keel
  std::optional<double> roll_inertia;      ///< about G [kg m^2] for body_length
  std::optional<double> roll_radius_of_gyration;  ///< [m]
  std::vector<double> wave_amplitudes{0.01};  ///< [m]
  double heading_deg = 90.0;
  std::optional<std::string> omega_range;
  std::vector<double> omega_values;
  roll::RollDampingModel roll_damping{};   ///< per metre (converted from body_length)
  std::optional<double> bilge_keel_length; ///< [m] along the body
  double sway_stiffness = 0.0;             ///< [N/m] for body_length
  int max_iterations = 100;
  double tolerance = 1e-9;
  bem2d::SolverOptions options;
  std::vector<std::string> output_files;
};

/// The body per metre from a case's whole-body inputs: mass (default the displaced mass),
/// G = (centroid y, z_G or KG - draught), roll inertia about G. Appends a warning when the given
/// mass is more than 1 % off the displacement; throws InputError when GM <= 0.
[[nodiscard]] motions2d::SectionBody section_body_from_case(const Motions2dCase& input, const geometry::Section& section,
                                                            std::vector<std::string>& warnings);

/// Reads and checks a motions2d case file; throws InputError listing every problem.
[[nodiscard]] Motions2dCase read_motions2d_case(const std::filesystem::path& path);

/// The same from TOML text; relative section files are taken from `base_directory`.
[[nodiscard]] Motions2dCase parse_motions2d_case(const std::string& text, const std::string& source,
                                                 const std::filesystem::path& base_directory);

}  // namespace seastrip::io
