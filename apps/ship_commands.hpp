#pragma once
// `seastrip hydrostatics`, `seastrip rao` and `seastrip sea`: ship hydrostatics, strip-theory RAOs
// and irregular-sea statistics from a ship case (thin layers over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

void add_hydrostatics_command(CLI::App& app, int& exit_code);
void add_rao_command(CLI::App& app, int& exit_code);
void add_sea_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);

}  // namespace seastrip::apps
