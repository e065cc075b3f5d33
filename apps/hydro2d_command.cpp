#include "hydro2d_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "command_support.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/parse.hpp"
#include "seastrip/io/hydro2d_case.hpp"
#include "seastrip/io/hydro2d_output.hpp"
#include "seastrip/io/section_csv.hpp"

namespace seastrip::apps {
namespace {

// The bundled example (identical to examples/sections/midship.csv; a unit test keeps them equal).
constexpr const char* embedded_example_section = R"(# seastrip example: midship section of a 20 m beam, 8 m draught cargo ship
# half-section (port half-breadths), waterline -> keel; bilge radius 2.5 m
y,z
10.000000,0.000000
10.000000,-2.000000
10.000000,-4.000000
10.000000,-5.500000
9.969221,-5.891086
9.877641,-6.272542
9.727516,-6.634976
9.522542,-6.969463
9.267767,-7.267767
8.969463,-7.522542
8.634976,-7.727516
8.272542,-7.877641
7.891086,-7.969221
7.500000,-8.000000
5.000000,-8.000000
2.500000,-8.000000
0.000000,-8.000000
)";

struct Hydro2dArguments {
  std::string case_file;
  std::string section_file;
  bool symmetric = false;
  std::string omega = "0.2:2.0:46";
  double heading_deg = 90.0;
  int panels = 0;
  int lid_panels = 0;
  double rho = default_water_density;
  double g = default_gravity;
  bool no_lid = false;
  bool no_richardson = false;
  std::vector<double> reference_point{0.0, 0.0};
  std::vector<std::string> outputs;
  std::vector<double> elevation_points;
  bool progress = false;
  bool quiet = false;
  /// Options the user gave explicitly (they override the case file).
  std::map<std::string, const CLI::Option*> given;
  [[nodiscard]] bool explicitly(const std::string& name) const {
    const auto it = given.find(name);
    return it != given.end() && it->second->count() > 0;
  }
};

void print_summary(const io::Hydro2dRun& run, const bem2d::SectionSolver& solver) {
  const auto& p = run.properties;
  fmt::print("seastrip hydro2d — Frank close-fit, deep water (per unit length, e^(+i omega t))\n");
  fmt::print("section     {}{}\n", run.section_source, run.symmetric ? " (symmetric half-section)" : " (full contour)");
  fmt::print("            beam {:.4g} m, draft {:.4g} m, area {:.4g} m^2, area coefficient {:.4f}, "
             "centroid z {:.4g} m\n",
             p.waterline_beam, p.draft, p.area, p.area_coefficient, p.centroid_z);
  const auto* coarse = solver.coarse_mesh_solver();
  fmt::print("panels      {} hull{}, {}; {}\n", run.hull_panels, run.symmetric ? " (half)" : "",
             run.lid_panels > 0 ? fmt::format("{} lid (irregular frequencies removed)", run.lid_panels)
                                : std::string("no lid (irregular frequencies NOT removed)"),
             coarse != nullptr ? fmt::format("Richardson extrapolation with the {}-panel mesh", coarse->hull_panels().size())
                               : std::string("no Richardson extrapolation"));
  fmt::print("reference   roll and moments about (y, z) = ({:g}, {:g}) m; rho = {:g} kg/m^3, g = {:g} m/s^2; "
             "heading {:g} deg\n",
             run.reference_point.y, run.reference_point.z, run.water_density, run.gravity, run.heading_deg);
  std::string irregular;
  for (double w : run.irregular_frequencies) irregular += fmt::format(" {:.4g}", w);
  fmt::print("irregular   estimated irregular frequencies (rad/s):{}{}\n", irregular,
             run.lid_panels > 0 ? " (suppressed by the lid)" : "");
  const auto& a = run.infinite_frequency_added_mass;
  fmt::print("a_inf       a22 = {:.6g}  a33 = {:.6g}  a44 = {:.6g}  a24 = {:.6g}  a23 = {:.6g}  a34 = {:.6g}\n",
             a(0, 0), a(1, 1), a(2, 2), a(0, 2), a(0, 1), a(1, 2));
  fmt::print("\n{:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "omega", "a22", "b22",
             "a33", "b33", "a44", "b44", "|F2|", "|F3|", "|F4|");
  for (const auto& r : run.results) {
    const auto& f = r.excitation.front().total;
    fmt::print("{:8.4f} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e} {:11.4e}\n", r.omega,
               r.added_mass(0, 0), r.damping(0, 0), r.added_mass(1, 1), r.damping(1, 1), r.added_mass(2, 2),
               r.damping(2, 2), std::abs(f(0)), std::abs(f(1)), std::abs(f(2)));
  }
}

int run_hydro2d(const Hydro2dArguments& args) {
  IssueList issues;
  // A case file supplies defaults; options given on the command line override it.
  std::optional<io::Hydro2dCase> case_file;
  if (!args.case_file.empty()) {
    try {
      case_file = io::read_hydro2d_case(args.case_file);
    } catch (const InputError& error) {
      for (const auto& issue : error.issues()) issues.add(issue);
    }
  }
  const bool from_case = case_file.has_value();

  std::vector<double> omegas;
  try {
    if (from_case && !args.explicitly("--omega") && !case_file->omega_values.empty()) {
      omegas = case_file->omega_values;
    } else if (from_case && !args.explicitly("--omega") && case_file->omega_range) {
      omegas = parse_frequency_range(*case_file->omega_range, args.case_file + ": frequencies.omega");
    } else {
      omegas = parse_frequency_range(args.omega, "--omega");
    }
  } catch (const InputError& error) {
    for (const auto& issue : error.issues()) issues.add(issue);
  }
  double heading_deg = args.heading_deg;
  if (from_case && !args.explicitly("--heading") && case_file->heading_deg) heading_deg = *case_file->heading_deg;
  if (!std::isfinite(heading_deg)) {
    issues.add({"--heading", 0, "DEG", fmt::format("{}", heading_deg), "heading must be finite"});
  }
  std::vector<std::string> output_names = args.outputs;
  if (from_case && !args.explicitly("--out")) output_names = case_file->output_files;
  std::vector<std::filesystem::path> outputs;
  for (const auto& out : output_names) {
    const auto extension = std::filesystem::path(out).extension().string();
    if (extension != ".csv" && extension != ".nc") {
      issues.add({"--out", 0, "RESULT", out, "output files must end in .csv or .nc"});
    }
    outputs.emplace_back(out);
  }
  if (outputs.empty()) outputs.emplace_back("hydro2d.csv");
  std::vector<double> elevation_points = args.elevation_points;
  if (from_case && !args.explicitly("--elevation")) elevation_points = case_file->elevation_points_y;

  bem2d::SolverOptions options = from_case ? case_file->options : bem2d::SolverOptions{};
  if (!from_case || args.explicitly("--panels")) options.panelling.panel_count = args.panels;
  if (!from_case || args.explicitly("--lid-panels")) options.lid_panel_count = args.lid_panels;
  if (!from_case || args.explicitly("--rho")) options.water_density = args.rho;
  if (!from_case || args.explicitly("--g")) options.gravity = args.g;
  if (!from_case || args.explicitly("--no-lid")) options.remove_irregular_frequencies = !args.no_lid;
  if (!from_case || args.explicitly("--no-richardson")) options.richardson_extrapolation = !args.no_richardson;
  if (!from_case || args.explicitly("--reference-point")) {
    options.reference_point = {args.reference_point[0], args.reference_point[1]};
  }
  try {
    options.validate("command line");
  } catch (const InputError& error) {
    for (const auto& issue : error.issues()) issues.add(issue);
  }

  geometry::SectionInput input;
  bool have_section = false;
  try {
    if (!args.section_file.empty()) {
      input = io::read_section_csv(args.section_file, args.symmetric);
      have_section = true;
    } else if (from_case) {
      input = case_file->section;
      have_section = true;
    } else if (args.case_file.empty()) {
      input = io::parse_section_csv(embedded_example_section, "embedded example (examples/sections/midship.csv)", true);
      have_section = true;
    }
  } catch (const InputError& error) {
    for (const auto& issue : error.issues()) issues.add(issue);
  }
  std::optional<geometry::Section> section;
  if (have_section) {
    try {
      section.emplace(input);
    } catch (const InputError& error) {
      for (const auto& issue : error.issues()) issues.add(issue);
    }
  }
  issues.throw_if_any();

  const bem2d::SectionSolver solver(*section, options);
  io::Hydro2dRun run;
  run.section_source = section->source();
  run.symmetric = section->symmetric();
  run.hull_panels = static_cast<int>(solver.hull_panels().size());
  run.lid_panels = static_cast<int>(solver.lid_panels().size());
  run.water_density = options.water_density;
  run.gravity = options.gravity;
  run.reference_point = options.reference_point;
  run.heading_deg = heading_deg;
  run.properties = solver.section_properties();
  run.irregular_frequencies = solver.estimated_irregular_frequencies(3);
  run.infinite_frequency_added_mass = solver.infinite_frequency_added_mass();
  const bool show_progress = args.progress || (!args.quiet && ::isatty(STDERR_FILENO) && omegas.size() > 20);
  run.elevation_points_y = elevation_points;
  run.results = solver.solve_all(omegas, {heading_deg}, elevation_points, [&](std::size_t done, std::size_t total) {
    if (show_progress) {
      fmt::print(stderr, "\rhydro2d: {:4d}/{} frequencies", done, total);
      if (done == total) fmt::print(stderr, "\n");
    }
  });

  if (!args.quiet) print_summary(run, solver);
  std::vector<std::string> warnings;
  for (const auto& r : run.results) warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);

  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_hydro2d_netcdf(path, run);
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
    } else {
      io::write_hydro2d_csv(path, run);
      const auto infinite = io::infinite_frequency_csv_path(path);
      io::write_hydro2d_infinite_csv(infinite, run);
      if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), infinite.string());
      if (!run.elevation_points_y.empty()) {
        const auto elevation = io::elevation_csv_path(path);
        io::write_hydro2d_elevation_csv(elevation, run);
        if (!args.quiet) fmt::print("wrote {}\n", elevation.string());
      }
    }
  }
  return 0;
}

}  // namespace

std::vector<double> parse_frequency_range(const std::string& text, const std::string& option) {
  return parse_range(text, option, true);
}

std::vector<double> parse_range(const std::string& text, const std::string& option, bool frequencies) {
  IssueList issues;
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? std::string::npos : text.find(':', first + 1);
  if (first == std::string::npos || second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    throw InputError({{option, 0, "START:STOP:COUNT", text, "expected three fields START:STOP:COUNT, e.g. 0.2:2.0:46"}});
  }
  const std::string start_text = text.substr(0, first);
  const std::string stop_text = text.substr(first + 1, second - first - 1);
  const std::string count_text = text.substr(second + 1);
  double start = 0.0;
  double stop = 0.0;
  long count = 0;
  const bool start_ok = parse_number(start_text, start) && std::isfinite(start);
  const bool stop_ok = parse_number(stop_text, stop) && std::isfinite(stop);
  const auto [ptr, error] = std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
  const bool count_ok = !count_text.empty() && error == std::errc() && ptr == count_text.data() + count_text.size();
  if (!start_ok) issues.add({option, 0, "START", start_text, "not a number"});
  if (!stop_ok) issues.add({option, 0, "STOP", stop_text, "not a number"});
  if (!count_ok) issues.add({option, 0, "COUNT", count_text, "not an integer"});
  if (frequencies && start_ok && !(start > 0.0)) issues.add({option, 0, "START", start_text, "frequencies must be > 0 rad/s"});
  if (frequencies && stop_ok && !(stop > 0.0)) issues.add({option, 0, "STOP", stop_text, "frequencies must be > 0 rad/s"});
  if (count_ok && count < 1) issues.add({option, 0, "COUNT", count_text, "COUNT must be >= 1"});
  if (count_ok && count > 100000) issues.add({option, 0, "COUNT", count_text, "COUNT must be <= 100000"});
  if (start_ok && stop_ok && count_ok && count > 1 && stop < start) {
    issues.add({option, 0, "STOP", stop_text, "STOP must be >= START"});
  }
  issues.throw_if_any();
  std::vector<double> omegas;
  for (long k = 0; k < count; ++k) {
    omegas.push_back(count == 1 ? start : start + (stop - start) * static_cast<double>(k) / static_cast<double>(count - 1));
  }
  return omegas;
}

void add_hydro2d_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Hydro2dArguments>();
  auto* cmd = app.add_subcommand(
      "hydro2d",
      "2D added mass, damping and wave exciting forces of a cross-section (Frank close-fit, deep water). "
      "Without --section, runs the bundled example midship section.");
  cmd->add_option("--case", args->case_file,
                  "TOML case file with the section, frequencies, numerics and outputs (see docs/user-guide.md); "
                  "options given on the command line override it");
  cmd->add_option("--section", args->section_file,
                  "section offsets, two columns y,z in metres (z up, z = 0 the waterline); full contour "
                  "starboard WL -> keel -> port WL, or a half-section with --symmetric");
  cmd->add_flag("--symmetric", args->symmetric, "the file is a symmetric half-section: waterline -> keel on the centreline");
  cmd->add_option("--omega", args->omega, "wave frequencies START:STOP:COUNT in rad/s, both ends included")
      ->capture_default_str();
  cmd->add_option("--heading", args->heading_deg, "wave heading relative to the section in degrees (90 = beam "
                                                  "waves travelling towards +y, port)")
      ->capture_default_str();
  cmd->add_option("--panels", args->panels,
                  fmt::format("hull panels on the given contour, rounded up to even (default {} on a half-section, {} on a "
                              "full contour)",
                              geometry::default_half_section_panels, geometry::default_full_contour_panels));
  cmd->add_option("--lid-panels", args->lid_panels,
                  "panels on the interior-waterline lid (default: panels twice the mean hull panel)");
  cmd->add_option("--rho", args->rho, "water density in kg/m^3")->capture_default_str();
  cmd->add_option("--g", args->g, "gravitational acceleration in m/s^2")->capture_default_str();
  cmd->add_flag("--no-lid", args->no_lid, "do not remove irregular frequencies (for comparison)");
  cmd->add_flag("--no-richardson", args->no_richardson,
                "report the single-mesh result instead of the Richardson extrapolation 2 R(N) - R(N/2)");
  cmd->add_option("--reference-point", args->reference_point, "roll axis / moment reference Y Z in metres")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--out", args->outputs,
                  "result file(s): RESULT.csv (also writes RESULT_inf.csv) and/or RESULT.nc; repeatable (default hydro2d.csv)");
  cmd->add_option("--elevation", args->elevation_points,
                  "free-surface points y (m, outside the body, comma-separated) for the radiated and diffracted "
                  "wave elevation; written to RESULT_elevation.csv")
      ->delimiter(',');
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no table");
  for (const char* name : {"--omega", "--heading", "--panels", "--lid-panels", "--rho", "--g", "--no-lid", "--no-richardson",
                           "--reference-point", "--out", "--elevation"}) {
    args->given[name] = cmd->get_option(name);
  }
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_hydro2d(*args); }); });
}

}  // namespace seastrip::apps
