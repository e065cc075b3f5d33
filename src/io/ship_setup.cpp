#include "seastrip/io/ship_setup.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/strip/irregular.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::io {

PreparedShip prepare_ship(const io::ShipCase& input, bool build_model) {
  const geometry::Hull hull(input.hull);
  hull.check_loading(input.loading, input.source + " [loading]");
  const double rho = input.options.water_density;
  PreparedShip prepared;
  if (input.kg) {
    prepared.kg = *input.kg;
  } else {
    const auto h = geometry::compute_hydrostatics(hull, input.loading, 0.0, rho);
    prepared.kg = h.km_transverse - *input.gm;
  }
  prepared.hydrostatics = geometry::compute_hydrostatics(hull, input.loading, prepared.kg, rho);
  if (!build_model) return prepared;
  auto mass = strip::ShipModel::default_mass_properties(hull, input.loading, prepared.kg, rho);
  if (input.mass) mass.mass = *input.mass;
  if (input.lcg) mass.centre_of_gravity.x() = *input.lcg;
  if (input.roll_gyradius) mass.roll_gyradius = *input.roll_gyradius;
  if (input.pitch_gyradius) mass.pitch_gyradius = *input.pitch_gyradius;
  if (input.yaw_gyradius) mass.yaw_gyradius = *input.yaw_gyradius;
  prepared.model.emplace(hull, input.loading, mass, input.options);
  return prepared;
}


ShipSimulationSetup prepare_ship_simulation(const ShipCase& input, const strip::ShipModel& ship,
                                            const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto& sim = input.simulation;
  ShipSimulationSetup out;
  const double g = input.options.gravity;
  const double length = input.hull.length_between_perpendiculars;
  const double speed = sim.speed.value_or(input.speeds.front());
  // Waves and the representative encounter frequency (time step, ramp, roll-damping fit).
  std::vector<timedomain::ShipWave>& waves = out.waves;
  double omega_fit = 0.0;
  double& exposure = out.exposure;  // regular waves: 0, no extreme-value estimate (extremes = largest peaks)
  std::string& wave_description = out.wave_description;
  if (sim.wave == "regular") {
    const double omega = sim.wave_omega ? *sim.wave_omega : std::sqrt(g * 2.0 * pi / (*sim.wave_length_ratio * length));
    waves.push_back({sim.wave_amplitude, omega, sim.heading_deg, 0.0});
    omega_fit = std::abs(strip::encounter_frequency(omega, speed, sim.heading_deg, g));
    wave_description = fmt::format("regular wave amplitude {:g} m, omega {:.4g} rad/s (lambda/L {:.3g}), heading {:g} deg",
                                   sim.wave_amplitude, omega, 2.0 * pi * g / (omega * omega) / length, sim.heading_deg);
  } else {
    const strip::SeaState* sea = nullptr;
    for (const auto& s : input.sea_states) {
      if (s.name == sim.sea_state) sea = &s;
    }
    const double wp = 2.0 * pi / sea->spectrum.peak_period;
    for (const auto& c : waves::equal_area_components(sea->spectrum, 0.3 * wp, 4.0 * wp, sim.components,
                                                      static_cast<std::uint64_t>(sim.seed))) {
      waves.push_back({c.amplitude, c.omega, c.heading_deg, c.phase});
    }
    omega_fit = std::abs(strip::encounter_frequency(wp, speed, sea->spectrum.mean_direction_deg, g));
    exposure = sea->duration;
    wave_description = fmt::format("irregular sea '{}': Hs {:g} m, Tp {:g} s, heading {:g} deg, spreading s = {:g}, {} components, "
                                   "seed {}",
                                   sea->name, sea->spectrum.significant_height, sea->spectrum.peak_period,
                                   sea->spectrum.mean_direction_deg, sea->spectrum.spreading_exponent, waves.size(), sim.seed);
  }
  if (!(omega_fit > 0.01 * std::sqrt(g / length))) {
    throw InputError({{input.source, 0, "simulation", "", "the encounter frequency of the waves is ~0 (they ride with the ship)"}});
  }
  const double period = 2.0 * pi / omega_fit;
  timedomain::ShipSimulationOptions& options = out.options;
  options.force_model = sim.force_model == "linear"                   ? timedomain::ShipForceModel::linear
                        : sim.force_model == "nonlinear-hydrostatics" ? timedomain::ShipForceModel::nonlinear_hydrostatics
                                                                      : timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  options.time_step = sim.time_step > 0.0 ? sim.time_step : period / 100.0;
  options.duration = sim.duration;
  options.ramp_time = sim.ramp_time.value_or(sim.wave == "regular" ? 3.0 * period : 5.0 * period);
  options.initial_motions(3) = sim.initial_roll_deg * pi / 180.0;
  memory::StripMemoryOptions memory_options;
  memory_options.time_step = 0.5 * options.time_step;
  memory_options.frequencies = sim.memory_frequencies;
  memory_options.window = sim.memory_window > 0.0 ? sim.memory_window : 25.0 * std::sqrt(length / g);
  out.memory = std::make_unique<memory::StripMemory>(ship, speed, memory_options, progress);
  const memory::StripMemory& memory = *out.memory;
  // Viscous roll damping: Ikeda's components as B1 + B2 |phi'| at the representative frequency.
  if (input.roll_damping.kind == strip::ShipRollDampingModel::Kind::ikeda) {
    const auto c = strip::radiation_coefficients(ship, {omega_fit}, speed)[0];
    const double zg = ship.mass().centre_of_gravity.z();
    const double b44_g = c.damping(3, 3) + zg * (c.damping(3, 1) + c.damping(1, 3)) + zg * zg * c.damping(1, 1);
    const auto q = timedomain::ship_quadratic_roll_damping(ship, input.roll_damping, omega_fit, speed, b44_g);
    options.roll_linear_damping = q.linear;
    options.roll_quadratic_damping = q.quadratic;
  }
  // Course keeping at speed: a yaw spring (cancelling the Munk moment, then a yaw period ten times
  // the wave period) and 70 % of its critical damping, on top of the case's [external] terms.
  options.external = input.external;
  if (sim.course_keeping.value_or(speed > 0.0)) {
    const double inertia = ship.mass_matrix()(5, 5) + memory.infinite().added_mass(5, 5);
    const double spring = inertia * std::pow(omega_fit / 10.0, 2);
    options.external.stiffness(5, 5) += std::abs(memory.infinite().stiffness(5, 5)) + spring;
    options.external.damping(5, 5) += 2.0 * 0.7 * std::sqrt(spring * inertia);
  }
  std::optional<strip::VerticalLoadModel>& loads = out.loads;
  if (input.loads.present) {
    loads.emplace(ship, input.loads.distribution.value_or(strip::MassDistribution::matching(ship)), input.loads.cuts);
  }
  out.speed = speed;
  out.representative_period = period;
  out.options.engine = sim.engine == "state-space" ? timedomain::RadiationEngine::state_space : timedomain::RadiationEngine::convolution;
  out.options.diffraction_elevation = sim.diffraction_elevation;
  out.options.integrator = sim.integrator == "rk4" ? timedomain::ShipIntegrator::rk4 : timedomain::ShipIntegrator::abm4;
  return out;
}

}  // namespace seastrip::io
