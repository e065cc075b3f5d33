// `seastrip simulate2d`: a section case, scenario::simulate, the report and the files.
#include "simulate2d_command.hpp"

#include "command_support.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/reports.hpp"
#include "seastrip/io/section_case.hpp"
#include "seastrip/io/simulate2d_output.hpp"

namespace seastrip::apps {
namespace {

struct Simulate2dArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  bool progress = false;
  bool quiet = false;
};

int run_simulate2d(const Simulate2dArguments& args) {
  const io::SectionCase input = io::read_simulate2d_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, input.output_files, args.case_file, "simulate2d.csv", issues);
  issues.throw_if_any();
  ProgressLine progress("simulate2d", args.progress, args.quiet);
  const auto run = scenario::simulate(input.scenario, progress.callback());
  if (!args.quiet) fmt::print("{}", io::simulate2d_report(run));
  print_warnings(run.warnings);
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_netcdf(path, io::section_simulation_dataset(run));
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
    } else {
      io::write_timeseries_csv(path, run.series);
      io::write_summary_csv(io::summary_csv_path(path), run.summary);
      if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), io::summary_csv_path(path).string());
    }
  }
  return 0;
}

}  // namespace

void add_simulate2d_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Simulate2dArguments>();
  auto* cmd = app.add_subcommand(
      "simulate2d",
      "Time-domain sway, heave and roll of a 2D section (Cummins equations with radiation memory), linear or with "
      "non-linear restoring and Froude-Krylov forces over the exact wetted section, in regular or irregular waves.");
  cmd->add_option("CASE", args->case_file, "TOML case file (see docs/user-guide.md)")->required();
  cmd->add_option("--out", args->outputs,
                  "time series TS.csv (also writes TS_summary.csv) and/or TS.nc; repeatable (default: the case's "
                  "output.files, else simulate2d.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no summary");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_simulate2d(*args); }); });
}

}  // namespace seastrip::apps
