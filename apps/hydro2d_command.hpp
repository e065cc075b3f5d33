#pragma once
// `seastrip hydro2d`: 2D section hydrodynamics from the command line (thin layer over the library).
#include <CLI/CLI.hpp>

namespace seastrip::apps {

/// Registers the hydro2d subcommand on `app`; the callback runs it and sets `exit_code`.
void add_hydro2d_command(CLI::App& app, int& exit_code);

/// Parses "START:STOP:COUNT" (rad/s); throws InputError naming the option and field.
std::vector<double> parse_frequency_range(const std::string& text, const std::string& option);

/// Parses "START:STOP:COUNT"; `frequencies` = true also requires START, STOP > 0.
std::vector<double> parse_range(const std::string& text, const std::string& option, bool frequencies);

}  // namespace seastrip::apps
