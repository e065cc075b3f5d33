#include "simulate2d_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "command_support.hpp"
#include "seastrip/core/constants.hpp"
#include "seastrip/io/simulate2d_case.hpp"
#include "seastrip/io/simulate2d_output.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/timedomain/simulation.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::apps {
namespace {

struct Simulate2dArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  bool progress = false;
  bool quiet = false;
};

int run_simulate2d(const Simulate2dArguments& args) {
  const auto input = io::read_simulate2d_case(args.case_file);
  const auto& common = input.common;
  IssueList issues;
  std::optional<geometry::Section> section;
  issues.collect([&] { section.emplace(common.section); });
  const auto outputs = checked_outputs(args.outputs, input.output_files, args.case_file, "simulate2d.csv", issues);
  issues.throw_if_any();

  const double rho = common.options.water_density;
  const double g = common.options.gravity;
  std::vector<std::string> warnings;
  std::vector<std::string> notes;
  const motions2d::SectionBody body = io::section_body_from_case(common, *section, warnings);

  // Waves.
  std::vector<waves::WaveComponent> components;
  double period = 0.0;
  if (input.irregular) {
    const double wp = 2.0 * pi / input.tp;
    const double low = input.omega_min > 0.0 ? input.omega_min : 0.3 * wp;
    const double high = input.omega_max > 0.0 ? input.omega_max : 3.5 * wp;
    if (input.spectrum == "jonswap") {
      components = waves::discretise([&](double w) { return waves::jonswap(w, input.hs, input.tp, input.gamma); }, low,
                                     high, input.components, input.seed);
    } else {
      components = waves::discretise([&](double w) { return waves::pierson_moskowitz(w, input.hs, input.tp); }, low,
                                     high, input.components, input.seed);
    }
    period = input.tp;
  } else {
    components = {{input.amplitude, input.omega, 0.0}};
    period = 2.0 * pi / input.omega;
  }

  const bool show_progress = args.progress || (!args.quiet && ::isatty(STDERR_FILENO));
  const auto hydro = timedomain::prepare_hydrodynamics(
      *section, body.centre_of_gravity, common.options, input.heading_deg,
      input.options.engine == timedomain::RadiationEngine::state_space, {}, [&](std::size_t done, std::size_t total) {
        if (show_progress && (done % 20 == 0 || done == total)) {
          fmt::print(stderr, "\rsimulate2d: hydrodynamics {:4d}/{} frequencies", done, total);
          if (done == total) fmt::print(stderr, "\n");
        }
      });
  auto options = input.options;
  if (input.ikeda_quadratic) {
    const auto roll_section = roll::SectionParticulars::from_section(*section, body.centre_of_gravity,
                                                                      common.roll_damping.bilge_radius);
    bem2d::SolverOptions at_g = common.options;
    at_g.reference_point = body.centre_of_gravity;
    const auto model = motions2d::SectionMotionModel::build(*section, body, rho, g, body.centre_of_gravity,
                                                            common.roll_damping.bilge_radius);
    const auto natural = motions2d::natural_frequencies(bem2d::SectionSolver(*section, at_g), model, Eigen::Matrix3d::Zero());
    const auto q = timedomain::quadratic_roll_damping(common.roll_damping, roll_section, natural.roll, rho);
    options.roll_linear_damping = q.linear;
    options.roll_quadratic_damping = q.quadratic;
    notes.push_back(fmt::format("Ikeda roll damping as B1 = {:.4g} N m s/rad/m, B2 = {:.4g} N m s^2/rad^2/m (fitted at "
                                "the roll natural frequency {:.4g} rad/s)",
                                q.linear, q.quadratic, natural.roll));
  }
  timedomain::Simulator simulator(*section, body, hydro, components, options, rho, g);
  const auto series = simulator.run([&](double t, double duration) {
    if (show_progress) fmt::print(stderr, "\rsimulate2d: t = {:8.2f} / {:.2f} s", t, duration);
  });
  if (show_progress) fmt::print(stderr, "\n");

  const double skip = std::min(0.5 * simulator.duration(), std::max(options.ramp_time, 4.0 * period) + 2.0 * period);
  std::vector<io::AmplitudeRow> summary;
  if (input.irregular) {
    summary = io::irregular_statistics(series, skip);
  } else {
    const int periods = std::max(1, std::min(input.summary_periods,
                                             static_cast<int>((simulator.duration() - skip) / period)));
    summary = io::regular_statistics(series, period, periods);
  }
  if (!args.quiet) {
    fmt::print("seastrip simulate2d — Cummins equations, {} radiation, {} restoring{}\n",
               options.engine == timedomain::RadiationEngine::convolution ? "convolution" : "state-space",
               options.restoring == timedomain::RestoringModel::linear ? "linear" : "non-linear",
               options.nonlinear_froude_krylov ? ", non-linear Froude-Krylov" : "");
    fmt::print("case        {}\n", args.case_file);
    fmt::print("memory      K(t) cut-off {:.3g} s, {} BEM frequencies to {:.4g} rad/s\n", hydro.kernels.cutoff_time(),
               hydro.data.omegas.size(), hydro.data.omegas.back());
    fmt::print("time        {} steps of {:.4g} s to {:.4g} s\n", series.steps, simulator.time_step(), simulator.duration());
    // Quality of the memory: Kramers-Kronig reconstruction (and the state-space fit).
    double peak_omega = hydro.data.omegas.front(), peak = 0.0;
    for (std::size_t i = 0; i < hydro.data.omegas.size(); ++i) {
      if (hydro.data.damping[i].diagonal().maxCoeff() > peak) {
        peak = hydro.data.damping[i].diagonal().maxCoeff();
        peak_omega = hydro.data.omegas[i];
      }
    }
    for (const auto& e : hydro.kernels.kramers_kronig(hydro.data, 0.1 * peak_omega)) {
      std::string fit;
      if (hydro.has_state_space) {
        const auto& ss = hydro.state_space.entry(e.k, e.j);
        fit = fmt::format("; state space order {}, fit error {:.2f} %{}", ss.order(), 100.0 * ss.fit_error,
                          ss.stable ? "" : " UNSTABLE");
      }
      fmt::print("K{}{}         Kramers-Kronig: a rebuilt to {:.2f} %, b to {:.2f} %{}\n", e.k + 2, e.j + 2,
                 100.0 * e.added_mass, 100.0 * e.damping, fit);
    }
    for (const auto& n : notes) fmt::print("note        {}\n", n);
    fmt::print("\n{} amplitudes{}:\n", input.irregular ? "significant (mean of the highest third of the peaks)" : "steady",
               input.irregular ? fmt::format(" after {:.3g} s", skip) : fmt::format(" over the last periods of {:.4g} s", period));
    fmt::print("{:>8} {:>5} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "quantity", "unit", "positive", "negative", "mean",
               input.irregular ? "std" : "1st harm.", input.irregular ? "" : "drift/s");
    for (const auto& r : summary) {
      fmt::print("{:>8} {:>5} {:12.5g} {:12.5g} {:12.4g} {:12.5g} {:12.3g}\n", r.quantity, r.unit, r.positive,
                 r.negative, r.mean, input.irregular ? r.standard_deviation : r.first_harmonic,
                 input.irregular ? 0.0 : r.drift_velocity);
    }
  }
  warnings.insert(warnings.end(), series.warnings.begin(), series.warnings.end());
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_timeseries_netcdf(path, series, args.case_file, summary);
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
    } else {
      io::write_timeseries_csv(path, series);
      const auto summary_path = io::summary_csv_path(path);
      io::write_summary_csv(summary_path, summary);
      if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), summary_path.string());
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
