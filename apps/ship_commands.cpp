#include "ship_commands.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "command_support.hpp"
#include "embedded_examples.hpp"
#include "hydro2d_command.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/io/atomic_file.hpp"
#include "seastrip/io/ship_case.hpp"
#include "seastrip/io/ship_setup.hpp"
#include "seastrip/io/ship_simulation_output.hpp"
#include "seastrip/io/strip_output.hpp"
#include "seastrip/strip/irregular.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::apps {
namespace {

struct ShipArguments {
  std::string case_file;
  std::vector<std::string> outputs;
  std::string heel = "0:80:17";
  bool progress = false;
  bool quiet = false;
};

using io::PreparedShip;
using io::prepare_ship;

std::vector<double> wave_frequencies(const io::ShipCase& input, double length, IssueList& issues) {
  const double g = input.options.gravity;
  std::vector<double> omegas = input.omega_values;
  std::vector<double> ratios = input.wave_length_ratios;
  issues.collect([&] {
    if (input.omega_range) omegas = parse_frequency_range(*input.omega_range, input.source + ": conditions.omega");
    if (input.wave_length_range) ratios = parse_range(*input.wave_length_range, input.source + ": conditions.wave_length_ratio", false);
  });
  if (omegas.empty() && ratios.empty()) {
    // Default: 40 wave lengths from 0.3 L to 3 L.
    for (int i = 0; i < 40; ++i) ratios.push_back(0.3 * std::pow(10.0, i / 39.0));
  }
  for (double r : ratios) {
    if (!(r > 0.0)) {
      issues.add({input.source, 0, "conditions.wave_length_ratio", fmt::format("{}", r), "must be > 0"});
      continue;
    }
    omegas.push_back(std::sqrt(g * 2.0 * pi / (r * length)));
  }
  for (double w : omegas) {
    if (!(w > 0.0)) issues.add({input.source, 0, "conditions.omega", fmt::format("{}", w), "must be > 0"});
  }
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

void print_ship(const io::ShipCase& input, const PreparedShip& ship) {
  fmt::print("case        {}\n", input.source);
  fmt::print("hull        {} ({} stations, Lpp {:g} m)\n", input.hull.title.empty() ? input.hull.source : input.hull.title,
             input.hull.stations.size(), input.hull.length_between_perpendiculars);
  fmt::print("loading     draft {:g} m at midship, trim {:g} m (by the stern +), KG {:.4g} m\n\nhydrostatics\n{}",
             input.loading.draft, input.loading.trim, ship.kg, geometry::format_hydrostatics(ship.hydrostatics));
  if (ship.model) {
    const auto& m = ship.model->mass();
    fmt::print("mass        {:.6g} kg, G = ({:.4g}, {:.4g}, {:.4g}) m from the midship waterline, radii of gyration "
               "roll {:.4g} m, pitch {:.4g} m, yaw {:.4g} m\n",
               m.mass, m.centre_of_gravity.x(), m.centre_of_gravity.y(), m.centre_of_gravity.z(), m.roll_gyradius,
               m.pitch_gyradius, m.yaw_gyradius);
    fmt::print("strip       {} immersed stations, {} panels per half-section, exciting forces by {}, transom terms {}, "
               "surge {}\n",
               ship.model->stations().size(), input.options.panels, strip::to_string(input.options.excitation),
               input.options.transom_terms ? "on" : "off", input.options.include_surge ? "included" : "excluded");
    for (const auto& w : ship.model->warnings()) fmt::print(stderr, "warning: {}\n", w);
  }
}

std::function<void(std::size_t, std::size_t)> progress_reporter(const ShipArguments& args, const char* what) {
  const bool show = args.progress || (!args.quiet && ::isatty(STDERR_FILENO));
  return [show, what](std::size_t done, std::size_t total) {
    if (!show) return;
    fmt::print(stderr, "\r{}: section hydrodynamics {:3d}/{} stations", what, done, total);
    if (done == total) fmt::print(stderr, "\n");
  };
}

int run_hydrostatics(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  std::vector<double> heels;
  issues.collect([&] { heels = parse_range(args.heel, "--heel", false); });
  const auto outputs = checked_outputs(args.outputs, {}, input.source, "gz.csv", issues);
  issues.throw_if_any();
  const PreparedShip ship = prepare_ship(input, false);
  const geometry::Hull hull(input.hull);
  const double lcg = input.lcg.value_or(ship.hydrostatics.lcb);
  const auto curve = geometry::righting_arm_curve(hull, input.loading, ship.kg, lcg, heels);
  if (!args.quiet) {
    print_ship(input, ship);
    fmt::print("\nrighting arm (free trim and sinkage, constant displacement; deck watertight)\n");
    fmt::print("{:>9} {:>10} {:>10} {:>10} {:>6}\n", "heel_deg", "GZ_m", "sinkage_m", "trim_deg", "deck");
    for (const auto& p : curve) {
      fmt::print("{:9.2f} {:10.5f} {:10.5f} {:10.5f} {:>6}\n", p.heel_deg, p.gz, p.sinkage, p.trim_deg,
                 p.deck_immersed ? "wet" : "dry");
    }
  }
  for (const auto& path : outputs) {
    if (path.extension() != ".csv") throw InputError({{"--out", 0, "output file", path.string(), "the GZ curve is written as .csv"}});
    io::write_text_file_atomically(path, [&](std::ostream& out) {
      out << "heel_deg,gz,sinkage,trim_deg,deck_immersed\n";
      for (const auto& p : curve) {
        out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{}\n", p.heel_deg, p.gz, p.sinkage, p.trim_deg, p.deck_immersed ? 1 : 0);
      }
    });
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

int run_rao(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, input.output_files, input.source, "rao.csv", issues);
  const double length = input.hull.length_between_perpendiculars;
  const auto omegas = wave_frequencies(input, length, issues);
  issues.throw_if_any();
  const PreparedShip ship = prepare_ship(input, true);
  if (!args.quiet) print_ship(input, ship);
  std::vector<strip::WaveCondition> conditions;
  for (double u : input.speeds) {
    for (double h : input.headings_deg) {
      for (double w : omegas) conditions.push_back({u, h, w});
    }
  }
  io::RaoRun run;
  run.results = strip::solve_conditions(*ship.model, conditions, input.roll_damping, input.linearisation, input.external,
                                        input.points, progress_reporter(args, "rao"));
  run.case_source = input.source;
  run.hull_title = input.hull.title;
  run.length = length;
  run.gravity = input.options.gravity;
  run.water_density = input.options.water_density;
  run.hydrostatics = ship.hydrostatics;
  run.mass = ship.model->mass();
  run.speeds = input.speeds;
  run.headings_deg = input.headings_deg;
  run.omegas = omegas;
  run.points = input.points;
  if (input.loads.present) {
    const strip::VerticalLoadModel loads(*ship.model, input.loads.distribution.value_or(strip::MassDistribution::matching(*ship.model)),
                                         input.loads.cuts);
    run.load_cuts = input.loads.cuts;
    run.loads = strip::vertical_load_raos(*ship.model, loads, run.results);
  }
  run.options_summary = fmt::format("panels {}, excitation {}, transom terms {}, surge {}, roll damping {}, {}",
                                    input.options.panels, strip::to_string(input.options.excitation),
                                    input.options.transom_terms, input.options.include_surge,
                                    input.roll_damping.kind == strip::ShipRollDampingModel::Kind::ikeda ? "ikeda" : "none",
                                    input.linearisation.wave_amplitude > 0.0
                                        ? fmt::format("iterated in waves of {:g} m", input.linearisation.wave_amplitude)
                                        : fmt::format("linearised at {:g} deg", input.linearisation.roll_amplitude * 180.0 / pi));
  std::size_t rejected = 0, warned = 0;
  const std::string* first_warning = nullptr;
  for (const auto& r : run.results) {
    if (!r.valid) {
      ++rejected;
      fmt::print(stderr, "warning: {}\n", r.message);
    } else if (!r.message.empty()) {
      if (warned++ == 0) first_warning = &r.message;
    }
  }
  if (warned > 0) {
    fmt::print(stderr, "warning: {} of {} conditions used section results with physics warnings, e.g. {}\n", warned,
               run.results.size(), *first_warning);
  }
  if (!args.quiet) {
    const std::size_t nw = omegas.size();
    for (std::size_t s = 0; s < input.speeds.size(); ++s) {
      for (std::size_t h = 0; h < input.headings_deg.size(); ++h) {
        fmt::print("\nFn {:.3f} (U {:.3g} m/s), heading {:g} deg: motions of G; pitch, roll, yaw per wave slope k zeta\n",
                   input.speeds[s] / std::sqrt(input.options.gravity * length), input.speeds[s], input.headings_deg[h]);
        fmt::print("{:>8} {:>8} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "omega", "omega_e", "lam/L", "heave",
                   "pitch/kz", "sway", "roll/kz", "yaw/kz", "surge");
        for (std::size_t w = 0; w < nw; ++w) {
          const auto& r = run.results[(s * input.headings_deg.size() + h) * nw + w];
          if (!r.valid) continue;
          const auto& x = r.motions_at_g;
          const double k = r.wave_number;
          fmt::print("{:8.4f} {:8.4f} {:7.3f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f} {:8.4f}\n", r.condition.omega,
                     r.encounter_frequency, 2.0 * pi / k / length, std::abs(x(2)), std::abs(x(4)) / k, std::abs(x(1)),
                     std::abs(x(3)) / k, std::abs(x(5)) / k, std::abs(x(0)));
        }
        // Roll damping components where the roll is largest (Ikeda, about G).
        const strip::ConditionResult* peak = nullptr;
        for (std::size_t w = 0; w < nw; ++w) {
          const auto& r = run.results[(s * input.headings_deg.size() + h) * nw + w];
          if (r.valid && std::abs(r.motions_at_g(3)) > 1e-12 &&
              (peak == nullptr || std::abs(r.motions_at_g(3)) / r.wave_number > std::abs(peak->motions_at_g(3)) / peak->wave_number)) {
            peak = &r;
          }
        }
        if (peak != nullptr && input.roll_damping.kind == strip::ShipRollDampingModel::Kind::ikeda) {
          const auto& d = peak->roll_damping;
          fmt::print("roll damping at the roll peak (omega_e {:.4f} rad/s, roll amplitude {:.3g} deg) [N m s/rad, about G]:\n"
                     "  wave (U = 0) {:.4g}, wave speed correction {:.4g}, friction {:.4g}, eddy {:.4g}, lift {:.4g}, "
                     "bilge keels {:.4g} + {:.4g}, user {:.4g}; viscous total {:.4g}\n",
                     peak->encounter_frequency, peak->roll_amplitude * 180.0 / pi, d.wave_zero_speed, d.wave_speed_correction,
                     d.friction, d.eddy, d.lift, d.bilge_keel_normal, d.bilge_keel_hull_pressure, d.user_linear, d.added());
          if (d.sections_without_eddy > 0) {
            fmt::print("  ({} stations are outside the range of Ikeda's eddy formula (bulbous, sigma > 1, or no Lewis form): no eddy part there)\n",
                       d.sections_without_eddy);
          }
        }
      }
    }
  }
  if (rejected > 0) fmt::print(stderr, "warning: {} of {} conditions rejected (see above)\n", rejected, run.results.size());
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_rao_netcdf(path, run);
    } else {
      io::write_rao_csv(path, run);
    }
    if (!args.quiet) fmt::print("wrote {}\n", path.string());
  }
  return 0;
}

int run_sea(const ShipArguments& args) {
  const auto input = io::read_ship_case(args.case_file);
  IssueList issues;
  const auto outputs = checked_outputs(args.outputs, {}, input.source, "sea.csv", issues);
  if (input.sea_states.empty()) issues.add({input.source, 0, "sea_states", "", "the case has no [[sea_states]]"});
  for (const auto& path : outputs) {
    if (path.extension() != ".csv") issues.add({"--out", 0, "output file", path.string(), "sea statistics are written as .csv"});
  }
  issues.throw_if_any();
  // The sea's own wave-frequency grid ([conditions] omega is for `rao`): 100 frequencies from 0.3
  // to 5 times the lowest and highest spectral peak frequency (the variance left out is below
  // 0.3 % for Pierson-Moskowitz and JONSWAP shapes; checked below).
  std::vector<double> omegas;
  double lo = 1e9, hi = 0.0;
  for (const auto& s : input.sea_states) {
    lo = std::min(lo, 0.3 * 2.0 * pi / s.spectrum.peak_period);
    hi = std::max(hi, 5.0 * 2.0 * pi / s.spectrum.peak_period);
  }
  for (int i = 0; i < 100; ++i) omegas.push_back(lo + (hi - lo) * i / 99.0);
  const PreparedShip ship = prepare_ship(input, true);
  if (!args.quiet) print_ship(input, ship);
  const auto results = strip::evaluate_sea_states(*ship.model, input.sea_states, omegas, input.roll_damping,
                                                  input.external, input.points, progress_reporter(args, "sea"));
  for (const auto& r : results) {
    if (std::abs(r.wave_significant_height / r.sea.spectrum.significant_height - 1.0) > 0.01) {
      fmt::print(stderr,
                 "warning: sea state '{}': the spectrum integrates to Hs {:.4g} m on the frequency grid, not {:g} m "
                 "(the JONSWAP normalisation is approximate for extreme gamma)\n",
                 r.sea.name, r.wave_significant_height, r.sea.spectrum.significant_height);
    }
  }
  if (!args.quiet) {
    for (const auto& r : results) {
      const auto& s = r.sea.spectrum;
      fmt::print("\nsea state '{}': Hs {:g} m, Tp {:.4g} s, heading {:g} deg, spreading s = {:g}, U {:.3g} m/s "
                 "(discretised Hs {:.4g} m); roll damping linearised at roll-rate sigma {:.4g} rad/s ({} solves)\n",
                 r.sea.name, s.significant_height, s.peak_period, s.mean_direction_deg, s.spreading_exponent, r.sea.speed,
                 r.wave_significant_height, r.roll_velocity_std, r.roll_iterations);
      fmt::print("{:<30} {:>8} {:>14} {:>10} {:>14}\n", "response (of G)", "unit", "significant", "Tz_s",
                 fmt::format("MPM {:g} h", r.sea.duration / 3600.0));
      for (const auto& q : r.responses) {
        fmt::print("{:<30} {:>8} {:14.5g} {:10.4g} {:14.5g}\n", q.quantity, q.unit, q.significant_amplitude(),
                   q.zero_crossing_period(), q.most_probable_maximum(r.sea.duration));
      }
    }
  }
  for (const auto& path : outputs) {
    io::write_sea_csv(path, results);
    auto spectra = path;
    spectra.replace_filename(path.stem().string() + "_spectra.csv");
    io::write_sea_spectra_csv(spectra, results);
    if (!args.quiet) fmt::print("wrote {} and {}\n", path.string(), spectra.string());
  }
  return 0;
}


int run_simulate(const ShipArguments& args) {
  // Without a case file: the built-in main example (examples/s175/simulate_irregular.toml).
  const auto input = args.case_file.empty()
                         ? io::parse_ship_case(main_example_case(), "built-in example (examples/s175/simulate_irregular.toml)",
                                               ".", {{"s175.seaway", main_example_hull()}})
                         : io::read_ship_case(args.case_file);
  const auto& sim = input.simulation;
  IssueList issues;
  if (!sim.present) issues.add({input.source, 0, "simulation", "", "the case has no [simulation] table (see docs/user-guide.md)"});
  const auto outputs = checked_outputs(args.outputs, input.output_files, input.source, "simulate.csv", issues);
  for (const auto& path : outputs) {
    if (path.extension() != ".csv" && path.extension() != ".nc") {
      issues.add({"--out", 0, "output file", path.string(), "simulate writes .csv (time series + _summary.csv) or .nc"});
    }
  }
  issues.throw_if_any();
  const PreparedShip prepared = prepare_ship(input, true);
  const strip::ShipModel& ship = *prepared.model;
  if (!args.quiet) print_ship(input, prepared);
  const bool show = args.progress || (!args.quiet && ::isatty(STDERR_FILENO));
  auto setup = io::prepare_ship_simulation(input, ship, [&](std::size_t done, std::size_t total) {
    if (!show) return;
    fmt::print(stderr, "\rsimulate: radiation memory {:3d}/{} stations", done, total);
    if (done == total) fmt::print(stderr, "\n");
  });
  const double g = input.options.gravity;
  const double length = input.hull.length_between_perpendiculars;
  const double speed = setup.speed;
  const double period = setup.representative_period;
  const double exposure = setup.exposure;
  const auto& memory = *setup.memory;
  const auto& options = setup.options;
  const auto& waves = setup.waves;
  const std::string& wave_description = setup.wave_description;
  auto& loads = setup.loads;
  const std::string description =
      fmt::format("U {:.4g} m/s (Fn {:.3f}); {}; force model {}, radiation engine {}, integrator {}; dt {:.4g} s, duration {:g} s, ramp {:.4g} s; memory {} samples "
                  "of {:.4g} s; roll damping B1 {:.4g} N m s/rad, B2 {:.4g} N m s^2/rad^2",
                  speed, speed / std::sqrt(g * length), wave_description, sim.force_model, sim.engine, sim.integrator, options.time_step,
                  options.duration, options.ramp_time, memory.samples(), memory.time_step(), options.roll_linear_damping,
                  options.roll_quadratic_damping);
  if (!args.quiet) {
    fmt::print("\nsimulate    {}\n            sections' Kramers-Kronig error b {:.2f} %, a {:.2f} %\n", description,
               100.0 * memory.section_kramers_kronig_damping(), 100.0 * memory.section_kramers_kronig_added_mass());
  }
  const timedomain::ShipSimulator simulator(ship, memory, waves, options, loads ? &*loads : nullptr);
  io::ShipSimulationRun run;
  run.series = simulator.run([&](double t, double total) {
    if (show) fmt::print(stderr, "\rsimulate: t = {:8.1f} / {:g} s", t, total);
  });
  if (show) fmt::print(stderr, "\n");
  run.case_source = input.source;
  run.description = description;
  run.load_cuts = input.loads.cuts;
  // Regular waves: the last ten encounter periods (steady state); irregular: everything after the ramp.
  run.statistics_from = sim.wave == "regular" ? std::max(options.ramp_time + 2.0 * period, options.duration - 10.0 * period)
                                              : std::min(options.ramp_time + 2.0 * period, 0.5 * options.duration);
  run.summary = io::ship_simulation_summary(run.series, run.load_cuts, run.statistics_from, exposure);
  if (!args.quiet) {
    fmt::print("\nafter t = {:.4g} s, about the mean: positive / negative amplitudes (for loads: hogging / sagging){}\n",
               run.statistics_from,
               sim.wave == "regular" ? "" : fmt::format("; extremes: most probable largest in {:g} h", exposure / 3600.0));
    fmt::print("{:<22} {:>5} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>6}\n", "quantity", "unit", "mean", "pos_mean",
               "neg_mean", "pos_max", "neg_max", sim.wave == "regular" ? "" : "pos_ext", sim.wave == "regular" ? "" : "neg_ext",
               "cycles");
    for (const auto& row : run.summary) {
      const auto& p = row.statistics;
      fmt::print("{:<22} {:>5} {:11.4g} {:11.4g} {:11.4g} {:11.4g} {:11.4g} {:>11} {:>11} {:6d}\n", row.quantity, row.unit, p.mean,
                 p.positive_mean, p.negative_mean, p.positive_max, p.negative_max,
                 sim.wave == "regular" ? "" : fmt::format("{:.4g}", p.positive_extreme),
                 sim.wave == "regular" ? "" : fmt::format("{:.4g}", p.negative_extreme), p.cycles);
    }
  }
  for (const auto& path : outputs) {
    if (path.extension() == ".nc") {
      io::write_ship_timeseries_netcdf(path, run);
      if (!args.quiet) fmt::print("wrote {}\n", path.string());
    } else {
      io::write_ship_timeseries_csv(path, run);
      const auto summary = io::ship_summary_csv_path(path);
      io::write_ship_summary_csv(summary, run);
      const auto peaks = io::ship_peaks_csv_path(path);
      io::write_ship_peaks_csv(peaks, run);
      if (!args.quiet) fmt::print("wrote {}, {} and {}\n", path.string(), summary.string(), peaks.string());
    }
  }
  return 0;
}

}  // namespace

void add_hydrostatics_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = app.add_subcommand("hydrostatics", "Hydrostatic table and GZ curve of a ship case (hull, loading).");
  cmd->add_option("CASE", args->case_file, "TOML ship case (see docs/user-guide.md)")->required();
  cmd->add_option("--heel", args->heel, "heel angles START:STOP:COUNT [deg] (default 0:80:17)");
  cmd->add_option("--out", args->outputs, "GZ curve CSV (default gz.csv)");
  cmd->add_flag("--quiet", args->quiet, "print nothing but warnings");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_hydrostatics(*args); }); });
}

void add_rao_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = app.add_subcommand(
      "rao", "Strip-theory (Salvesen-Tuck-Faltinsen) RAOs of a ship over speeds, headings and wave frequencies, with "
             "Ikeda roll damping.");
  cmd->add_option("CASE", args->case_file, "TOML ship case (see docs/user-guide.md, examples/s175/s175.toml)")->required();
  cmd->add_option("--out", args->outputs, "RAO.csv and/or RAO.nc; repeatable (default: output.files, else rao.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_rao(*args); }); });
}

void add_sea_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = app.add_subcommand(
      "sea", "Ship responses in irregular seas: significant amplitudes, zero-crossing periods and most probable maxima "
             "for the case's [[sea_states]].");
  cmd->add_option("CASE", args->case_file, "TOML ship case with [[sea_states]]")->required();
  cmd->add_option("--out", args->outputs, "statistics CSV (default sea.csv; spectra go to <name>_spectra.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_sea(*args); }); });
}

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ShipArguments>();
  auto* cmd = app.add_subcommand(
      "simulate", "Time-domain strip theory of a ship at speed (Cummins, sectional radiation memory) in regular or "
                  "irregular waves, linear or with non-linear hydrostatics and Froude-Krylov forces; [simulation] table.");
  cmd->add_option("CASE", args->case_file,
                  "TOML ship case with a [simulation] table (docs/user-guide.md); without it the built-in main example "
                  "(examples/s175/simulate_irregular.toml: S-175, Fn 0.2, irregular head seas, non-linear)");
  cmd->add_option("--out", args->outputs,
                  "time series .csv (summary in <name>_summary.csv) and/or .nc; repeatable (default: output.files, else "
                  "simulate.csv)");
  cmd->add_flag("--progress", args->progress, "show progress on stderr");
  cmd->add_flag("--quiet", args->quiet, "print no tables");
  cmd->callback([args, &exit_code]() { exit_code = run_reporting_errors([&] { return run_simulate(*args); }); });
}

}  // namespace seastrip::apps
