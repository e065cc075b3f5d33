// The frequency-domain analyses of a ship: hydrostatics and GZ, RAOs, sea-state statistics.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "seastrip/core/limits.hpp"
#include "seastrip/scenario/ship.hpp"
#include "seastrip/strip/added_resistance.hpp"
#include "seastrip/strip/beam_sea_drift.hpp"
#include "ship_simulation_setup.hpp"

namespace seastrip::scenario {
namespace {

std::function<void(std::size_t, std::size_t)> section_progress(const Progress& progress, const char* stage) {
  if (!progress) return {};
  return [progress, stage](std::size_t done, std::size_t total) {
    progress({stage, static_cast<double>(done), static_cast<double>(total), "section solves"});
  };
}

std::string roll_damping_summary(const ShipScenario& s) {
  const auto& r = s.roll_damping;
  return fmt::format("panels {}, excitation {}, transom terms {}, surge {}, roll damping {}, {}", s.numerics.panels,
                     to_string(s.numerics.excitation), s.numerics.transom_terms, s.numerics.surge, to_string(r.model),
                     r.wave_amplitude > 0.0 ? fmt::format("iterated in waves of {:g} m", r.wave_amplitude)
                                            : fmt::format("linearised at {:g} deg", r.roll_amplitude_deg));
}

// Rejected conditions one warning each; the section warnings summarised in one line.
void collect_condition_warnings(ShipRaoResult& run) {
  std::size_t rejected = 0, warned = 0;
  const std::string* first_warning = nullptr;
  for (const auto& r : run.results) {
    if (!r.valid) {
      ++rejected;
      run.warnings.push_back(r.message);
    } else if (!r.message.empty() && warned++ == 0) {
      first_warning = &r.message;
    }
  }
  if (warned > 0) {
    run.warnings.push_back(fmt::format("{} of {} conditions used section results with physics warnings, e.g. {}", warned,
                                       run.results.size(), *first_warning));
  }
  if (rejected > 0) run.warnings.push_back(fmt::format("{} of {} conditions rejected (see above)", rejected, run.results.size()));
}

// The mean wave loads' formulas are deep-water results; in finite depth they are evaluated with
// the finite-depth wave number and said to be so.
std::string finite_depth_mean_load_warning(const ShipScenario& scenario) {
  return fmt::format(
      "water depth {:g} m: the added resistance and the short-wave drift loads use deep-water formulas (Gerritsma & "
      "Beukelman 1972; Faltinsen et al. 1980) with the finite-depth wave number; the beam-sea drift has the finite-depth "
      "momentum flux",
      scenario.environment.water_depth);
}

}  // namespace

PreparedShip prepare_ship(const ShipScenario& scenario, bool build_model) {
  const geometry::Hull hull = scenario.built_hull();
  const geometry::LoadingCondition loading{scenario.loading.draft, scenario.loading.trim};
  hull.check_loading(loading, scenario.source + " [loading]");
  const double rho = scenario.environment.water_density;
  const auto& l = scenario.loading;
  PreparedShip prepared;
  if (l.kg) {
    prepared.kg = *l.kg;
  } else {
    const auto h = geometry::compute_hydrostatics(hull, loading, 0.0, rho);
    prepared.kg = h.km_transverse - *l.gm;
  }
  prepared.hydrostatics = geometry::compute_hydrostatics(hull, loading, prepared.kg, rho);
  if (!build_model) return prepared;
  auto mass = strip::ShipModel::default_mass_properties(hull, loading, prepared.kg, rho);
  if (l.mass) mass.mass = *l.mass;
  if (l.lcg) mass.centre_of_gravity.x() = *l.lcg;
  if (l.roll_gyradius) mass.roll_gyradius = *l.roll_gyradius;
  if (l.pitch_gyradius) mass.pitch_gyradius = *l.pitch_gyradius;
  if (l.yaw_gyradius) mass.yaw_gyradius = *l.yaw_gyradius;
  prepared.model.emplace(hull, loading, mass, scenario.strip_options());
  return prepared;
}

ShipHydrostaticsResult hydrostatics(const ShipScenario& scenario, std::vector<double> heels_deg) {
  scenario.validate(ShipAnalysis::hydrostatics);
  if (heels_deg.empty()) {
    for (int i = 0; i <= 16; ++i) heels_deg.push_back(5.0 * i);
  }
  ShipHydrostaticsResult result;
  result.ship = prepare_ship(scenario, false);
  const double lcg = scenario.loading.lcg.value_or(result.ship.hydrostatics.lcb);
  result.righting_arms = geometry::righting_arm_curve(scenario.built_hull(), {scenario.loading.draft, scenario.loading.trim},
                                                      result.ship.kg, lcg, heels_deg);
  return result;
}

namespace detail {

double highest_resolved_frequency(const strip::ShipModel& ship) {
  double limit = std::numeric_limits<double>::infinity();
  for (const auto& station : ship.stations()) limit = std::min(limit, station.solver->highest_resolved_frequency());
  return limit;
}

void refuse_unresolved(const ShipScenario& scenario, const std::string& key, double value, double encounter_frequency, double limit) {
  if (std::abs(encounter_frequency) <= limit) return;
  throw InputError({{scenario.source, 0, key, fmt::format("{:g}", value),
                     fmt::format("gives the encounter frequency {:.4g} rad/s, above {:.4g} rad/s where a wavelength spans {:g} "
                                 "of the stations' longest panel: refused (more panels, numerics.panels, resolve higher)",
                                 std::abs(encounter_frequency), limit, limits::panels_per_wavelength)}});
}

double peak_encounter_frequency(const ShipScenario& scenario, double peak_period, double speed) {
  const double peak = 2.0 * pi / peak_period;
  return peak + waves::wave_number(peak, scenario.environment.water_depth, scenario.environment.gravity) * speed;
}

}  // namespace detail

ShipRaoResult raos(const ShipScenario& scenario, const Progress& progress, const RaoOptions& options) {
  if (scenario.hydrodynamics) {
    if (options.hull_panel_pressures) {
      throw InputError({{scenario.source, 0, "hull pressures", "", "the hull pressures need the strips; a database has none"}});
    }
    return database_raos(scenario);
  }
  scenario.validate(ShipAnalysis::raos);
  ShipRaoResult run;
  run.ship = prepare_ship(scenario, true);
  const strip::ShipModel& ship = *run.ship.model;
  run.speeds = scenario.speeds();
  run.headings_deg = scenario.headings_deg();
  run.omegas = scenario.wave_frequencies();
  std::vector<strip::WaveCondition> conditions;
  for (double u : run.speeds) {
    for (double h : run.headings_deg) {
      for (double w : run.omegas) conditions.push_back({u, h, w});
    }
  }
  const double resolved = detail::highest_resolved_frequency(ship);
  for (const auto& c : conditions) {
    detail::refuse_unresolved(scenario, "conditions.omega", c.omega,
                              strip::encounter_frequency(c.omega, c.speed, c.heading_deg, scenario.environment.gravity,
                                                         scenario.environment.water_depth),
                              resolved);
  }
  const bool pressures = !scenario.pressure_points.empty() || options.hull_panel_pressures;
  // Placed before the solve, so that a point off the hull is refused before the work.
  if (pressures) run.pressure_locations = strip::locate_pressure_points(ship, scenario.pressure_points, scenario.source);
  run.results = strip::solve_conditions(ship, conditions, scenario.roll_damping_model(), scenario.roll_linearisation(),
                                        scenario.external, scenario.points, section_progress(progress, "section hydrodynamics"),
                                        {.hull_pressures = pressures}, options.hydrodynamics_store.get());
  run.case_source = scenario.source;
  run.hull_title = scenario.hull.offsets.title;
  run.length = scenario.hull.offsets.length_between_perpendiculars;
  run.gravity = scenario.environment.gravity;
  run.water_depth = scenario.environment.water_depth;
  run.water_density = scenario.environment.water_density;
  if (scenario.environment.finite_depth()) run.warnings.push_back(finite_depth_mean_load_warning(scenario));
  run.mass = ship.mass();
  run.mass_matrix = ship.mass_matrix();
  run.restoring = ship.restoring();
  run.infinite_added_mass = strip::infinite_frequency_terms(ship, 0.0).added_mass;
  if (ship.options().include_surge) (*run.infinite_added_mass)(0, 0) += ship.options().surge_added_mass_fraction * run.mass.mass;
  run.hydrodynamics_source = "strip theory (Salvesen-Tuck-Faltinsen)";
  run.points = scenario.points;
  if (scenario.loads) {
    const strip::VerticalLoadModel loads(ship, scenario.loads->distribution.value_or(strip::MassDistribution::matching(ship)),
                                         scenario.loads->cuts);
    run.load_cuts = scenario.loads->cuts;
    run.loads = strip::vertical_load_raos(ship, loads, run.results);
  }
  for (const auto& r : run.results) {
    const auto loads = strip::mean_wave_loads(ship, r);
    run.added_resistance.push_back(loads.added_resistance);
    run.added_resistance_reflection.push_back(loads.added_resistance_reflection);
    run.added_resistance_coefficient.push_back(strip::added_resistance_coefficient(ship, loads.added_resistance));
    run.drift_sway_reflection.push_back(loads.reflection.sway);
    run.drift_yaw_reflection.push_back(loads.reflection.yaw);
  }
  for (const auto& drift : strip::beam_sea_drift(ship, run.results)) {
    run.drift_sway_beam_sea.push_back(drift ? drift->sway : std::numeric_limits<double>::quiet_NaN());
    run.drift_yaw_beam_sea.push_back(drift ? drift->yaw : std::numeric_limits<double>::quiet_NaN());
  }
  run.pressure_points = scenario.pressure_points;
  if (pressures) {
    run.pressures = strip::hull_pressure_transfer(ship, run.results, run.pressure_locations, options.hull_panel_pressures);
    for (auto& r : run.results) r.section_hull_pressures.clear();  // kept in run.pressures, in the ship's terms
  }
  run.options_summary = roll_damping_summary(scenario);
  collect_condition_warnings(run);
  return run;
}

SeaStatisticsResult sea_statistics(const ShipScenario& scenario, const Progress& progress, const SeaStatisticsOptions& options) {
  scenario.validate(ShipAnalysis::sea_statistics);
  const auto seas = scenario.strip_sea_states();
  // The sea's own wave-frequency grid ([conditions] omega is for `raos`): 100 frequencies from 0.3
  // to 5 times the lowest and highest spectral peak frequency (the variance left out is below
  // 0.3 % for Pierson-Moskowitz and JONSWAP shapes; checked below).
  SeaStatisticsResult result;
  double lo = 1e9, hi = 0.0;
  for (const auto& s : seas) {
    lo = std::min(lo, 0.3 * 2.0 * pi / s.spectrum.peak_period);
    hi = std::max(hi, 5.0 * 2.0 * pi / s.spectrum.peak_period);
  }
  for (int i = 0; i < 100; ++i) result.omegas.push_back(lo + (hi - lo) * i / 99.0);
  result.ship = prepare_ship(scenario, true);
  // A sea whose spectral peak the stations cannot resolve is refused (its tail beyond the limit
  // carries little variance and gets the panel-size warnings). Every direction of a spread sea is
  // evaluated: |omega_e| is bounded by head seas, omega + k U.
  const double resolved = detail::highest_resolved_frequency(*result.ship.model);
  for (std::size_t i = 0; i < seas.size(); ++i) {
    detail::refuse_unresolved(scenario, fmt::format("sea_states[{}].tp", i + 1), seas[i].spectrum.peak_period,
                              detail::peak_encounter_frequency(scenario, seas[i].spectrum.peak_period, seas[i].speed), resolved);
  }
  const auto hydrodynamics = strip::compute_sea_hydrodynamics(*result.ship.model, seas, result.omegas,
                                                              section_progress(progress, "section hydrodynamics"),
                                                              options.hydrodynamics_store.get());
  result.results = strip::evaluate_sea_states(*result.ship.model, seas, hydrodynamics, scenario.roll_damping_model(), scenario.external,
                                              scenario.points);
  if (scenario.environment.finite_depth()) result.warnings.push_back(finite_depth_mean_load_warning(scenario));
  for (const auto& r : result.results) {
    if (std::abs(r.wave_significant_height / r.sea.spectrum.significant_height - 1.0) > 0.01) {
      result.warnings.push_back(fmt::format(
          "sea state '{}': the spectrum integrates to Hs {:.4g} m on the frequency grid, not {:g} m "
          "(the JONSWAP normalisation is approximate for extreme gamma)",
          r.sea.name, r.wave_significant_height, r.sea.spectrum.significant_height));
    }
  }
  return result;
}

}  // namespace seastrip::scenario
