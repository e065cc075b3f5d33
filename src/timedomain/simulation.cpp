#include "seastrip/timedomain/simulation.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <optional>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/limits.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/timedomain/forces/amplitude_dependent_roll_damping.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/forces/linear_spring_damper.hpp"
#include "seastrip/timedomain/forces/section_radiation_convolution.hpp"
#include "seastrip/timedomain/forces/section_radiation_state_space.hpp"
#include "seastrip/timedomain/forces/viscous_roll_damping.hpp"
#include "seastrip/timedomain/forces/wetted_section_force.hpp"
#include "seastrip/timedomain/physics_checks.hpp"

namespace seastrip::timedomain {
namespace {

using complex = std::complex<double>;

// Linear interpolation of a tabulated complex quantity at omega (clamped to the grid).
template <class Value>
Value interpolate(const std::vector<double>& omegas, const std::vector<Value>& values, double omega) {
  if (omega <= omegas.front()) return values.front();
  if (omega >= omegas.back()) return values.back();
  const auto upper = std::upper_bound(omegas.begin(), omegas.end(), omega);
  const auto i = static_cast<std::size_t>(upper - omegas.begin());
  const double w = (omega - omegas[i - 1]) / (omegas[i] - omegas[i - 1]);
  return (1.0 - w) * values[i - 1] + w * values[i];
}

// The kernels' Kramers-Kronig report from a tenth of the frequency of the largest damping up.
std::vector<memory::KramersKronigError> kramers_kronig_report(const SectionHydrodynamics& hydro) {
  double peak_omega = hydro.data.omegas.front(), peak = 0.0;
  for (std::size_t i = 0; i < hydro.data.omegas.size(); ++i) {
    if (hydro.data.damping[i].diagonal().maxCoeff() > peak) {
      peak = hydro.data.damping[i].diagonal().maxCoeff();
      peak_omega = hydro.data.omegas[i];
    }
  }
  return hydro.kernels.kramers_kronig(hydro.data, 0.1 * peak_omega);
}

}  // namespace

void SimulationOptions::validate(const std::string& source) const {
  IssueList issues;
  auto non_negative = [&](const char* field, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      issues.add({source, 0, field, fmt::format("{}", value), "must be a finite number >= 0 (0 = automatic)"});
    }
  };
  auto positive_if_given = [&](const char* field, const std::optional<double>& value) {
    if (value && !(*value > 0.0 && std::isfinite(*value))) {
      issues.add({source, 0, field, fmt::format("{}", *value), "must be a finite number > 0 (leave it out for the automatic value)"});
    }
  };
  positive_if_given("time_step", time_step);
  positive_if_given("duration", duration);
  positive_if_given("output_interval", output_interval);
  positive_if_given("freeboard", freeboard);
  non_negative("roll_linear_damping", roll_linear_damping);
  non_negative("roll_quadratic_damping", roll_quadratic_damping);
  non_negative("sway_stiffness", sway_stiffness);
  if (!initial_offset.allFinite()) issues.add({source, 0, "initial_offset", "", "must be finite"});
  if (start == Start::frequency_domain && initial_offset.squaredNorm() > 0.0) {
    issues.add({source, 0, "initial_offset", "", "an initial offset needs start = rest"});
  }
  if (ramp_time && !(*ramp_time >= 0.0 && std::isfinite(*ramp_time))) {
    issues.add({source, 0, "ramp_time", fmt::format("{}", *ramp_time), "must be a finite number >= 0 (0: no ramp)"});
  }
  if (!(relative_tolerance > 0.0 && relative_tolerance < 0.01)) {
    issues.add({source, 0, "relative_tolerance", fmt::format("{}", relative_tolerance), "must be in (0, 0.01)"});
  }
  if (integrator == Integrator::adaptive) {
    if (engine != RadiationEngine::state_space) {
      issues.add({source, 0, "integrator", "adaptive",
                  "the adaptive integrator needs the state-space radiation engine (the convolution needs a uniform "
                  "velocity history)"});
    }
    if (viscous_roll == ViscousRollModel::amplitude_dependent) {
      issues.add({source, 0, "viscous_roll", "amplitude-dependent",
                  "the amplitude-dependent roll damping tracks roll extremes per step: use rk4 or the quadratic model"});
    }
    if (restoring == RestoringModel::nonlinear && free_surface == FreeSurfaceModel::full) {
      issues.add({source, 0, "free_surface", "full",
                  "the radiated elevation at the body is a convolution over the velocity history: use rk4, or "
                  "free_surface = incident"});
    }
  }
  issues.collect([&] { roll_damping.validate(source); });
  issues.throw_if_any();
}

double SectionHydrodynamics::worst_kramers_kronig_damping() const {
  double worst = 0.0;
  for (const auto& e : kramers_kronig) worst = std::max(worst, e.damping);
  return worst;
}

SectionHydrodynamics prepare_hydrodynamics(const geometry::Section& section, Point2 centre_of_gravity,
                                           bem2d::SolverOptions options, double heading_deg, bool with_state_space,
                                           const memory::StateSpaceOptions& state_space,
                                           const std::function<void(std::size_t, std::size_t)>& progress) {
  options.reference_point = centre_of_gravity;
  const bem2d::SectionSolver solver(section, options);
  SectionHydrodynamics hydro;
  hydro.data = memory::compute_radiation_data(solver, memory::automatic_frequency_grid(solver), heading_deg, progress);
  hydro.kernels = memory::RetardationFunctions(hydro.data);
  hydro.elevation = memory::ElevationResponses(hydro.data, hydro.kernels.time_step(), hydro.kernels.cutoff_time());
  if (with_state_space) {
    hydro.state_space = memory::StateSpaceRadiation(hydro.kernels, state_space, hydro.data.omegas);
    hydro.has_state_space = true;
  }
  hydro.kramers_kronig = kramers_kronig_report(hydro);
  return hydro;
}

QuadraticRollDamping fit_quadratic_roll_damping(const std::function<double(double)>& equivalent_linear, double omega) {
  const double low = 0.05;
  const double high = 0.15;
  const double b_low = equivalent_linear(low);
  const double b_high = equivalent_linear(high);
  QuadraticRollDamping q;
  q.quadratic = std::max(0.0, (b_high - b_low) / (8.0 / (3.0 * pi) * omega * (high - low)));
  q.linear = std::max(0.0, b_low - 8.0 / (3.0 * pi) * omega * low * q.quadratic);
  return q;
}

QuadraticRollDamping quadratic_roll_damping(const roll::RollDampingModel& model, const roll::SectionParticulars& section,
                                            double omega, double water_density) {
  return fit_quadratic_roll_damping(
      [&](double amplitude) { return model.evaluate(section, amplitude, omega, water_density).viscous(); }, omega);
}

Simulator::Simulator(const geometry::Section& section, const motions2d::SectionBody& body,
                     const SectionHydrodynamics& hydro, std::vector<waves::WaveComponent> waves,
                     const SimulationOptions& options, double water_density, double gravity)
    : section_(section),
      body_(body),
      hydro_(hydro),
      waves_(std::move(waves)),
      options_(options),
      rho_(water_density),
      g_(gravity) {
  IssueList issues;
  issues.collect([&] { options_.validate(); });  // every problem at once: the options' own and the cross-checks
  if (options_.engine == RadiationEngine::state_space && !hydro_.has_state_space) {
    issues.add({"simulation options", 0, "engine", "state-space", "the hydrodynamics were prepared without the state-space fit"});
  }
  if (options_.start == Start::frequency_domain && waves_.size() != 1) {
    issues.add({"simulation options", 0, "start", "frequency-domain",
                "starting from the frequency-domain solution needs a regular wave (one component)"});
  }
  if (options_.viscous_roll == ViscousRollModel::amplitude_dependent && waves_.size() != 1) {
    issues.add({"simulation options", 0, "viscous_roll", "amplitude-dependent",
                "the amplitude-dependent roll damping needs a regular wave; use the quadratic model in irregular seas"});
  }
  issues.throw_if_any();
  resolve_scales();
  compose_models();
  check_memory_kramers_kronig(hydro_.worst_kramers_kronig_damping(), setup_);
}

void Simulator::resolve_scales() {
  const Eigen::Matrix3d inertia = motions2d::mass_matrix(body_, body_.centre_of_gravity) + hydro_.kernels.added_mass_infinite();
  const Eigen::Matrix3d restoring =
      motions2d::hydrostatic_restoring(section_.properties(), body_, rho_, g_, body_.centre_of_gravity);
  // The reference (largest) component sets the period; the shortest significant one the step.
  double largest = 0.0, omega_max = 0.0, reference_period = 0.0;
  for (const auto& w : waves_) largest = std::max(largest, w.amplitude);
  for (const auto& w : waves_) {
    if (w.amplitude >= largest && reference_period == 0.0) reference_period = 2.0 * pi / w.omega;
    if (w.amplitude > 0.01 * largest) omega_max = std::max(omega_max, w.omega);
  }
  if (waves_.empty() || largest == 0.0) {  // free decay: the roll and heave natural periods set the scales
    const double t_heave = 2.0 * pi * std::sqrt(inertia(1, 1) / std::max(restoring(1, 1), 1e-12));
    const double t_roll = 2.0 * pi * std::sqrt(inertia(2, 2) / std::max(restoring(2, 2), 1e-12));
    reference_period = std::max(t_heave, t_roll);
    omega_max = 2.0 * pi / std::min(t_heave, t_roll);
  }
  dt_ = options_.time_step.value_or(2.0 * pi / omega_max / 60.0);
  duration_ = options_.duration.value_or(40.0 * reference_period);
  ramp_time_ = options_.ramp_time.value_or(4.0 * reference_period);
  if (options_.start == Start::frequency_domain) ramp_time_ = 0.0;
  // The record (time, wave, 3 motions, 3 velocities) and the velocity history: ~11 doubles a step.
  IssueList issues;
  limits::check_run_size(issues, "simulation", "", duration_, dt_, 11.0 * sizeof(double));
  issues.throw_if_any();
}

// The regular wave's frequency-domain motions (with the roll damping the options ask for): the
// state to start from and the first roll-amplitude estimate.
Simulator::FrequencyDomainState Simulator::frequency_domain_state() const {
  const auto& w = waves_.front();
  bem2d::FrequencyResult hydro_at;
  hydro_at.omega = w.omega;
  hydro_at.wave_number = w.omega * w.omega / g_;
  hydro_at.propagating_wave_number = waves::wave_number(w.omega, hydro_.data.water_depth, g_);
  hydro_at.water_depth = hydro_.data.water_depth;
  hydro_at.added_mass = interpolate(hydro_.data.omegas, hydro_.data.added_mass, w.omega);
  hydro_at.damping = interpolate(hydro_.data.omegas, hydro_.data.damping, w.omega);
  bem2d::WaveExcitation excitation;
  excitation.total = interpolate(hydro_.data.omegas, hydro_.data.excitation, w.omega);
  hydro_at.excitation.push_back(excitation);
  const auto model = motions2d::SectionMotionModel::build(section_, body_, rho_, g_, body_.centre_of_gravity,
                                                          options_.roll_damping.bilge_radius);
  motions2d::MotionOptions motion;
  motion.wave_amplitude = w.amplitude;
  motion.external_restoring(0, 0) = options_.sway_stiffness;
  switch (options_.viscous_roll) {
    case ViscousRollModel::none:
      motion.roll_damping.kind = roll::RollDampingModel::Kind::none;
      break;
    case ViscousRollModel::quadratic:
      motion.roll_damping.kind = roll::RollDampingModel::Kind::linear_quadratic;
      motion.roll_damping.linear = options_.roll_linear_damping;
      motion.roll_damping.quadratic = options_.roll_quadratic_damping;
      break;
    case ViscousRollModel::amplitude_dependent:
      motion.roll_damping = options_.roll_damping;
      break;
  }
  const auto result = motions2d::solve_motions(hydro_at, 0, model, motion);
  return {result.rao * w.amplitude * std::exp(complex(0.0, w.phase)), w.omega, result.roll_amplitude};
}

// The exciting force of each component per unit amplitude (without its Froude-Krylov part when
// the wetted section integrates it), and the components outside the BEM grid.
std::vector<SectionExcitationComponent> Simulator::excitation_components() {
  std::vector<Eigen::Vector3cd> force = hydro_.data.excitation;
  if (options_.nonlinear_froude_krylov) {
    for (std::size_t i = 0; i < force.size(); ++i) force[i] -= hydro_.data.froude_krylov[i];
  }
  std::vector<SectionExcitationComponent> components;
  std::vector<double> omegas;
  for (const auto& w : waves_) {
    components.push_back({w.amplitude, w.omega, w.phase, interpolate(hydro_.data.omegas, force, w.omega)});
    omegas.push_back(w.omega);
  }
  check_components_in_grid(omegas, hydro_.data.omegas.front(), hydro_.data.omegas.back(), setup_);
  return components;
}

std::shared_ptr<const SectionForceModel> Simulator::wetted_section_model(const Eigen::Matrix3d& linear_restoring,
                                                                         const std::function<Vector3(double)>& past,
                                                                         std::size_t memory_length) const {
  const auto& d = hydro_.data.side_diffracted_elevation;
  std::vector<complex> starboard(d.size()), port(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    starboard[i] = d[i][0];
    port[i] = d[i][1];
  }
  std::vector<SectionWave> waves;
  for (const auto& w : waves_) {
    waves.push_back({w.amplitude, w.omega, w.phase, waves::wave_number(w.omega, hydro_.data.water_depth, g_),
                     {interpolate(hydro_.data.omegas, starboard, w.omega), interpolate(hydro_.data.omegas, port, w.omega)}});
  }
  WettedSectionOptions o;
  o.hydrostatics = options_.restoring == RestoringModel::nonlinear;
  o.froude_krylov = options_.nonlinear_froude_krylov;
  o.free_surface = options_.free_surface;
  o.side_y = {hydro_.data.side_y[0], hydro_.data.side_y[1]};
  o.sin_heading = std::sin(hydro_.data.heading_deg * pi / 180.0);
  o.water_depth = hydro_.data.water_depth;
  o.water_density = rho_;
  o.gravity = g_;
  o.weight = body_.mass * g_;
  o.ramp_time = ramp_time_;
  const double freeboard = options_.freeboard.value_or(section_.properties().draft);
  const std::shared_ptr<const memory::ElevationResponses> elevation(std::shared_ptr<const void>(), &hydro_.elevation);
  return std::make_shared<WettedSectionForce>(std::make_shared<const WettedSection>(section_, body_.centre_of_gravity, freeboard),
                                              std::move(waves), o, linear_restoring, elevation, dt_, memory_length, past);
}

void Simulator::compose_models() {
  std::optional<FrequencyDomainState> fd;
  if (options_.start == Start::frequency_domain || options_.viscous_roll == ViscousRollModel::amplitude_dependent) {
    fd = frequency_domain_state();
  }
  const bool from_fd = options_.start == Start::frequency_domain;
  std::function<Vector3(double)> past;  // the velocity before t = 0: the periodic solution, or rest
  if (from_fd) {
    past = [s = *fd](double t) -> Vector3 {
      return (s.motion * complex(0.0, s.omega) * std::exp(complex(0.0, s.omega * t))).real();
    };
  }
  excitation_ = std::make_shared<SectionExcitation>(excitation_components(), ramp_time_);
  std::vector<std::shared_ptr<const SectionForceModel>> models{excitation_};
  const Eigen::Matrix3d restoring =
      motions2d::hydrostatic_restoring(section_.properties(), body_, rho_, g_, body_.centre_of_gravity);
  const std::size_t memory_length = static_cast<std::size_t>(std::ceil(hydro_.kernels.cutoff_time() / dt_)) + 1;
  if (options_.restoring == RestoringModel::linear) models.push_back(std::make_shared<SectionSpringDamper>("linear restoring", restoring));
  if (options_.restoring == RestoringModel::nonlinear || options_.nonlinear_froude_krylov) {
    // Its linearised stiffness (for ABM4's stability check) is C only when it carries the restoring.
    const bool carries_restoring = options_.restoring == RestoringModel::nonlinear;
    models.push_back(wetted_section_model(carries_restoring ? restoring : Eigen::Matrix3d::Zero(), past, memory_length));
  }
  if (options_.engine == RadiationEngine::convolution) {
    const std::shared_ptr<const memory::RetardationFunctions> kernels(std::shared_ptr<const void>(), &hydro_.kernels);
    models.push_back(std::make_shared<SectionRadiationConvolution>(kernels, dt_, past));
  } else {
    std::optional<PeriodicVelocity> periodic;
    if (from_fd) periodic = PeriodicVelocity{fd->omega, fd->motion * complex(0.0, fd->omega)};
    const std::shared_ptr<const memory::StateSpaceRadiation> realisation(std::shared_ptr<const void>(), &hydro_.state_space);
    models.push_back(std::make_shared<SectionRadiationStateSpace>(realisation, hydro_.kernels.added_mass_infinite(), periodic));
  }
  if (options_.viscous_roll == ViscousRollModel::quadratic) {
    models.push_back(std::make_shared<SectionViscousRollDamping>(options_.roll_linear_damping, options_.roll_quadratic_damping));
  } else if (options_.viscous_roll == ViscousRollModel::amplitude_dependent) {
    const auto particulars = roll::SectionParticulars::from_section(section_, body_.centre_of_gravity, options_.roll_damping.bilge_radius);
    models.push_back(std::make_shared<AmplitudeDependentRollDamping>(options_.roll_damping, particulars, waves_.front().omega, rho_,
                                                                     fd->roll_amplitude));
  }
  if (options_.sway_stiffness > 0.0) {
    Eigen::Matrix3d mooring = Eigen::Matrix3d::Zero();
    mooring(0, 0) = options_.sway_stiffness;
    models.push_back(std::make_shared<SectionSpringDamper>("sway mooring", mooring));
  }
  SectionBodyOptions core;
  core.time_step = dt_;
  core.duration = duration_;
  core.integrator = options_.integrator;
  core.relative_tolerance = options_.relative_tolerance;
  core.record_every = options_.output_interval ? std::max(1, static_cast<int>(std::lround(*options_.output_interval / dt_))) : 1;
  core.initial_motions = options_.initial_offset;
  if (from_fd) {
    core.initial_motions = fd->motion.real();
    core.initial_velocities = (fd->motion * complex(0.0, fd->omega)).real();
  }
  core_ = std::make_shared<const SectionBodySimulator>(motions2d::mass_matrix(body_, body_.centre_of_gravity), std::move(models), core);
}

TimeSeries Simulator::run(const std::function<void(double, double)>& progress) const {
  auto record = core_->run(progress);
  TimeSeries series;
  series.time = std::move(record.time);
  series.motion = std::move(record.motions);
  series.velocity = std::move(record.velocities);
  series.steps = record.steps;
  series.diagnostics = setup_;
  series.diagnostics.append(record.diagnostics);
  series.wave_elevation.reserve(series.time.size());
  for (double t : series.time) series.wave_elevation.push_back(excitation_->elevation(t));  // ramped, as the forces see it
  return series;
}


HarmonicFit harmonic_fit(const std::vector<double>& time, const std::vector<double>& values, double omega, int periods) {
  const double start = time.back() - periods * 2.0 * pi / std::abs(omega);
  const double middle = 0.5 * (start + time.back());
  Eigen::MatrixXd design;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < time.size() && i < values.size(); ++i) {
    if (time[i] >= start) rows.push_back(i);
  }
  design.resize(static_cast<Eigen::Index>(rows.size()), 4);
  Eigen::VectorXd samples(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double t = time[rows[r]];
    const auto i = static_cast<Eigen::Index>(r);
    design(i, 0) = std::cos(omega * t);
    design(i, 1) = std::sin(omega * t);
    design(i, 2) = 1.0;
    design(i, 3) = t - middle;
    samples(i) = values[rows[r]];
  }
  const Eigen::VectorXd fit = design.colPivHouseholderQr().solve(samples);
  return {{fit(0), -fit(1)}, fit(2), fit(3)};  // a cos + b sin = Re[(a - i b) e^{i omega t}]
}

SteadyAmplitudes steady_amplitudes(const TimeSeries& series, double period, int periods) {
  SteadyAmplitudes result;
  if (series.time.size() < 3 || periods < 1) return result;
  const double end = series.time.back();
  const double start = end - periods * period;
  if (start < series.time.front()) {
    throw InputError({{"steady amplitudes", 0, "periods", fmt::format("{}", periods),
                       fmt::format("the record ({:g} s) is shorter than {} periods of {:g} s", end, periods, period)}});
  }
  const double omega = 2.0 * pi / period;
  Eigen::Vector3d max_sum = Eigen::Vector3d::Zero(), min_sum = Eigen::Vector3d::Zero();
  double wave_max = 0.0, wave_min = 0.0;
  for (int p = 0; p < periods; ++p) {
    const double a = start + p * period;
    const double b = a + period;
    Eigen::Vector3d high = Eigen::Vector3d::Constant(-1e300), low = Eigen::Vector3d::Constant(1e300);
    double wave_high = -1e300, wave_low = 1e300;
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] < a || series.time[i] > b) continue;
      high = high.cwiseMax(series.motion[i]);
      low = low.cwiseMin(series.motion[i]);
      wave_high = std::max(wave_high, series.wave_elevation[i]);
      wave_low = std::min(wave_low, series.wave_elevation[i]);
    }
    max_sum += high;
    min_sum += low;
    wave_max += wave_high;
    wave_min += wave_low;
  }
  result.positive = max_sum / periods;
  result.negative = -min_sum / periods;
  result.wave_positive = wave_max / periods;
  result.wave_negative = -wave_min / periods;
  // Mean, drift velocity and first harmonic: the least-squares fit of
  // x(t) = mean + drift (t - t_mid) + Re[X e^{i omega t}] over the window (harmonic_fit, as the
  // ship's), so that a slow drift (free sway has no restoring) does not leak into the harmonic.
  for (int k = 0; k < 3; ++k) {
    std::vector<double> values;
    values.reserve(series.motion.size());
    for (const auto& m : series.motion) values.push_back(m(k));
    const auto fit = harmonic_fit(series.time, values, omega, periods);
    result.mean(k) = fit.mean;
    result.mean_velocity(k) = fit.drift;
    result.first_harmonic(k) = fit.amplitude;
  }
  return result;
}

}  // namespace seastrip::timedomain
