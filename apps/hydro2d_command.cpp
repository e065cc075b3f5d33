// `seastrip hydro2d`: the section scenario from a case file and/or the flags (flags win), then
// scenario::hydrodynamics, the report and the files.
#include "hydro2d_command.hpp"

#include <map>

#include "command_support.hpp"
#include "embedded_examples.hpp"
#include "seastrip/io/dataset.hpp"
#include "seastrip/io/hydro2d_output.hpp"
#include "seastrip/io/ranges.hpp"
#include "seastrip/io/reports.hpp"
#include "seastrip/io/section_case.hpp"
#include "seastrip/io/section_csv.hpp"

namespace seastrip::apps {
namespace {

struct Hydro2dArguments {
  std::string case_file, section_file, omega;
  bool symmetric = false, no_lid = false, no_richardson = false, progress = false, quiet = false;
  double heading_deg = 90.0, rho = default_water_density, g = default_gravity, water_depth = waves::deep_water;
  int panels = 0, lid_panels = 0;
  std::vector<double> reference_point{0.0, 0.0}, elevation_points;
  std::vector<std::string> outputs;
  std::map<std::string, const CLI::Option*> given;  ///< options the user gave (they override the case file)
  [[nodiscard]] bool explicitly(const std::string& name) const { return given.at(name)->count() > 0; }
};

// The case file's scenario (or the defaults) with every flag the user gave on top.
io::SectionCase scenario_from(const Hydro2dArguments& a, IssueList& issues) {
  io::SectionCase c;
  if (!a.case_file.empty()) issues.collect([&] { c = io::read_hydro2d_case(a.case_file); });
  auto& s = c.scenario;
  const bool from_case = !a.case_file.empty();
  const auto flag = [&](const char* name) { return !from_case || a.explicitly(name); };
  if (!a.section_file.empty()) {
    issues.collect([&] { s.section = io::read_section_csv(a.section_file, a.symmetric); });
  } else if (!from_case) {
    s.section = io::parse_section_csv(midship_example_section(), "embedded example (examples/sections/midship.csv)", true);
  }
  if (a.explicitly("--omega")) issues.collect([&] { s.omegas = io::parse_range(a.omega, "--omega", true); });
  if (flag("--heading")) s.waves.heading_deg = a.heading_deg;
  if (flag("--panels")) s.numerics.panels = a.panels;
  if (flag("--lid-panels")) s.numerics.lid_panels = a.lid_panels;
  if (flag("--no-lid")) s.numerics.lid = !a.no_lid;
  if (flag("--no-richardson")) s.numerics.richardson = !a.no_richardson;
  if (flag("--rho")) s.environment.water_density = a.rho;
  if (flag("--g")) s.environment.gravity = a.g;
  if (flag("--water-depth")) s.environment.water_depth = a.water_depth;
  if (flag("--reference-point")) s.reference_point = {a.reference_point[0], a.reference_point[1]};
  if (flag("--elevation")) s.elevation_points_y = a.elevation_points;
  if (flag("--out")) c.output_files = a.outputs;
  s.source = from_case ? a.case_file : "command line";
  if (issues.empty()) issues.collect([&] { s.validate(); });  // the values' rules, once the inputs could be read
  return c;
}

int run_hydro2d(const Hydro2dArguments& args) {
  IssueList issues;
  const io::SectionCase input = scenario_from(args, issues);
  const auto outputs = checked_outputs(input.output_files, {}, input.scenario.source, "hydro2d.csv", issues);
  issues.throw_if_any();
  ProgressLine progress("hydro2d", args.progress, args.quiet);
  const auto run = scenario::hydrodynamics(input.scenario, progress.callback());
  if (!args.quiet) fmt::print("{}", io::hydro2d_report(run));
  print_warnings(run.warnings);
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_netcdf(path, io::hydrodynamics_dataset(run));
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
      continue;
    }
    io::write_hydro2d_csv(path, run);
    io::write_hydro2d_infinite_csv(io::infinite_frequency_csv_path(path), run);
    if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), io::infinite_frequency_csv_path(path).string());
    if (!run.elevation_points_y.empty()) {
      io::write_hydro2d_elevation_csv(io::elevation_csv_path(path), run);
      if (!args.quiet) fmt::print("wrote {}\n", io::elevation_csv_path(path).string());
    }
  }
  return 0;
}

}  // namespace

void add_hydro2d_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Hydro2dArguments>();
  auto* cmd = app.add_subcommand("hydro2d",
                                 "2D added mass, damping and wave exciting forces of a cross-section (Frank close-fit, deep "
                                 "or finite water depth). Without --section, runs the bundled example midship section.");
  cmd->add_option("--case", args->case_file,
                  "TOML case file with the section, frequencies, numerics and outputs (see docs/user-guide.md); options "
                  "given on the command line override it");
  cmd->add_option("--section", args->section_file,
                  "section offsets, two columns y,z in metres (z up, z = 0 the waterline); full contour starboard WL -> "
                  "keel -> port WL, or a half-section with --symmetric");
  cmd->add_flag("--symmetric", args->symmetric, "the file is a symmetric half-section: waterline -> keel on the centreline");
  cmd->add_option("--omega", args->omega,
                  "wave frequencies START:STOP:COUNT in rad/s, both ends included (default: the case's, else 0.2:2.0:46)");
  cmd->add_option("--heading", args->heading_deg,
                  "wave heading relative to the section in degrees (90 = beam waves travelling towards +y, port)")
      ->capture_default_str();
  cmd->add_option("--panels", args->panels,
                  fmt::format("hull panels on the given contour, rounded up to even (default {} on a half-section, {} on a "
                              "full contour)",
                              geometry::default_half_section_panels, geometry::default_full_contour_panels));
  cmd->add_option("--lid-panels", args->lid_panels, "panels on the interior-waterline lid (default: panels twice the mean hull panel)");
  cmd->add_option("--rho", args->rho, "water density in kg/m^3")->capture_default_str();
  cmd->add_option("--g", args->g, "gravitational acceleration in m/s^2")->capture_default_str();
  cmd->add_option("--water-depth", args->water_depth,
                  "water depth in metres over a flat bottom, deeper than the section's keel (default: deep water)");
  cmd->add_flag("--no-lid", args->no_lid, "do not remove irregular frequencies (for comparison)");
  cmd->add_flag("--no-richardson", args->no_richardson,
                "report the single-mesh result instead of the Richardson extrapolation 2 R(N) - R(N/2)");
  cmd->add_option("--reference-point", args->reference_point, "roll axis / moment reference Y Z in metres")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--out", args->outputs,
                  "result file(s): RESULT.csv (also writes RESULT_inf.csv) and/or RESULT.nc; repeatable (default hydro2d.csv)");
  cmd->add_option("--elevation", args->elevation_points,
                  "free-surface points y (m, outside the body, comma-separated) for the radiated and diffracted wave "
                  "elevation; written to RESULT_elevation.csv")
      ->delimiter(',');
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no table");
  for (const char* name : {"--omega", "--heading", "--panels", "--lid-panels", "--rho", "--g", "--water-depth", "--no-lid", "--no-richardson",
                           "--reference-point", "--out", "--elevation"}) {
    args->given[name] = cmd->get_option(name);
  }
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_hydro2d(*args); }); });
}

}  // namespace seastrip::apps
