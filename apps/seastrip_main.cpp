// seastrip command-line program: one subcommand per capability, each a thin layer over the library.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "hydro2d_command.hpp"
#include "seastrip/core/version.hpp"
#include "motions2d_command.hpp"
#include "ship_commands.hpp"
#include "simulate2d_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"seastrip: motions of ships and floating bodies in waves (2D BEM, strip theory, time domain)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", seastrip::version_string());
  int exit_code = 0;
  seastrip::apps::add_hydro2d_command(app, exit_code);
  seastrip::apps::add_motions2d_command(app, exit_code);
  seastrip::apps::add_simulate2d_command(app, exit_code);
  seastrip::apps::add_hydrostatics_command(app, exit_code);
  seastrip::apps::add_rao_command(app, exit_code);
  seastrip::apps::add_sea_command(app, exit_code);
  seastrip::apps::add_simulate_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }
  return exit_code;
}
