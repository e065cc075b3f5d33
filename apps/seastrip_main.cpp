// seastrip command-line program: one subcommand per capability, each a thin layer over the library.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "hydro2d_command.hpp"
#include "seastrip/core/version.hpp"
#include "seastrip/scenario/sweep.hpp"
#include "motions2d_command.hpp"
#include "ship_commands.hpp"
#include "simulate2d_command.hpp"
#include "sweep_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"seastrip: motions of ships and floating bodies in waves (2D BEM, strip theory, time domain)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", seastrip::version_string() + (seastrip::scenario::sweep_has_mpi() ? ", with MPI" : ""));
  int exit_code = 0;
  seastrip::apps::add_hydro2d_command(app, exit_code);
  seastrip::apps::add_motions2d_command(app, exit_code);
  seastrip::apps::add_simulate2d_command(app, exit_code);
  seastrip::apps::add_hydrostatics_command(app, exit_code);
  seastrip::apps::add_rao_command(app, exit_code);
  seastrip::apps::add_sea_command(app, exit_code);
  seastrip::apps::add_simulate_command(app, exit_code);
  seastrip::apps::add_sweep_command(app, exit_code);
  // CLI11 reports an unknown first word only as "A subcommand is required"; name it instead.
  std::string known;
  bool found = false;
  for (const auto* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    known += (known.empty() ? "" : ", ") + command->get_name();
    found = found || (argc > 1 && command->check_name(argv[1]));
  }
  if (argc > 1 && argv[1][0] != '-' && !found) {
    fmt::print(stderr, "error: unknown command '{}'; expected one of: {} (seastrip --help)\n", argv[1], known);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // --help and --version exit 0; any command-line syntax error is invalid input: exit 2 (as
    // every other input error), with CLI11's message and the hint to --help.
    return app.exit(error) == 0 ? 0 : 2;
  }
  return exit_code;
}
