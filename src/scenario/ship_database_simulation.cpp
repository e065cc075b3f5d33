// `simulate` on a hydrodynamic database ([hydrodynamics]): the rigid-body core composed of the
// database's excitation and radiation memory, linear or exact-hull restoring, viscous roll
// damping and the external terms.
#include <fmt/format.h>

#include <cmath>

#include "seastrip/memory/database_memory.hpp"
#include "seastrip/scenario/ship.hpp"
#include "seastrip/timedomain/forces/linear_spring_damper.hpp"
#include "seastrip/timedomain/forces/radiation_convolution.hpp"
#include "seastrip/timedomain/forces/radiation_state_space.hpp"
#include "seastrip/timedomain/forces/viscous_roll_damping.hpp"
#include "seastrip/timedomain/forces/wetted_hull.hpp"
#include "ship_simulation_setup.hpp"

namespace seastrip::scenario {
namespace {

using timedomain::ForceModel;
using timedomain::ShipForceModel;
using Models = std::vector<std::shared_ptr<const ForceModel>>;

// What a database simulation cannot do, all at once.
void check_database_simulation(const ShipScenario& s, double speed) {
  IssueList issues;
  const auto& sim = *s.simulation;
  const auto& d = *s.database();
  if (speed != 0.0) {
    issues.add({s.source, 0, "simulation.speed", fmt::format("{:g} m/s", speed), "a hydrodynamic database is for zero forward speed"});
  }
  if (sim.force_model != ShipForceModel::linear && !s.has_hull()) {
    issues.add({s.source, 0, "simulation.force_model", to_string(sim.force_model),
                "the non-linear force models integrate over the hull: give a [hull] with [loading], or force_model = \"linear\""});
  }
  if (sim.force_model == ShipForceModel::nonlinear_hydrostatics_fk && !d.has_force_parts()) {
    issues.add({s.source, 0, "simulation.force_model", to_string(sim.force_model),
                "the database has no Froude-Krylov part to replace (WAMIT .3fk and .3sc, or netCDF Froude_Krylov_force and "
                "diffraction_force); use \"nonlinear-hydrostatics\""});
  }
  if (sim.diffraction_elevation) {
    issues.add({s.source, 0, "simulation.diffraction_elevation", "true", "needs the strips' diffracted wave elevation (not in a database)"});
  }
  issues.throw_if_any();
}

// The linear exciting force of every wave component from the database (less its Froude-Krylov
// part, except in surge, when the exact wetted hull carries it); components outside the
// database's frequencies get none and are reported with their share of the wave variance.
std::shared_ptr<const timedomain::LinearExcitation> database_excitation(const ShipScenario& s, PreparedShipSimulation& out) {
  const auto& d = *s.database();
  const bool exact_fk = s.simulation->force_model == ShipForceModel::nonlinear_hydrostatics_fk;
  std::vector<timedomain::ExcitationComponent> components;
  double variance = 0.0, outside = 0.0;
  for (const auto& w : out.waves) {
    timedomain::ExcitationComponent c{w.amplitude, w.omega, w.phase, strip::Vector6c::Zero()};
    variance += 0.5 * w.amplitude * w.amplitude;
    if (hydrodb::covers(d, w.omega, w.heading_deg)) {
      const auto x = hydrodb::interpolate(d, w.omega, w.heading_deg);
      c.force = x.excitation;
      if (exact_fk) c.force.tail<5>() -= x.froude_krylov.tail<5>();
    } else if (s.simulation->wave == WaveKind::regular) {
      (void)hydrodb::interpolate(d, w.omega, w.heading_deg);  // the input error naming the range
    } else {
      outside += 0.5 * w.amplitude * w.amplitude;
    }
    components.push_back(c);
  }
  if (outside > 0.0) {
    out.warnings.push_back(fmt::format("{:.2f} % of the wave variance lies outside the database's frequencies ({:g} to {:g} rad/s): "
                                       "those components exert no force",
                                       100.0 * outside / variance, d.omegas.front(), d.omegas.back()));
  }
  return std::make_shared<timedomain::LinearExcitation>(std::move(components), out.options.ramp_time);
}

// K(t) and A(inf) of the database, by convolution or as a state space.
std::shared_ptr<const ForceModel> database_radiation(const ShipScenario& s, PreparedShipSimulation& out) {
  memory::DatabaseMemoryOptions o;
  o.time_step = 0.5 * out.options.time_step;
  o.window = s.simulation->memory_window.value_or(0.0);
  o.length = s.reference_length();
  auto built = memory::database_memory(*s.database(), o);
  out.warnings.insert(out.warnings.end(), built.warnings.begin(), built.warnings.end());
  out.memory_quality = fmt::format("database memory: {} samples of {:.4g} s, Kramers-Kronig error b {:.2f} %, a {:.2f} %, A(inf) {}",
                                   built.kernels.samples(), built.kernels.time_step, 100.0 * built.kramers_kronig_damping,
                                   100.0 * built.kramers_kronig_added_mass,
                                   built.infinite_from_database ? std::string("from the database")
                                                                : fmt::format("by Ogilvie's relation (spread {:.2f} %)", 100.0 * built.ogilvie_residual));
  auto kernels = std::make_shared<const memory::RadiationKernels>(std::move(built.kernels));
  if (out.options.engine == timedomain::RadiationEngine::convolution) return std::make_shared<timedomain::RadiationConvolution>(kernels);
  return std::make_shared<timedomain::RadiationStateSpace>(std::make_shared<const memory::ShipStateSpace>(*kernels, out.options.state_space));
}

// Buoyancy and weight: C x, or over the exact wetted hull (with the Froude-Krylov pressure).
std::shared_ptr<const ForceModel> restoring(const ShipScenario& s, const PreparedShipSimulation& out, const strip::Matrix6& c) {
  const auto model = s.simulation->force_model;
  if (model == ShipForceModel::linear) return std::make_shared<timedomain::LinearSpringDamper>("linear restoring", c);
  auto hull = std::make_shared<timedomain::ShipWettedHull>(*out.ship.model);
  std::vector<timedomain::HullWave> waves;
  std::vector<timedomain::IncidentComponent> components;
  const double g = s.environment.gravity;
  for (const auto& w : out.waves) {
    waves.push_back({w.amplitude, w.omega * w.omega / g, w.omega, w.phase, w.heading_deg});
    const double beta = w.heading_deg * pi / 180.0;
    components.push_back({w.amplitude, w.omega * w.omega / g, std::cos(beta), std::sin(beta), w.phase});
  }
  if (components.size() >= 8) hull->prepare_waves(components);  // many long-crested components: tabulated depth profiles
  return std::make_shared<timedomain::WettedHull>(std::move(hull), std::move(waves), out.options.ramp_time,
                                                  model == ShipForceModel::nonlinear_hydrostatics_fk, c);
}

// Ikeda's viscous roll damping as B1 + B2 |phi'| at the representative frequency (with a hull),
// else the case's linear B44.
std::shared_ptr<const ForceModel> roll_damping(const ShipScenario& s, PreparedShipSimulation& out, const strip::MotionEquations& e,
                                               double omega_fit) {
  if (out.ship.model && s.roll_damping.model == strip::ShipRollDampingModel::Kind::ikeda) {
    const auto b = hydrodb::radiation_at(*s.database(), std::clamp(omega_fit, s.database()->omegas.front(), s.database()->omegas.back())).second;
    const double zg = e.centre_of_gravity.z();
    const double b44_g = b(3, 3) + zg * (b(3, 1) + b(1, 3)) + zg * zg * b(1, 1);
    const auto q = timedomain::ship_quadratic_roll_damping(*out.ship.model, s.roll_damping_model(), omega_fit, 0.0, b44_g);
    out.options.roll_linear_damping = q.linear;
    out.options.roll_quadratic_damping = q.quadratic;
  } else {
    out.options.roll_linear_damping = s.roll_damping.linear;
  }
  return std::make_shared<timedomain::ViscousRollDamping>(out.options.roll_linear_damping, out.options.roll_quadratic_damping);
}

std::string describe(const PreparedShipSimulation& p) {
  const auto& o = p.options;
  return fmt::format("hydrodynamic database; {}; force model {}, radiation engine {}, integrator {}; dt {:.4g} s, duration {:g} s, "
                     "ramp {:.4g} s; roll damping B1 {:.4g} N m s/rad, B2 {:.4g} N m s^2/rad^2",
                     p.wave_description, to_string(o.force_model), to_string(o.engine), to_string(o.integrator), o.time_step,
                     o.duration, o.ramp_time, o.roll_linear_damping, o.roll_quadratic_damping);
}

}  // namespace

PreparedShipSimulation prepare_database_simulation(const ShipScenario& scenario, const Progress& progress) {
  scenario.validate(ShipAnalysis::simulation);
  PreparedShipSimulation out;
  out.case_source = scenario.source;
  out.wave = scenario.simulation->wave;
  out.speed = detail::simulation_speed(scenario);
  check_database_simulation(scenario, out.speed);
  if (scenario.has_hull()) out.ship = prepare_ship(scenario, true);
  const auto equations = database_motion_equations(scenario, out.ship.model ? &out.ship : nullptr, out.warnings);
  const double omega_fit = detail::set_waves(scenario, out);
  const double period = 2.0 * pi / omega_fit;
  detail::set_time_options(scenario, period, out.options);
  out.options.external = scenario.external;
  out.representative_period = period;
  if (progress) progress({"radiation memory", 0.0, 1.0, "databases"});
  Models models{database_radiation(scenario, out), restoring(scenario, out, equations.restoring)};
  if (progress) progress({"radiation memory", 1.0, 1.0, "databases"});
  out.excitation = database_excitation(scenario, out);
  models.push_back(out.excitation);
  models.push_back(roll_damping(scenario, out, equations, omega_fit));
  if (scenario.simulation->course_keeping.value_or(false)) {
    // As at speed: a yaw spring giving a yaw period ten times the wave period, 70 % critical damping.
    const double inertia = equations.mass_matrix(5, 5) + models.front()->added_inertia()(5, 5);
    const double spring = inertia * std::pow(omega_fit / 10.0, 2);
    out.options.external.stiffness(5, 5) += spring;
    out.options.external.damping(5, 5) += 2.0 * 0.7 * std::sqrt(spring * inertia);
  }
  models.push_back(std::make_shared<timedomain::LinearSpringDamper>("external", out.options.external.stiffness, out.options.external.damping));
  timedomain::RigidBodyOptions options;
  options.time_step = out.options.time_step;
  options.duration = out.options.duration;
  options.integrator = out.options.integrator;
  options.initial_motions = out.options.initial_motions;
  options.held[0] = !equations.include_surge;
  out.rigid_body = std::make_shared<const timedomain::RigidBodySimulator>(equations.mass_matrix, std::move(models), options);
  out.description = describe(out);
  return out;
}

timedomain::ShipTimeSeries detail::database_time_series(const PreparedShipSimulation& prepared,
                                                        const std::function<void(double, double)>& progress,
                                                        std::vector<std::string>& warnings) {
  auto record = prepared.rigid_body->run(progress);
  timedomain::ShipTimeSeries series;
  series.time = std::move(record.time);
  series.motions = std::move(record.motions);
  for (double t : series.time) series.wave.push_back(prepared.excitation->elevation(t));
  series.diagnostics = record.diagnostics;
  for (const auto& line : record.diagnostics.lines()) warnings.push_back(line);
  return series;
}

}  // namespace seastrip::scenario
