#pragma once
// `seastrip hydro2d`: 2D section hydrodynamics from the command line (thin layer over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

/// Registers the hydro2d subcommand on `app`; the callback runs it and sets `exit_code`.
void add_hydro2d_command(CLI::App& app, int& exit_code);

}  // namespace seastrip::apps
