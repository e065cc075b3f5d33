#pragma once
// `seastrip sweep`: a ship case's [sweep] over a scatter diagram (thin layer over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

void add_sweep_command(CLI::App& app, int& exit_code);

}  // namespace seastrip::apps
