// The frequency-domain analyses of a section: coefficients (hydro2d) and motions (motions2d).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seastrip/core/limits.hpp"
#include "seastrip/scenario/section.hpp"

#include "seastrip/bem2d/drift.hpp"

namespace seastrip::scenario {
namespace {

// Default of `hydrodynamics`: 46 frequencies from 0.2 to 2.0 rad/s (ship-scale sections).
std::vector<double> default_hydrodynamic_frequencies() {
  std::vector<double> omegas;
  for (int i = 0; i < 46; ++i) omegas.push_back(0.2 + (2.0 - 0.2) * i / 45.0);
  return omegas;
}

// Default of `motions`: 60 frequencies from k B = 0.05 to k B = 4 (long waves to waves of a
// quarter beam), so that model and ship scales both get their resonances.
std::vector<double> default_motion_frequencies(double beam, double gravity) {
  std::vector<double> omegas;
  const double low = std::sqrt(gravity * 0.05 / beam);
  const double high = std::sqrt(gravity * 4.0 / beam);
  for (int i = 0; i < 60; ++i) omegas.push_back(low + (high - low) * i / 59.0);
  return omegas;
}

std::function<void(std::size_t, std::size_t)> frequency_progress(const Progress& progress, const char* stage) {
  if (!progress) return {};
  return [progress, stage](std::size_t done, std::size_t total) {
    progress({stage, static_cast<double>(done), static_cast<double>(total), "frequencies"});
  };
}

// Ikeda's eddy formula is fitted to ship-like sections; outside its range it gives C_R <= 0.
void warn_about_eddy_range(const SectionScenario& scenario, const motions2d::SectionMotionModel& model,
                           const geometry::SectionProperties& properties, std::vector<std::string>& warnings) {
  if (scenario.roll_damping.model != SectionRollDampingModel::ikeda || !scenario.roll_damping.eddy) return;
  const auto eddy = roll::eddy_coefficient(model.roll_section);
  if (eddy.formula_coefficient > 0.0) return;
  warnings.push_back(fmt::format(
      "Ikeda's eddy formula gives C_R = {:.3g} <= 0 for this section rolling about G (H0 = {:.3g}, sigma = {:.3g}, "
      "OG/d = {:.3g}): outside the range it was fitted to, so no eddy damping is added. Sections with sharp "
      "edges still shed vortices: give roll_damping.model = \"linear-quadratic\" from a decay test if you have one",
      eddy.formula_coefficient, properties.waterline_beam / (2.0 * properties.draft), properties.area_coefficient,
      model.roll_section.roll_axis_below_waterline / properties.draft));
}

// Frequencies whose wavelength is shorter than limits::panels_per_wavelength times the longest
// panel of the mesh (the coarse one of a Richardson pair) give no meaningful solution (the
// results go to noise and then NaN): refused, with the highest frequency the mesh supports.
void check_resolved_frequencies(const SectionScenario& scenario, const bem2d::SectionSolver& solver, const std::vector<double>& omegas) {
  const double omega_limit = solver.highest_resolved_frequency();
  std::vector<double> refused;
  for (double w : omegas) {
    if (w > omega_limit) refused.push_back(w);
  }
  if (refused.empty()) return;
  throw InputError({{scenario.source, 0, "frequencies.omega", fmt::format("{:g}{}", refused.front(), refused.size() > 1 ? fmt::format(" (and {} more)", refused.size() - 1) : ""),
                     fmt::format("a wavelength shorter than {:g} of the longest panels cannot be resolved: at most {:.4g} rad/s "
                                 "with these panels (more panels, numerics.panels, resolve higher)",
                                 limits::panels_per_wavelength, omega_limit)}});
}

}  // namespace

SectionHydrodynamicsResult hydrodynamics(const SectionScenario& scenario, const Progress& progress) {
  scenario.validate(SectionAnalysis::hydrodynamics);
  const geometry::Section section(scenario.section);
  const auto options = scenario.solver_options();
  const bem2d::SectionSolver solver(section, options);
  SectionHydrodynamicsResult run;
  run.section_source = section.source();
  run.symmetric = section.symmetric();
  run.hull_panels = static_cast<int>(solver.hull_panels().size());
  run.lid_panels = static_cast<int>(solver.lid_panels().size());
  const auto* coarse = solver.coarse_mesh_solver();
  run.coarse_hull_panels = coarse != nullptr ? static_cast<int>(coarse->hull_panels().size()) : 0;
  run.water_density = options.water_density;
  run.gravity = options.gravity;
  run.water_depth = options.water_depth;
  run.reference_point = options.reference_point;
  run.heading_deg = scenario.waves.heading_deg;
  run.properties = solver.section_properties();
  run.irregular_frequencies = solver.estimated_irregular_frequencies(3);
  run.infinite_frequency_added_mass = solver.infinite_frequency_added_mass();
  run.elevation_points_y = scenario.elevation_points_y;
  const auto omegas = scenario.omegas.empty() ? default_hydrodynamic_frequencies() : scenario.omegas;
  check_resolved_frequencies(scenario, solver, omegas);
  run.results = solver.solve_all(omegas, {run.heading_deg}, run.elevation_points_y,
                                 frequency_progress(progress, "section hydrodynamics"), bem2d::is_beam_sea_heading(run.heading_deg));
  for (const auto& r : run.results) run.warnings.insert(run.warnings.end(), r.warnings.begin(), r.warnings.end());
  return run;
}

SectionMotionsResult motions(const SectionScenario& scenario, const Progress& progress) {
  scenario.validate(SectionAnalysis::motions);
  const geometry::Section section(scenario.section);
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  const auto properties = section.properties();
  SectionMotionsResult run;
  const motions2d::SectionBody body = section_body(scenario, section, run.warnings);
  const auto options = scenario.solver_options();
  motions2d::MotionOptions motion;
  motion.roll_damping = section_roll_damping(scenario);
  motion.external_restoring(0, 0) = scenario.sway_stiffness / scenario.body->length;
  motion.max_iterations = scenario.numerics.max_iterations;
  motion.tolerance = scenario.numerics.tolerance;
  const bem2d::SectionSolver solver(section, options);
  const auto model = motions2d::SectionMotionModel::build(section, body, rho, g, options.reference_point,
                                                          motion.roll_damping.bilge_radius);
  if (motion.roll_damping.kind == roll::RollDampingModel::Kind::ikeda) {
    model.roll_section.validate(scenario.source + " [roll_damping]");
  }
  warn_about_eddy_range(scenario, model, properties, run.warnings);

  const auto omegas = scenario.omegas.empty() ? default_motion_frequencies(properties.waterline_beam, g) : scenario.omegas;
  check_resolved_frequencies(scenario, solver, omegas);
  const auto hydrodynamics = solver.solve_all(omegas, {scenario.waves.heading_deg}, {},
                                              frequency_progress(progress, "section hydrodynamics"));
  for (const auto& h : hydrodynamics) run.warnings.insert(run.warnings.end(), h.warnings.begin(), h.warnings.end());

  run.case_source = scenario.source;
  run.section_source = section.source();
  run.properties = properties;
  run.body = body;
  run.body_length = scenario.body->length;
  run.metacentric_height = motions2d::metacentric_height(properties, body.centre_of_gravity.z);
  run.natural = motions2d::natural_frequencies(solver, model, motion.external_restoring);
  run.water_density = rho;
  run.gravity = g;
  run.water_depth = scenario.environment.water_depth;
  run.reference_point = options.reference_point;
  run.heading_deg = scenario.waves.heading_deg;
  run.roll_damping_model = motion.roll_damping.kind;
  run.wave_amplitudes = scenario.waves.amplitudes.empty() ? std::vector<double>{0.01} : scenario.waves.amplitudes;
  run.omegas = omegas;
  double largest_roll = 0.0;
  for (double amplitude : run.wave_amplitudes) {
    motion.wave_amplitude = amplitude;
    motion.validate(scenario.source);
    auto& row = run.results.emplace_back();
    for (const auto& h : hydrodynamics) {
      row.push_back(motions2d::solve_motions(h, 0, model, motion));
      largest_roll = std::max(largest_roll, row.back().roll_amplitude);
    }
  }
  if (largest_roll > 0.35) {
    run.warnings.push_back(fmt::format(
        "the roll amplitude reaches {:.1f} deg: linear theory (small angles, linear restoring) is doubtful above about "
        "20 deg; the time-domain solution with non-linear restoring is the better tool there",
        largest_roll * 180.0 / pi));
  }
  return run;
}

}  // namespace seastrip::scenario
