#pragma once
// `seastrip simulate2d`: time-domain motions of a 2D section (thin layer over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

/// Registers the simulate2d subcommand on `app`; the callback runs it and sets `exit_code`.
void add_simulate2d_command(CLI::App& app, int& exit_code);

}  // namespace seastrip::apps
