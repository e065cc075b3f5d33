// `raos` on a hydrodynamic database ([hydrodynamics]): the 6-DOF equations of motion with A, B
// and X from a 3D panel code (or seastrip's own export) instead of the strips.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "seastrip/scenario/ship.hpp"

namespace seastrip::scenario {
namespace {

// G from a rigid-body mass matrix about O: M(0,4) = m z_G, M(0,5) = -m y_G, M(1,5) = m x_G
// (Fossen 2011, eq. 3.44).
strip::Vector3 centre_of_gravity_of(const strip::Matrix6& m) {
  const double mass = m(0, 0);
  return {m(1, 5) / mass, -m(0, 5) / mass, m(0, 4) / mass};
}

// The mass properties reported for a body: mass, G and the radii of gyration of the diagonal of
// the inertia about G.
strip::MassProperties mass_properties_of(const strip::MotionEquations& e) {
  strip::MassProperties p;
  p.mass = e.mass_matrix(0, 0);
  p.centre_of_gravity = e.centre_of_gravity;
  const strip::Vector3& r = e.centre_of_gravity;
  Eigen::Matrix3d skew;
  skew << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  const Eigen::Matrix3d about_g = e.mass_matrix.bottomRightCorner<3, 3>() + p.mass * skew * skew;
  const auto gyradius = [&](int i) { return about_g(i, i) > 0.0 ? std::sqrt(about_g(i, i) / p.mass) : 0.0; };
  p.roll_gyradius = gyradius(0);
  p.pitch_gyradius = gyradius(1);
  p.yaw_gyradius = gyradius(2);
  return p;
}

// The heave, roll and pitch restoring of the hull and of the database should agree (the same
// body); a difference usually means another loading or another reference point.
void compare_restoring(const strip::Matrix6& hull, const strip::Matrix6& database, std::vector<std::string>& warnings) {
  const char* names[] = {"", "", "C33", "C44", "C55", ""};
  for (int k = 2; k <= 4; ++k) {
    const double scale = std::max(std::abs(hull(k, k)), std::abs(database(k, k)));
    if (scale > 0.0 && std::abs(hull(k, k) - database(k, k)) > 0.02 * scale) {
      warnings.push_back(fmt::format("the hull's {} = {:.5g} differs from the database's {:.5g} by more than 2 % (another "
                                     "loading or reference point?); the equations use the hull's",
                                     names[k], hull(k, k), database(k, k)));
    }
  }
}

// The frequencies and headings of `run` the database does not cover, as one issue each.
void check_coverage(const ShipScenario& s, const hydrodb::HydrodynamicDatabase& d, const ShipRaoResult& run) {
  IssueList issues;
  std::vector<std::string> omegas, headings;
  for (double w : run.omegas) {
    if (!hydrodb::covers(d, w, d.headings_deg.front())) omegas.push_back(fmt::format("{:g}", w));
  }
  for (double h : run.headings_deg) {
    if (!hydrodb::covers(d, d.omegas.front(), h)) headings.push_back(fmt::format("{:g}", h));
  }
  if (!omegas.empty()) {
    issues.add({s.source, 0, "conditions.omega", fmt::format("{}", fmt::join(omegas, ", ")),
                fmt::format("outside the database's frequencies, {:g} to {:g} rad/s (it is not extrapolated)", d.omegas.front(),
                            d.omegas.back())});
  }
  if (!headings.empty()) {
    issues.add({s.source, 0, "conditions.headings_deg", fmt::format("{}", fmt::join(headings, ", ")),
                fmt::format("outside the database's headings, {:g} to {:g} deg", d.headings_deg.front(), d.headings_deg.back())});
  }
  issues.throw_if_any();
}

void environment_warnings(const ShipScenario& s, const hydrodb::HydrodynamicDatabase& d, std::vector<std::string>& warnings) {
  const auto& e = s.environment;
  if (std::abs(d.water_density - e.water_density) > 1e-9 * e.water_density || std::abs(d.gravity - e.gravity) > 1e-9 * e.gravity) {
    warnings.push_back(fmt::format("the database was made with rho = {:g} kg/m^3, g = {:g} m/s^2, the case's [environment] has "
                                   "{:g}, {:g}: the coefficients are used as they are, the hull's hydrostatics and the wave "
                                   "numbers take the case's",
                                   d.water_density, d.gravity, e.water_density, e.gravity));
  }
  if (std::isfinite(d.water_depth)) {
    warnings.push_back(fmt::format("the database is for a water depth of {:g} m; seastrip's incident wave is deep water (wave "
                                   "numbers, points' relative motion, rotations per wave slope)",
                                   d.water_depth));
  }
}

}  // namespace

strip::MotionEquations database_motion_equations(const ShipScenario& s, const PreparedShip* ship, std::vector<std::string>& warnings) {
  const auto& d = *s.database();
  if (ship != nullptr && ship->model) {
    auto e = strip::motion_equations(*ship->model, s.roll_damping_model());
    if (d.hydrostatic_stiffness) compare_restoring(e.restoring, *d.hydrostatic_stiffness, warnings);
    return e;
  }
  strip::MotionEquations e;
  if (s.body) {
    e.mass_matrix = s.body->mass_matrix();
    e.centre_of_gravity = s.body->centre_of_gravity;
  } else {
    e.mass_matrix = *d.inertia_matrix;
    e.centre_of_gravity = centre_of_gravity_of(e.mass_matrix);
  }
  e.restoring = *d.hydrostatic_stiffness;
  e.include_surge = s.numerics.surge;
  if (s.roll_damping.model == strip::ShipRollDampingModel::Kind::ikeda) {
    warnings.push_back("no hull: Ikeda's viscous roll damping needs one; the roll damping is the database's potential B44 "
                       "plus roll_damping.linear (set roll_damping.model = \"none\" to silence this)");
  }
  e.roll_damping = [linear = s.roll_damping.linear](double, double, double, double) {
    strip::ShipRollDamping viscous;
    viscous.user_linear = linear;
    return viscous;
  };
  return e;
}

ShipRaoResult database_raos(const ShipScenario& scenario) {
  scenario.validate(ShipAnalysis::raos);
  const auto& d = *scenario.database();
  ShipRaoResult run;
  if (scenario.has_hull()) run.ship = prepare_ship(scenario, true);
  const auto equations = database_motion_equations(scenario, scenario.has_hull() ? &run.ship : nullptr, run.warnings);
  environment_warnings(scenario, d, run.warnings);
  run.speeds = {0.0};
  run.headings_deg = scenario.headings_deg();
  run.omegas = scenario.wave_frequencies();
  check_coverage(scenario, d, run);
  const double g = scenario.environment.gravity;
  for (double h : run.headings_deg) {
    for (double w : run.omegas) {
      strip::ConditionResult r;
      r.condition = {0.0, h, w};
      r.wave_number = w * w / g;
      r.encounter_frequency = w;
      const auto c = hydrodb::interpolate(d, w, h);
      r.added_mass = c.added_mass;
      r.damping = c.damping;
      r.excitation = c.excitation;
      r.froude_krylov = c.froude_krylov;
      r.diffraction = c.diffraction;
      r.diffraction_haskind = c.diffraction;
      run.results.push_back(std::move(r));
    }
  }
  strip::solve_motions(equations, run.results, scenario.roll_linearisation(), scenario.external, scenario.points);
  run.case_source = scenario.source;
  run.hull_title = scenario.has_hull() ? scenario.hull.offsets.title : "body of the database";
  run.length = scenario.reference_length();
  run.gravity = g;
  run.water_density = scenario.environment.water_density;
  run.mass = mass_properties_of(equations);
  run.mass_matrix = equations.mass_matrix;
  run.restoring = equations.restoring;
  run.infinite_added_mass = d.infinite_frequency_added_mass;
  run.hydrodynamics_source = fmt::format("{} ({})", d.source, d.format);
  run.points = scenario.points;
  run.options_summary = fmt::format("hydrodynamic database {}, roll damping {}", run.hydrodynamics_source,
                                    scenario.has_hull() ? to_string(scenario.roll_damping.model) : std::string("linear"));
  return run;
}

}  // namespace seastrip::scenario
