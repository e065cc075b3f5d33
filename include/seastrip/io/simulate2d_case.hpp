#pragma once
/// \file
/// TOML case files for `seastrip simulate2d CASE.toml`: time-domain motions of a section.
/// The [section], [body], [roll_damping], [mooring], [numerics] and [environment] tables are
/// those of motions2d (io/motions2d_case.hpp); in addition:
///
/// ```toml
/// [waves]
/// type = "regular"            # or "irregular"
/// amplitude = 0.02            # regular: [m]
/// omega = 6.3                 # regular: [rad/s]
/// # irregular: spectrum = "jonswap" or "pierson-moskowitz", hs = 0.04, tp = 1.2, gamma = 3.3,
/// #            components = 200, omega_min = 0, omega_max = 0 (0 = 0.3 and 3.5 omega_p), seed = 1
/// heading_deg = 90.0
///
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
/// ramp_time = -1.0            # [s]; < 0 = 4 wave periods
/// freeboard = 0.0             # [m] hull above the waterline; 0 = the draught
/// summary_periods = 10        # periods averaged for the steady amplitudes
/// ```
/// [roll_damping] model = "ikeda" is the thesis' amplitude-dependent Ikeda damping (regular
/// waves); "ikeda-quadratic" fits B1 + B2 |phi'| to it at the roll natural frequency (any sea);
/// "linear-quadratic" takes the user's B1, B2; "none".

#include <cstdint>
#include <filesystem>
#include <string>

#include "seastrip/io/motions2d_case.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace seastrip::io {

struct Simulate2dCase {
  Motions2dCase common;  ///< section, body, roll damping, mooring, numerics, environment
  bool irregular = false;
  double amplitude = 0.01;   ///< regular [m]
  double omega = 0.0;        ///< regular [rad/s]
  std::string spectrum = "jonswap";
  double hs = 0.0, tp = 0.0, gamma = 3.3;
  int components = 200;
  double omega_min = 0.0, omega_max = 0.0;
  std::uint64_t seed = 1;
  double heading_deg = 90.0;
  timedomain::SimulationOptions options;
  bool ikeda_quadratic = false;  ///< roll_damping.model = "ikeda-quadratic"
  int summary_periods = 10;
  std::vector<std::string> output_files;
};

/// Reads and checks a simulate2d case; throws InputError listing every problem.
[[nodiscard]] Simulate2dCase read_simulate2d_case(const std::filesystem::path& path);
[[nodiscard]] Simulate2dCase parse_simulate2d_case(const std::string& text, const std::string& source,
                                                   const std::filesystem::path& base_directory);

}  // namespace seastrip::io
