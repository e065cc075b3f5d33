// `seastrip motions2d`: a section case (or the built-in triangular cylinder), scenario::motions,
// the report and the files.
#include "motions2d_command.hpp"

#include "command_support.hpp"
#include "embedded_examples.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/motions2d_output.hpp"
#include "seastrip/io/reports.hpp"
#include "seastrip/io/section_case.hpp"

namespace seastrip::apps {
namespace {

struct Motions2dArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  bool progress = false;
  bool quiet = false;
};

int run_motions2d(const Motions2dArguments& args) {
  const io::SectionCase input =
      args.case_file.empty()
          ? io::parse_motions2d_case(triangle_example_case(), "embedded example (examples/triangle-cylinder/triangle.toml)",
                                     std::filesystem::current_path())
          : io::read_motions2d_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, input.output_files, input.scenario.source, "motions2d.csv", issues);
  issues.throw_if_any();
  ProgressLine progress("motions2d", args.progress, args.quiet);
  const auto run = scenario::motions(input.scenario, progress.callback());
  if (!args.quiet) fmt::print("{}", io::motions2d_report(run));
  print_warnings(run.warnings);
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_netcdf(path, io::section_motions_dataset(run));
    } else {
      io::write_motions2d_csv(path, run);
    }
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

}  // namespace

void add_motions2d_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Motions2dArguments>();
  auto* cmd = app.add_subcommand(
      "motions2d",
      "Sway, heave and roll RAOs of a floating 2D section in regular waves, with Ikeda's viscous roll damping "
      "linearised at the computed roll amplitude. Without CASE, runs the bundled triangular cylinder "
      "(examples/triangle-cylinder/triangle.toml).");
  cmd->add_option("CASE", args->case_file, "TOML case file: section, body, waves, frequencies, roll damping (see docs/user-guide.md)");
  cmd->add_option("--out", args->outputs,
                  "result file(s): RAO.csv and/or RAO.nc; repeatable (default: the case's output.files, else motions2d.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no table");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_motions2d(*args); }); });
}

}  // namespace seastrip::apps
