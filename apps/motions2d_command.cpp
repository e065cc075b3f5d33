#include "motions2d_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "command_support.hpp"
#include "hydro2d_command.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/io/motions2d_case.hpp"
#include "seastrip/io/motions2d_output.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace seastrip::apps {
namespace {

// The bundled example (identical to examples/triangle-cylinder/triangle.toml; a unit test keeps
// them equal), run when no case file is given.
constexpr const char* embedded_example_case = R"(# seastrip example: the seed thesis' triangular cylinder in regular beam waves (thesis chapter 6;
# tests/data/seed-thesis/README.md). A 45-degree V section, University of Glasgow tank model.
# Run: seastrip motions2d examples/triangle-cylinder/triangle.toml

[section]
points = [[0.1465, 0.0], [0.0, -0.1465]]   # half-section: waterline -> keel (right-angled apex)
symmetric = true

[body]
length = 1.5              # model length [m]; body values are for the whole model
# mass: default the displaced mass, 32.19 kg (the model weighed 32.15 kg)
z_g = -0.040              # centre of gravity 40 mm below the waterline (GM = 0.089 m)
roll_inertia = 0.79       # I_xx about G [kg m^2]

[waves]
amplitude = [0.01, 0.02, 0.03]   # the tested wave heights 2-6 cm
heading_deg = 90.0

[frequencies]
omega = "3.0:10.0:71"     # covers the tested 3.77-8.80 rad/s

[roll_damping]
model = "ikeda"           # wave + Kato friction + Ikeda eddy (sharp keel: see docs/theory/roll-damping.md)

[environment]
rho = 1000.0              # fresh water
g = 9.81

[output]
files = ["triangle_rao.csv", "triangle_rao.nc"]
)";

struct Motions2dArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  bool progress = false;
  bool quiet = false;
};

// Default frequencies: 60 values from k B = 0.05 to k B = 4 (long waves to waves of a quarter beam).
std::vector<double> default_frequencies(double beam, double gravity) {
  std::vector<double> omegas;
  const double low = std::sqrt(gravity * 0.05 / beam);
  const double high = std::sqrt(gravity * 4.0 / beam);
  for (int i = 0; i < 60; ++i) omegas.push_back(low + (high - low) * i / 59.0);
  return omegas;
}

void print_summary(const io::Motions2dRun& run, const std::vector<std::string>& warnings) {
  const auto& p = run.properties;
  const auto& b = run.body;
  fmt::print("seastrip motions2d — sway, heave and roll in regular waves (frequency domain, e^(+i omega t))\n");
  fmt::print("case        {}\n", run.case_source);
  fmt::print("section     {}: beam {:.4g} m, draft {:.4g} m, area {:.4g} m^2, area coefficient {:.4f}\n",
             run.section_source, p.waterline_beam, p.draft, p.area, p.area_coefficient);
  fmt::print("body        per metre: mass {:.5g} kg/m, z_G {:.4g} m, I_xx(G) {:.5g} kg m^2/m; GM {:.4g} m "
             "(inputs for {:g} m of body)\n",
             b.mass, b.centre_of_gravity.z, b.roll_inertia_about_g, run.metacentric_height, run.body_length);
  fmt::print("natural     heave {:.4g} rad/s ({:.4g} s), roll {:.4g} rad/s ({:.4g} s), undamped, with A(omega_n)\n",
             run.natural.heave, 2.0 * pi / run.natural.heave, run.natural.roll, 2.0 * pi / run.natural.roll);
  fmt::print("waves       heading {:g} deg, rho {:g} kg/m^3, g {:g} m/s^2; roll damping: {}\n", run.heading_deg,
             run.water_density, run.gravity, run.roll_damping_model);
  for (std::size_t a = 0; a < run.wave_amplitudes.size(); ++a) {
    fmt::print("\nwave amplitude {:g} m (motions of G per unit wave amplitude; roll per wave slope k zeta)\n",
               run.wave_amplitudes[a]);
    fmt::print("{:>8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>5}\n", "omega", "|sway|", "|heave|",
               "heave_deg", "roll/kz", "roll_deg", "phi_a_deg", "B44_wave", "B44_visc", "B44_total", "iter");
    for (const auto& r : run.results[a]) {
      const Eigen::Vector3cd x = motions2d::motion_of_point(r.rao, run.reference_point, run.body.centre_of_gravity);
      fmt::print("{:8.4f} {:9.4f} {:9.4f} {:9.2f} {:9.4f} {:9.2f} {:9.3f} {:9.4g} {:10.4g} {:10.4g} {:5d}\n", r.omega,
                 std::abs(x(0)), std::abs(x(1)), std::arg(x(1)) * 180.0 / pi, std::abs(x(2)) / r.wave_number,
                 std::arg(x(2)) * 180.0 / pi, r.roll_amplitude * 180.0 / pi, r.roll_damping.wave,
                 r.roll_damping.viscous(), r.roll_damping.total(), r.iterations);
    }
  }
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
}

int run_motions2d(const Motions2dArguments& args) {
  const io::Motions2dCase input =
      args.case_file.empty()
          ? io::parse_motions2d_case(embedded_example_case, "embedded example (examples/triangle-cylinder/triangle.toml)",
                                     std::filesystem::current_path())
          : io::read_motions2d_case(args.case_file);
  const std::string& source = input.source;
  IssueList issues;
  std::optional<geometry::Section> section;
  issues.collect([&] { section.emplace(input.section); });
  std::vector<double> omegas = input.omega_values;
  if (omegas.empty() && input.omega_range) {
    issues.collect([&] { omegas = parse_frequency_range(*input.omega_range, source + ": frequencies.omega"); });
  }
  const auto outputs = checked_outputs(args.outputs, input.output_files, source, "motions2d.csv", issues);
  issues.throw_if_any();

  const double rho = input.options.water_density;
  const double g = input.options.gravity;
  const double length = input.body_length;
  const auto properties = section->properties();
  std::vector<std::string> warnings;
  const motions2d::SectionBody body = io::section_body_from_case(input, *section, warnings);
  const double gm = motions2d::metacentric_height(properties, body.centre_of_gravity.z);
  if (omegas.empty()) omegas = default_frequencies(properties.waterline_beam, g);

  motions2d::MotionOptions motion;
  motion.roll_damping = input.roll_damping;
  motion.external_restoring(0, 0) = input.sway_stiffness / length;
  motion.max_iterations = input.max_iterations;
  motion.tolerance = input.tolerance;
  const bem2d::SectionSolver solver(*section, input.options);
  const auto model = motions2d::SectionMotionModel::build(*section, body, rho, g, input.options.reference_point,
                                                          input.roll_damping.bilge_radius);
  try {
    model.roll_section.validate(source + " [roll_damping]");
  } catch (const InputError& error) {
    if (input.roll_damping.kind == roll::RollDampingModel::Kind::ikeda) throw;
  }
  if (input.roll_damping.kind == roll::RollDampingModel::Kind::ikeda && input.roll_damping.eddy) {
    const auto eddy = roll::eddy_coefficient(model.roll_section);
    if (eddy.formula_coefficient <= 0.0) {
      warnings.push_back(fmt::format(
          "Ikeda's eddy formula gives C_R = {:.3g} <= 0 for this section rolling about G (H0 = {:.3g}, sigma = {:.3g}, "
          "OG/d = {:.3g}): outside the range it was fitted to, so no eddy damping is added. Sections with sharp "
          "edges still shed vortices: give roll_damping.model = \"linear-quadratic\" from a decay test if you have one",
          eddy.formula_coefficient, properties.waterline_beam / (2.0 * properties.draft), properties.area_coefficient,
          model.roll_section.roll_axis_below_waterline / properties.draft));
    }
  }

  const bool show_progress = args.progress || (!args.quiet && ::isatty(STDERR_FILENO) && omegas.size() > 20);
  const auto hydrodynamics = solver.solve_all(omegas, {input.heading_deg}, {}, [&](std::size_t done, std::size_t total) {
    if (show_progress) {
      fmt::print(stderr, "\rmotions2d: hydrodynamics {:4d}/{} frequencies", done, total);
      if (done == total) fmt::print(stderr, "\n");
    }
  });
  for (const auto& h : hydrodynamics) warnings.insert(warnings.end(), h.warnings.begin(), h.warnings.end());

  io::Motions2dRun run;
  run.case_source = source;
  run.section_source = section->source();
  run.properties = properties;
  run.body = body;
  run.body_length = length;
  run.metacentric_height = gm;
  run.natural = motions2d::natural_frequencies(solver, model, motion.external_restoring);
  run.water_density = rho;
  run.gravity = g;
  run.reference_point = input.options.reference_point;
  run.heading_deg = input.heading_deg;
  run.roll_damping_model = roll::to_string(input.roll_damping.kind);
  run.wave_amplitudes = input.wave_amplitudes;
  run.omegas = omegas;
  double largest_roll = 0.0;
  for (double amplitude : input.wave_amplitudes) {
    motion.wave_amplitude = amplitude;
    motion.validate(source);
    auto& row = run.results.emplace_back();
    for (const auto& h : hydrodynamics) {
      row.push_back(motions2d::solve_motions(h, 0, model, motion));
      largest_roll = std::max(largest_roll, row.back().roll_amplitude);
    }
  }
  if (largest_roll > 0.35) {
    warnings.push_back(fmt::format(
        "the roll amplitude reaches {:.1f} deg: linear theory (small angles, linear restoring) is doubtful above about "
        "20 deg; the time-domain solution with non-linear restoring is the better tool there",
        largest_roll * 180.0 / pi));
  }

  if (!args.quiet) {
    print_summary(run, warnings);
  } else {
    for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  }
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_motions2d_netcdf(path, run);
    } else {
      io::write_motions2d_csv(path, run);
    }
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

}  // namespace

const char* motions2d_embedded_example() { return embedded_example_case; }

void add_motions2d_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Motions2dArguments>();
  auto* cmd = app.add_subcommand(
      "motions2d",
      "Sway, heave and roll RAOs of a floating 2D section in regular waves, with Ikeda's viscous roll damping "
      "linearised at the computed roll amplitude. Without CASE, runs the bundled triangular cylinder "
      "(examples/triangle-cylinder/triangle.toml).");
  cmd->add_option("CASE", args->case_file,
                  "TOML case file: section, body, waves, frequencies, roll damping (see docs/user-guide.md)");
  cmd->add_option("--out", args->outputs,
                  "result file(s): RAO.csv and/or RAO.nc; repeatable (default: the case's output.files, else "
                  "motions2d.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no table");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_motions2d(*args); }); });
}

}  // namespace seastrip::apps
