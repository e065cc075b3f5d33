// The time domain of a ship (`seastrip simulate`): from the scenario's [simulation] table to the
// simulator's waves, memory and options, then the run and its statistics.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "seastrip/core/limits.hpp"
#include "seastrip/scenario/ship.hpp"
#include "seastrip/waves/spectrum.hpp"
#include "ship_simulation_setup.hpp"

namespace seastrip::scenario {

namespace detail {

double simulation_speed(const ShipScenario& s) {
  const auto& m = *s.simulation;
  if (m.froude_number) return *m.froude_number * std::sqrt(s.environment.gravity * std::max(s.reference_length(), 0.0));
  return m.speed.value_or(s.speeds().front());
}

double set_waves(const ShipScenario& s, PreparedShipSimulation& out) {
  const auto& sim = *s.simulation;
  const double g = s.environment.gravity, depth = s.environment.water_depth;
  const double length = s.reference_length();
  if (sim.wave == WaveKind::regular) {
    const double omega =
        sim.wave_omega ? *sim.wave_omega : waves::wave_frequency(2.0 * pi / (*sim.wave_length_ratio * length), depth, g);
    out.waves.push_back({sim.wave_amplitude, omega, sim.heading_deg, 0.0});
    out.wave_description = fmt::format("regular wave amplitude {:g} m, omega {:.4g} rad/s (lambda/L {:.3g}), heading {:g} deg",
                                       sim.wave_amplitude, omega, 2.0 * pi / waves::wave_number(omega, depth, g) / length,
                                       sim.heading_deg);
    return std::abs(strip::encounter_frequency(omega, out.speed, sim.heading_deg, g, depth));
  }
  const auto seas = s.strip_sea_states();
  const auto sea = std::find_if(seas.begin(), seas.end(), [&](const auto& x) { return x.name == sim.sea_state; });
  const double wp = 2.0 * pi / sea->spectrum.peak_period;
  for (const auto& c : waves::equal_area_components(sea->spectrum, 0.3 * wp, 4.0 * wp, sim.components,
                                                    static_cast<std::uint64_t>(sim.seed))) {
    out.waves.push_back({c.amplitude, c.omega, c.heading_deg, c.phase});
  }
  out.exposure = sea->duration;
  out.wave_description = fmt::format(
      "irregular sea '{}': Hs {:g} m, Tp {:g} s, heading {:g} deg, spreading s = {:g}, {} components, seed {}", sea->name,
      sea->spectrum.significant_height, sea->spectrum.peak_period, sea->spectrum.mean_direction_deg,
      sea->spectrum.spreading_exponent, out.waves.size(), sim.seed);
  return std::abs(strip::encounter_frequency(wp, out.speed, sea->spectrum.mean_direction_deg, g, depth));
}

void set_time_options(const ShipScenario& s, double period, timedomain::ShipSimulationOptions& options) {
  const auto& sim = *s.simulation;
  {
    // The automatic time step, before anything is allocated: the run and its records must fit.
    IssueList issues;
    limits::check_run_size(issues, s.source, "simulation.", sim.duration, sim.time_step.value_or(period / 100.0), ship_bytes_per_step(s));
    issues.throw_if_any();
  }
  options.force_model = sim.force_model;
  options.engine = sim.engine;
  options.integrator = sim.integrator;
  options.diffraction_elevation = sim.diffraction_elevation;
  options.time_step = sim.time_step.value_or(period / 100.0);
  options.duration = sim.duration;
  options.ramp_time = sim.ramp_time.value_or(sim.wave == WaveKind::regular ? 3.0 * period : 5.0 * period);
  options.initial_motions(3) = sim.initial_roll_deg * pi / 180.0;
}

}  // namespace detail

namespace {

using detail::set_waves;
using detail::simulation_speed;

constexpr const char* mode_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr const char* mode_units[6] = {"m", "m", "m", "rad", "rad", "rad"};

// Viscous roll damping: Ikeda's components (with roll_damping.linear) as B1 + B2 |phi'| at the
// representative frequency; without Ikeda, roll_damping.linear alone (as the frequency domain).
void fit_roll_damping(const ShipScenario& s, const strip::ShipModel& ship, double omega_fit, PreparedShipSimulation& out) {
  if (s.roll_damping.model != strip::ShipRollDampingModel::Kind::ikeda) {
    out.options.roll_linear_damping = s.roll_damping.linear;
    return;
  }
  const auto c = strip::radiation_coefficients(ship, {omega_fit}, out.speed)[0];
  const double zg = ship.mass().centre_of_gravity.z();
  const double b44_g = c.damping(3, 3) + zg * (c.damping(3, 1) + c.damping(1, 3)) + zg * zg * c.damping(1, 1);
  const auto q = timedomain::ship_quadratic_roll_damping(ship, s.roll_damping_model(), omega_fit, out.speed, b44_g);
  out.options.roll_linear_damping = q.linear;
  out.options.roll_quadratic_damping = q.quadratic;
}

// Course keeping at speed: a yaw spring (cancelling the Munk moment, then a yaw period ten times
// the wave period) and 70 % of its critical damping, on top of the case's [external] terms.
void add_course_keeping(const ShipScenario& s, const strip::ShipModel& ship, double omega_fit, PreparedShipSimulation& out) {
  out.options.external = s.external;
  if (!s.simulation->course_keeping.value_or(out.speed > 0.0)) return;
  const auto& infinite = out.memory->infinite();
  const double inertia = ship.mass_matrix()(5, 5) + infinite.added_mass(5, 5);
  const double spring = inertia * std::pow(omega_fit / 10.0, 2);
  out.options.external.stiffness(5, 5) += std::abs(infinite.stiffness(5, 5)) + spring;
  out.options.external.damping(5, 5) += 2.0 * 0.7 * std::sqrt(spring * inertia);
}

std::string describe(const ShipScenario& s, const PreparedShipSimulation& p) {
  const auto& o = p.options;
  const double g = s.environment.gravity;
  const double length = s.hull.offsets.length_between_perpendiculars;
  return fmt::format(
      "U {:.4g} m/s (Fn {:.3f}); {}; force model {}, radiation engine {}, integrator {}; dt {:.4g} s, duration {:g} s, ramp "
      "{:.4g} s; memory {} samples of {:.4g} s; roll damping B1 {:.4g} N m s/rad, B2 {:.4g} N m s^2/rad^2",
      p.speed, p.speed / std::sqrt(g * length), p.wave_description, to_string(o.force_model), to_string(o.engine),
      to_string(o.integrator), o.time_step, o.duration, o.ramp_time, p.memory->samples(), p.memory->time_step(),
      o.roll_linear_damping, o.roll_quadratic_damping);
}

}  // namespace

PreparedShipSimulation prepare_simulation(const ShipScenario& scenario, const Progress& progress,
                                          std::shared_ptr<memory::SectionRadiationCache> sections) {
  if (scenario.hydrodynamics) return prepare_database_simulation(scenario, progress);
  scenario.validate(ShipAnalysis::simulation);
  const auto& sim = *scenario.simulation;
  PreparedShipSimulation out;
  out.case_source = scenario.source;
  out.ship = prepare_ship(scenario, true);
  const strip::ShipModel& ship = *out.ship.model;
  const double g = scenario.environment.gravity;
  const double length = scenario.hull.offsets.length_between_perpendiculars;
  out.wave = sim.wave;
  out.speed = simulation_speed(scenario);
  const double omega_fit = set_waves(scenario, out);
  if (!(omega_fit > 0.01 * std::sqrt(g / length))) {
    throw InputError({{scenario.source, 0, "simulation", "", "the encounter frequency of the waves is ~0 (they ride with the ship)"}});
  }
  // The regular wave, or the spectral peak of an irregular sea (its tail gets the panel warnings),
  // must be resolved by the stations' panels.
  if (sim.wave == WaveKind::regular) {
    detail::refuse_unresolved(scenario, "simulation.wave_omega", out.waves.front().omega, omega_fit, detail::highest_resolved_frequency(ship));
  } else {
    detail::refuse_unresolved(scenario, "simulation.sea_state", omega_fit, omega_fit, detail::highest_resolved_frequency(ship));
  }
  const double period = 2.0 * pi / omega_fit;
  auto& options = out.options;
  detail::set_time_options(scenario, period, options);
  memory::StripMemoryOptions memory_options;
  memory_options.time_step = 0.5 * options.time_step;
  memory_options.frequencies = sim.memory_frequencies;
  memory_options.window = sim.memory_window.value_or(25.0 * std::sqrt(length / g));
  memory_options.cache = std::move(sections);
  if (memory_options.window / memory_options.time_step > limits::kernel_samples) {
    throw InputError({{scenario.source, 0, "simulation.memory_window", fmt::format("{:g}", memory_options.window),
                       fmt::format("gives {:.3g} kernel samples of {:g} s; at most {:.0e}", memory_options.window / memory_options.time_step,
                                   memory_options.time_step, limits::kernel_samples)}});
  }
  out.memory = std::make_unique<memory::StripMemory>(ship, out.speed, memory_options, [&](std::size_t done, std::size_t total) {
    if (progress) progress({"radiation memory", static_cast<double>(done), static_cast<double>(total), "section solves"});
  });
  fit_roll_damping(scenario, ship, omega_fit, out);
  add_course_keeping(scenario, ship, omega_fit, out);
  if (scenario.loads) {
    out.load_cuts = scenario.loads->cuts;
    out.loads.emplace(ship, scenario.loads->distribution.value_or(strip::MassDistribution::matching(ship)), out.load_cuts);
  }
  out.representative_period = period;
  out.description = describe(scenario, out);
  out.memory_quality = fmt::format("sections' Kramers-Kronig error b {:.2f} %, a {:.2f} %", 100.0 * out.memory->section_kramers_kronig_damping(),
                                   100.0 * out.memory->section_kramers_kronig_added_mass());
  return out;
}

ShipSimulationResult simulate(const PreparedShipSimulation& prepared, const Progress& progress) {
  const auto& options = prepared.options;
  ShipSimulationResult run;
  const auto report = [&](double t, double total) {
    if (progress) progress({"time stepping", t, total, "s"});
  };
  if (prepared.rigid_body) {
    run.series = detail::database_time_series(prepared, report, run.warnings);
  } else {
    const timedomain::ShipSimulator simulator(*prepared.ship.model, *prepared.memory, prepared.waves, options,
                                              prepared.loads ? &*prepared.loads : nullptr, prepared.hydrodynamics_store.get());
    run.series = simulator.run(report);
    run.warnings = run.series.diagnostics.lines();
  }
  run.warnings.insert(run.warnings.begin(), prepared.warnings.begin(), prepared.warnings.end());
  run.case_source = prepared.case_source;
  run.description = prepared.description;
  run.load_cuts = prepared.load_cuts;
  run.wave = prepared.wave;
  run.exposure = prepared.exposure;
  // Regular waves: the last ten encounter periods (steady state); irregular: everything after the ramp.
  const double period = prepared.representative_period;
  run.statistics_from = prepared.wave == WaveKind::regular
                            ? std::max(options.ramp_time + 2.0 * period, options.duration - 10.0 * period)
                            : std::min(options.ramp_time + 2.0 * period, 0.5 * options.duration);
  run.summary = ship_simulation_summary(run.series, run.load_cuts, run.statistics_from, run.exposure);
  return run;
}

ShipSimulationResult simulate(const ShipScenario& scenario, const Progress& progress,
                              std::shared_ptr<memory::SectionRadiationCache> sections) {
  return simulate(prepare_simulation(scenario, progress, std::move(sections)), progress);
}

std::vector<ShipSimulationResult::Row> ship_simulation_summary(const timedomain::ShipTimeSeries& series,
                                                               const std::vector<strip::LoadCut>& cuts, double start,
                                                               double exposure) {
  std::vector<ShipSimulationResult::Row> rows;
  for (int m = 0; m < 6; ++m) {
    rows.push_back({mode_names[m], mode_units[m], timedomain::peak_statistics(series, m, start, exposure)});
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    std::vector<double> shear, moment;
    for (std::size_t i = 0; i < series.shear.size(); ++i) {
      shear.push_back(series.shear[i][k]);
      moment.push_back(series.moment[i][k]);
    }
    rows.push_back({cuts[k].name + "_shear", "N", timedomain::peak_statistics(series.time, shear, start, exposure)});
    rows.push_back({cuts[k].name + "_moment", "N m", timedomain::peak_statistics(series.time, moment, start, exposure)});
  }
  return rows;
}

}  // namespace seastrip::scenario
