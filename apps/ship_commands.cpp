// `seastrip hydrostatics`, `rao`, `sea` and `simulate`: a ship case, the scenario's analysis,
// the report and the files.
#include "ship_commands.hpp"

#include "command_support.hpp"
#include "embedded_examples.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/radiation_cache.hpp"
#include "seastrip/io/ranges.hpp"
#include "seastrip/io/reports.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/io/ship_simulation_output.hpp"
#include "seastrip/io/strip_hydrodynamics_cache.hpp"
#include "seastrip/io/strip_output.hpp"

namespace seastrip::apps {
namespace {

struct ShipArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  std::string heel;  ///< empty: the scenario's default, 0 to 80 deg in steps of 5
  bool progress = false;
  bool quiet = false;
  std::optional<double> wamit_ulen;  ///< --wamit-ulen; default output.wamit_ulen
  std::string hull_pressures;        ///< --hull-pressures FILE.nc: the pressure on every hull panel
  std::string cache;                 ///< --cache DIR: hydrodynamics kept between runs
};

// --cache DIR of `rao` and `sea`: the strip hydrodynamics kept there (null without the option).
std::shared_ptr<io::DirectoryStripHydrodynamicsStore> strip_store(const ShipArguments& args) {
  return args.cache.empty() ? nullptr : std::make_shared<io::DirectoryStripHydrodynamicsStore>(args.cache);
}

// `what`: what the store holds in this command's words.
void report_strip_store(const io::DirectoryStripHydrodynamicsStore* store, const ShipArguments& args,
                        const char* what = "section hydrodynamics") {
  if (store == nullptr) return;
  print_warnings(store->warnings());
  if (args.quiet) return;
  if (store->loaded() > 0) {
    fmt::print("{}: read from the cache {}\n", what, args.cache);
  } else if (store->saved() > 0) {
    fmt::print("{}: solved, and saved in the cache {} for later runs\n", what, args.cache);
  } else {
    fmt::print("the cache {} was not used: the case's hydrodynamics come from its database\n", args.cache);
  }
}

void print_ship(const io::ShipCase& input, const scenario::PreparedShip& ship, bool quiet) {
  if (!quiet) fmt::print("{}", io::ship_report(input.scenario, ship));
  if (ship.model) print_warnings(ship.model->warnings());
}

int run_hydrostatics(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  std::vector<double> heels;
  if (!args.heel.empty()) issues.collect([&] { heels = io::parse_range(args.heel, "--heel", false); });
  const auto outputs = checked_outputs(args.outputs, {}, input.scenario.source, "gz.csv", issues, {".csv"});
  issues.throw_if_any();
  const auto result = scenario::hydrostatics(input.scenario, heels);
  if (!args.quiet) fmt::print("{}{}", io::ship_report(input.scenario, result.ship), io::righting_arm_report(result.righting_arms));
  for (const auto& path : outputs) {
    io::write_righting_arm_csv(path, result.righting_arms);
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

int run_rao(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, input.output_files, input.scenario.source, "rao.csv", issues,
                                       {".csv", ".nc", ".1", ".3", ".3fk", ".3sc", ".hst"});
  const double ulen = args.wamit_ulen.value_or(input.wamit_ulen);
  if (!(ulen > 0.0)) issues.add({"--wamit-ulen", 0, "ulen", fmt::format("{}", ulen), "must be > 0 m"});
  std::vector<std::filesystem::path> panel_file;
  if (!args.hull_pressures.empty()) {
    panel_file.emplace_back(args.hull_pressures);
    if (panel_file.front().extension() != ".nc") {
      issues.add({"--hull-pressures", 0, "output file", args.hull_pressures, "the panel pressures are netCDF: the file must end in .nc"});
    }
  }
  issues.throw_if_any();
  const auto store = strip_store(args);
  ProgressLine progress("rao", args.progress, args.quiet);
  const auto run = scenario::raos(input.scenario, progress.callback(),
                                  {.hull_panel_pressures = !panel_file.empty(), .hydrodynamics_store = store});
  report_strip_store(store.get(), args);
  print_ship(input, run.ship, args.quiet);
  if (!args.quiet) fmt::print("{}", io::rao_report(input.scenario, run));
  print_warnings(run.warnings);
  const auto written = io::write_rao_files(outputs, run, ulen);
  print_warnings(written.notes);
  for (const auto& file : written.files) {
    if (!args.quiet) fmt::print("wrote {}\n", file.string());
  }
  for (const auto& file : panel_file) {
    io::write_netcdf(file, io::hull_pressure_dataset(run));
    if (!args.quiet) fmt::print("wrote {}\n", file.string());
  }
  return 0;
}

int run_sea(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, {}, input.scenario.source, "sea.csv", issues, {".csv"});
  issues.throw_if_any();
  const auto store = strip_store(args);
  ProgressLine progress("sea", args.progress, args.quiet);
  const auto result = scenario::sea_statistics(input.scenario, progress.callback(), {.hydrodynamics_store = store});
  report_strip_store(store.get(), args);
  print_ship(input, result.ship, args.quiet);
  print_warnings(result.warnings);
  if (!args.quiet) fmt::print("{}", io::sea_report(result));
  for (const auto& path : outputs) {
    io::write_sea_csv(path, result.results);
    io::write_sea_spectra_csv(io::sea_spectra_csv_path(path), result.results);
    if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), io::sea_spectra_csv_path(path).string());
  }
  return 0;
}

int run_simulate(const ShipArguments& args) {
  // Without a case file: the built-in main example (examples/s175/simulate_irregular.toml).
  const auto input = args.case_file.empty()
                         ? io::parse_ship_case(main_example_case(), "built-in example (examples/s175/simulate_irregular.toml)",
                                               ".", {{"s175.seaway", main_example_hull()}})
                         : io::read_ship_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, input.output_files, input.scenario.source, "simulate.csv", issues);
  if (!input.scenario.simulation) issues.add({input.scenario.source, 0, "simulation", "", "the case has no [simulation] table (see docs/user-guide.md)"});
  issues.throw_if_any();
  std::shared_ptr<io::DirectoryRadiationStore> store;
  std::shared_ptr<memory::SectionRadiationCache> sections;
  if (!args.cache.empty()) {
    store = std::make_shared<io::DirectoryRadiationStore>(args.cache);
    sections = std::make_shared<memory::SectionRadiationCache>(store);
  }
  ProgressLine progress("simulate", args.progress, args.quiet);
  auto prepared = scenario::prepare_simulation(input.scenario, progress.callback(), sections);
  const auto forces = strip_store(args);  // the components' exciting forces
  prepared.hydrodynamics_store = forces;
  if (store) {
    print_warnings(store->warnings());
    if (!args.quiet) {
      fmt::print("radiation memory: {} sections read from the cache {}, {} solved (and saved there)\n", sections->loaded(), args.cache,
                 sections->computed());
    }
  }
  print_ship(input, prepared.ship, args.quiet);
  if (!args.quiet) fmt::print("{}", io::simulation_setup_report(prepared));
  const auto run = scenario::simulate(prepared, progress.callback());
  if (!prepared.rigid_body) report_strip_store(forces.get(), args, "wave components' exciting forces");
  print_warnings(run.warnings);
  if (!args.quiet) fmt::print("{}", io::simulation_report(run));
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_netcdf(path, io::ship_simulation_dataset(run));
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
      continue;
    }
    io::write_ship_timeseries_csv(path, run);
    io::write_ship_summary_csv(io::ship_summary_csv_path(path), run);
    io::write_ship_peaks_csv(io::ship_peaks_csv_path(path), run);
    if (!args.quiet) {
      fmt::print("wrote {}, {} and {}\n", path.string(), io::ship_summary_csv_path(path).string(), io::ship_peaks_csv_path(path).string());
    }
  }
  return 0;
}

CLI::App* ship_command(CLI::App& app, int& exit_code, const char* name, const char* description,
                       int (*run)(const ShipArguments&), const std::shared_ptr<ShipArguments>& args) {
  auto* cmd = app.add_subcommand(name, description);
  cmd->callback([args, &exit_code, run]() { exit_code = run_reporting_errors([&] { return run(*args); }); });
  return cmd;
}

}  // namespace

void add_hydrostatics_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = ship_command(app, exit_code, "hydrostatics", "Hydrostatic table and GZ curve of a ship case (hull, loading).",
                           run_hydrostatics, args);
  cmd->add_option("CASE", args->case_file, "TOML ship case (see docs/user-guide.md)")->required();
  cmd->add_option("--heel", args->heel, "heel angles START:STOP:COUNT [deg] (default 0:80:17)");
  cmd->add_option("--out", args->outputs, "GZ curve CSV (default gz.csv)");
  cmd->add_flag("--quiet", args->quiet, "print nothing but warnings");
}

void add_rao_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = ship_command(app, exit_code, "rao",
                           "Strip-theory (Salvesen-Tuck-Faltinsen) RAOs of a ship over speeds, headings and wave frequencies, "
                           "with Ikeda roll damping.",
                           run_rao, args);
  cmd->add_option("CASE", args->case_file, "TOML ship case (see docs/user-guide.md, examples/s175/s175.toml)")->required();
  cmd->add_option("--out", args->outputs,
                  "RAO.csv, RAO.nc and/or WAMIT files NAME.1, .3, .3fk, .3sc, .hst (one per speed at speed: NAME_U<speed>.1); "
                  "repeatable (default: output.files, else rao.csv)");
  cmd->add_option("--wamit-ulen", args->wamit_ulen, "length ulen [m] of the WAMIT files (default output.wamit_ulen, else 1)");
  cmd->add_option("--hull-pressures", args->hull_pressures,
                  "FILE.nc: the first-order pressure transfer function on every hull panel of every station (strip theory)");
  cmd->add_option("--cache", args->cache,
                  "DIR: keep the strip hydrodynamics there and reuse them in later runs of the same hull, loading, strip "
                  "numerics, mass and conditions (any radii of gyration, KG, roll damping or external terms); invalidated by any "
                  "change of those and by a new build");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
}

void add_sea_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = ship_command(app, exit_code, "sea",
                           "Ship responses in irregular seas: significant amplitudes, zero-crossing periods and most probable "
                           "maxima for the case's [[sea_states]].",
                           run_sea, args);
  cmd->add_option("CASE", args->case_file, "TOML ship case with [[sea_states]]")->required();
  cmd->add_option("--out", args->outputs, "statistics CSV (default sea.csv; spectra go to <name>_spectra.csv)");
  cmd->add_option("--cache", args->cache,
                  "DIR: keep the strip hydrodynamics there and reuse them in later runs of the same hull, loading, strip "
                  "numerics, speeds, directions and peak periods (the sea states' heights and spectrum shapes may change); "
                  "invalidated by any change of those and by a new build");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
}

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = ship_command(app, exit_code, "simulate",
                           "Time-domain strip theory of a ship at speed (Cummins, sectional radiation memory) in regular or "
                           "irregular waves, linear or with non-linear hydrostatics and Froude-Krylov forces; [simulation] table.",
                           run_simulate, args);
  cmd->add_option("CASE", args->case_file,
                  "TOML ship case with a [simulation] table (docs/user-guide.md); without it the built-in main example "
                  "(examples/s175/simulate_irregular.toml: S-175, Fn 0.2, irregular head seas, non-linear)");
  cmd->add_option("--out", args->outputs,
                  "time series .csv (summary in <name>_summary.csv) and/or .nc; repeatable (default: output.files, else "
                  "simulate.csv)");
  cmd->add_option("--cache", args->cache,
                  "DIR: keep the sections' radiation data there and reuse them in later runs of the same hull, loading "
                  "and numerics (any speed, waves or time step), and the wave components' exciting forces for runs of the "
                  "same speed and waves; invalidated by any change of those and by a new build");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
}

}  // namespace seastrip::apps
