// `seastrip sweep CASE --out DIR`: the case's [sweep], run on threads or MPI ranks, restartable.
#include "sweep_command.hpp"

#include <cstdlib>

#include "command_support.hpp"
#include "seastrip/io/radiation_cache.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/io/strip_hydrodynamics_cache.hpp"
#include "seastrip/io/sweep_files.hpp"

namespace seastrip::apps {
namespace {

struct SweepArguments {
  std::string case_file;
  std::string out = "sweep";
  int threads = 0;
  std::string cache;  ///< --cache DIR; empty: DIR/hydrodynamics of --out
  bool progress = false, quiet = false, no_cache = false;
};

// Under mpirun (Open MPI or a PMI launcher) with an MPI build: one rank per process.
bool launched_by_mpi() {
  return scenario::sweep_has_mpi() && (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr);
}

int run_sweep(const SweepArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  if (!input.sweep) throw InputError({{input.scenario.source, 0, "sweep", "", "the case needs a [sweep] table (docs/sweep.md)"}});
  if (args.threads < 0) throw InputError({{"--threads", 0, "threads", std::to_string(args.threads), "must be >= 0 (0: every core)"}});
  scenario::SweepExecution execution;
  execution.threads = args.threads;
  execution.mpi = launched_by_mpi();
  if (execution.mpi) scenario::sweep_initialise_mpi();
  const bool root = scenario::sweep_mpi_rank().first == 0;
  io::DirectorySweepStore store(args.out, input.fingerprint);
  const std::filesystem::path cache = args.cache.empty() ? std::filesystem::path(args.out) / "hydrodynamics" : std::filesystem::path(args.cache);
  std::shared_ptr<io::DirectoryStripHydrodynamicsStore> hydrodynamics_store;
  std::shared_ptr<io::DirectoryRadiationStore> radiation_store;
  if (!args.no_cache) {
    hydrodynamics_store = std::make_shared<io::DirectoryStripHydrodynamicsStore>(cache);
    radiation_store = std::make_shared<io::DirectoryRadiationStore>(cache);
    execution.hydrodynamics_store = hydrodynamics_store;
    execution.radiation_store = radiation_store;
  }
  ProgressLine progress("sweep", args.progress && root, args.quiet || !root);
  const auto result = scenario::run_sweep(input.scenario, *input.sweep, store, execution, progress.callback());
  if (!root) return 0;
  if (hydrodynamics_store) {
    print_warnings(hydrodynamics_store->warnings());
    print_warnings(radiation_store->warnings());
  }
  if (!args.quiet) {
    const int ranks = scenario::sweep_mpi_rank().second;
    fmt::print("sweep: {} mode, {} units ({} computed, {} from {}), {} cases, {} rank(s)\n", to_string(input.sweep->mode),
               result.plan.units.size(), result.units_computed, result.units_reused, args.out, result.cases.size(), ranks);
    for (const auto& l : result.long_term) {
      if (l.return_period_years > 0.0) {
        fmt::print("  {} {} ({}): {:.4g} {} at {:g} years\n", l.quantity, l.branch, l.basis, l.level, l.unit, l.return_period_years);
      }
    }
    for (const auto& o : result.operability) {
      fmt::print("  operability heading {:g} deg, speed {:.3g} m/s: {:.1f} %\n", o.heading_deg, o.speed, 100.0 * o.operable);
    }
  }
  print_warnings(result.warnings);
  for (const auto& path : io::write_sweep_results(args.out, *input.sweep, result)) {
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SweepArguments>();
  auto* cmd = app.add_subcommand("sweep",
                                 "A ship over a scatter diagram x headings x speeds ([sweep] table): short-term statistics per case, "
                                 "long-term levels and operability; threads, or MPI ranks under mpirun; restartable.");
  cmd->add_option("CASE", args->case_file, "TOML ship case with a [sweep] table (docs/sweep.md)")->required();
  cmd->add_option("--out", args->out, "result directory: cases.csv, long_term.csv, operability.csv, cases/ (default sweep)");
  cmd->add_option("--threads", args->threads, "threads per process (default: every core; 1 per rank under MPI)");
  cmd->add_option("--cache", args->cache,
                  "DIR: where the hydrodynamics of each speed and the sections' radiation data are kept for later runs "
                  "(default: the result directory's hydrodynamics/); invalidated by any change of the hull, loading or "
                  "numerics and by a new build");
  cmd->add_flag("--no-cache", args->no_cache, "keep no hydrodynamics between runs");
  cmd->add_flag("--progress", args->progress, "show progress with an ETA on stderr");
  cmd->add_flag("--quiet", args->quiet, "print nothing but warnings");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_sweep(*args); }); });
}

}  // namespace seastrip::apps
