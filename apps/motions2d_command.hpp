#pragma once
// `seastrip motions2d`: RAOs of a floating 2D section in regular waves (thin layer over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

/// Registers the motions2d subcommand on `app`; the callback runs it and sets `exit_code`.
void add_motions2d_command(CLI::App& app, int& exit_code);

}  // namespace seastrip::apps
