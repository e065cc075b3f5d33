#include "seastrip/timedomain/simulation.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/limits.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"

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

// Weights W_i = int_0^T kernel(s) hat_i(s) ds of the piecewise-linear (hat) basis on the node
// lags `lags` (ascending, lags[0] = 0): the convolution of the kernel with a velocity that is
// linear between the nodes is then exactly sum_i W_i v_i. Composite Simpson with steps below
// `resolution` (the kernel's own sampling), so the kernel's fast oscillations are integrated
// even when the time step is much longer.
template <class Kernel>
std::vector<double> hat_weights(const Kernel& kernel, const std::vector<double>& lags, double end, double resolution) {
  std::vector<double> weights(lags.size(), 0.0);
  for (std::size_t i = 0; i < lags.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      const double a = side == 0 ? (i > 0 ? lags[i - 1] : lags[i]) : lags[i];
      const double b = side == 0 ? lags[i] : (i + 1 < lags.size() ? lags[i + 1] : lags[i]);
      const double hi = std::min(b, end);
      if (hi <= a) continue;
      const int pieces = 2 * std::max(1, static_cast<int>(std::ceil((hi - a) / resolution)));
      const double h = (hi - a) / pieces;
      double sum = 0.0;
      for (int q = 0; q <= pieces; ++q) {
        const double t = a + q * h;
        const double hat = side == 0 ? (t - a) / (b - a) : (b - t) / (b - a);
        const double simpson = (q == 0 || q == pieces) ? 1.0 : (q % 2 == 1 ? 4.0 : 2.0);
        sum += simpson * kernel(t) * hat;
      }
      weights[i] += sum * h / 3.0;
    }
  }
  return weights;
}

double dot(const std::vector<double>& kernel, const std::vector<double>& history, std::size_t first) {
  const Eigen::Map<const Eigen::VectorXd> k(kernel.data(), static_cast<Eigen::Index>(kernel.size()));
  const Eigen::Map<const Eigen::VectorXd> h(history.data() + first, static_cast<Eigen::Index>(kernel.size()));
  return k.dot(h);
}

}  // namespace

void SimulationOptions::validate(const std::string& source) const {
  IssueList issues;
  auto non_negative = [&](const char* field, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      issues.add({source, 0, field, fmt::format("{}", value), "must be a finite number >= 0 (0 = automatic)"});
    }
  };
  non_negative("time_step", time_step);
  non_negative("duration", duration);
  non_negative("output_interval", output_interval);
  non_negative("roll_linear_damping", roll_linear_damping);
  non_negative("roll_quadratic_damping", roll_quadratic_damping);
  non_negative("sway_stiffness", sway_stiffness);
  non_negative("freeboard", freeboard);
  if (!initial_offset.allFinite()) issues.add({source, 0, "initial_offset", "", "must be finite"});
  if (start == Start::frequency_domain && initial_offset.squaredNorm() > 0.0) {
    issues.add({source, 0, "initial_offset", "", "an initial offset needs start = rest"});
  }
  if (!std::isfinite(ramp_time)) issues.add({source, 0, "ramp_time", fmt::format("{}", ramp_time), "must be finite"});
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
  options_.validate();
  if (options_.engine == RadiationEngine::state_space && !hydro_.has_state_space) {
    throw InputError({{"simulation options", 0, "engine", "state-space",
                       "the hydrodynamics were prepared without the state-space fit"}});
  }
  if (options_.start == Start::frequency_domain && waves_.size() != 1) {
    throw InputError({{"simulation options", 0, "start", "frequency-domain",
                       "starting from the frequency-domain solution needs a regular wave (one component)"}});
  }
  if (options_.viscous_roll == ViscousRollModel::amplitude_dependent && waves_.size() != 1) {
    throw InputError({{"simulation options", 0, "viscous_roll", "amplitude-dependent",
                       "the amplitude-dependent roll damping needs a regular wave; use the quadratic model in "
                       "irregular seas"}});
  }
  prepare();
}

void Simulator::prepare() {
  const auto properties = section_.properties();
  const Point2 g_point = body_.centre_of_gravity;
  const Eigen::Matrix3d mass = motions2d::mass_matrix(body_, g_point);
  const Eigen::Matrix3d inertia = mass + hydro_.kernels.added_mass_infinite();
  inertia_inverse_ = inertia.inverse();
  linear_restoring_ = motions2d::hydrostatic_restoring(properties, body_, rho_, g_, g_point);
  sin_heading_ = std::sin(hydro_.data.heading_deg * pi / 180.0);

  // Reference (largest) component and the shortest significant period.
  double largest = 0.0;
  double omega_max = 0.0;
  for (const auto& w : waves_) largest = std::max(largest, w.amplitude);
  reference_period_ = 0.0;
  for (const auto& w : waves_) {
    if (w.amplitude >= largest && reference_period_ == 0.0) reference_period_ = 2.0 * pi / w.omega;
    if (w.amplitude > 0.01 * largest) omega_max = std::max(omega_max, w.omega);
  }
  if (waves_.empty() || largest == 0.0) {  // free decay: the roll and heave natural periods set the scales
    const double t_heave = 2.0 * pi * std::sqrt(inertia(1, 1) / std::max(linear_restoring_(1, 1), 1e-12));
    const double t_roll = 2.0 * pi * std::sqrt(inertia(2, 2) / std::max(linear_restoring_(2, 2), 1e-12));
    reference_period_ = std::max(t_heave, t_roll);
    omega_max = 2.0 * pi / std::min(t_heave, t_roll);
  }
  dt_ = options_.time_step > 0.0 ? options_.time_step : 2.0 * pi / omega_max / 60.0;
  duration_ = options_.duration > 0.0 ? options_.duration : 40.0 * reference_period_;
  ramp_time_ = options_.ramp_time >= 0.0 ? options_.ramp_time : 4.0 * reference_period_;
  {
    // The record (time, wave, 3 motions, 3 velocities) and the velocity history: ~11 doubles a step.
    IssueList issues;
    limits::check_run_size(issues, "simulation", "", duration_, dt_, 11.0 * sizeof(double));
    issues.throw_if_any();
  }
  if (options_.start == Start::frequency_domain) ramp_time_ = 0.0;

  // Excitation and diffracted elevation of each component, per unit amplitude.
  std::vector<Eigen::Vector3cd> force = hydro_.data.excitation;
  if (options_.nonlinear_froude_krylov) {
    for (std::size_t i = 0; i < force.size(); ++i) force[i] -= hydro_.data.froude_krylov[i];
  }
  for (const auto& w : waves_) {
    component_force_.push_back(interpolate(hydro_.data.omegas, force, w.omega));
    const auto& d = hydro_.data.side_diffracted_elevation;
    std::vector<complex> starboard(d.size()), port(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      starboard[i] = d[i][0];
      port[i] = d[i][1];
    }
    component_diffracted_.push_back({interpolate(hydro_.data.omegas, starboard, w.omega),
                                     interpolate(hydro_.data.omegas, port, w.omega)});
    component_wave_number_.push_back(waves::wave_number(w.omega, hydro_.data.water_depth, g_));
    if (w.omega > 1.05 * hydro_.data.omegas.back() || w.omega < 0.95 * hydro_.data.omegas.front()) {
      warnings_.push_back(fmt::format("wave component at {:.4g} rad/s is outside the BEM grid [{:.4g}, {:.4g}] rad/s; "
                                      "its force is taken from the nearest end",
                                      w.omega, hydro_.data.omegas.front(), hydro_.data.omegas.back()));
    }
  }
  if (options_.restoring == RestoringModel::nonlinear || options_.nonlinear_froude_krylov) {
    const double freeboard = options_.freeboard > 0.0 ? options_.freeboard : properties.draft;
    wetted_ = std::make_shared<const WettedSection>(section_, g_point, freeboard);
  }
  roll_section_ = roll::SectionParticulars::from_section(section_, g_point, options_.roll_damping.bilge_radius);

  // Frequency-domain solution for the start and the first roll-amplitude estimate.
  Eigen::Vector3cd fd_motion = Eigen::Vector3cd::Zero();
  double fd_omega = 0.0;
  complex fd_wave = 0.0;
  if (options_.start == Start::frequency_domain || options_.viscous_roll == ViscousRollModel::amplitude_dependent) {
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
    auto model = motions2d::SectionMotionModel::build(section_, body_, rho_, g_, g_point, options_.roll_damping.bilge_radius);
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
    fd_motion = result.rao;
    fd_omega = w.omega;
    fd_wave = w.amplitude * std::exp(complex(0.0, w.phase));
    fd_motion_ = fd_motion;
    fd_wave_ = fd_wave;
    roll_amplitude_estimate_ = result.roll_amplitude;
    if (options_.viscous_roll == ViscousRollModel::amplitude_dependent) update_roll_damping();
  }
  auto fd_velocity = [&](double t) -> Eigen::Vector3d {
    if (options_.start != Start::frequency_domain) return Eigen::Vector3d::Zero();
    const complex factor = complex(0.0, fd_omega) * fd_wave * std::exp(complex(0.0, fd_omega * t));
    return (fd_motion * factor).real();
  };

  // Convolution kernels on the time-step grid (radiation and radiated elevation).
  const bool need_history = options_.engine == RadiationEngine::convolution ||
                            (options_.restoring == RestoringModel::nonlinear && options_.free_surface == FreeSurfaceModel::full);
  const auto total_steps = static_cast<std::size_t>(std::ceil(duration_ / dt_)) + 2;
  if (need_history) {
    memory_length_ = static_cast<std::size_t>(std::ceil(hydro_.kernels.cutoff_time() / dt_)) + 1;
    const std::size_t m_total = memory_length_;
    // Node lags of the velocity history at a sub-step c: 0 (the provisional velocity), then
    // c dt, (1 + c) dt, ... (v_n, v_{n-1}, ...). c = 0 and 1 share the grid set; c = 1/2 has its own.
    std::vector<double> grid_lags(m_total + 1), half_lags(m_total + 2);
    for (std::size_t m = 0; m <= m_total; ++m) grid_lags[m] = static_cast<double>(m) * dt_;
    half_lags[0] = 0.0;
    for (std::size_t m = 0; m <= m_total; ++m) half_lags[m + 1] = (static_cast<double>(m) + 0.5) * dt_;
    const double resolution = hydro_.kernels.time_step();
    auto store = [&](const std::vector<double>& grid, const std::vector<double>& half, Weights& w) {
      w.zero = grid[0];
      w.half_provisional = half[0];
      w.half_current = half[1];
      // Reversed so that the history dot products run forwards: index i <-> lag m = m_total - i.
      w.grid.assign(m_total, 0.0);
      w.half.assign(m_total, 0.0);
      for (std::size_t i = 0; i < m_total; ++i) {
        const std::size_t m = m_total - i;  // m = M .. 1
        w.grid[i] = grid[m];
        w.half[i] = half[m + 1];
      }
    };
    for (int kj = 0; kj < 9; ++kj) {
      if (options_.engine != RadiationEngine::convolution || !hydro_.kernels.active(kj / 3, kj % 3)) continue;
      auto kernel = [&](double t) { return hydro_.kernels(t)(kj / 3, kj % 3); };
      const double end = hydro_.kernels.cutoff_time();
      store(hat_weights(kernel, grid_lags, end, resolution), hat_weights(kernel, half_lags, end, resolution),
            radiation_weights_[kj]);
      radiation_active_[kj] = true;
    }
    const double dt_h = hydro_.elevation.time_step();
    const double end_h = dt_h * static_cast<double>(hydro_.elevation.samples() - 1);
    for (int sm = 0; sm < 6; ++sm) {
      auto kernel = [&](double t) {
        const double position = t / dt_h;
        const auto n = static_cast<std::size_t>(position);
        if (n + 1 >= hydro_.elevation.samples()) return 0.0;
        const double f = position - static_cast<double>(n);
        return (1.0 - f) * hydro_.elevation.sample(sm / 3, sm % 3, n) + f * hydro_.elevation.sample(sm / 3, sm % 3, n + 1);
      };
      store(hat_weights(kernel, grid_lags, end_h, dt_h), hat_weights(kernel, half_lags, end_h, dt_h),
            elevation_weights_[sm]);
    }
    history_offset_ = m_total;
    for (auto& h : history_) h.assign(m_total + total_steps + 1, 0.0);
    for (std::size_t i = 0; i < m_total; ++i) {
      const Eigen::Vector3d v = fd_velocity(-static_cast<double>(m_total - i) * dt_);
      for (int j = 0; j < 3; ++j) history_[j][i] = v(j);
    }
  }
  // State-space states.
  state_size_ = 0;
  if (options_.engine == RadiationEngine::state_space) {
    for (int kj = 0; kj < 9; ++kj) {
      state_offset_[kj] = state_size_;
      state_size_ += hydro_.state_space.entry(kj / 3, kj % 3).order();
    }
  }
  roll_history_.assign(total_steps + 1, 0.0);
}

void Simulator::update_roll_damping() {
  // Ikeda's components at the current amplitude estimate: once per step, not per RK stage.
  amplitude_dependent_damping_ =
      options_.roll_damping.evaluate(roll_section_, roll_amplitude_estimate_, waves_.front().omega, rho_).viscous();
}

Eigen::Vector3d Simulator::exciting_force(double t, double ramp) const {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < waves_.size(); ++c) {
    const auto& w = waves_[c];
    const complex phasor = ramp * w.amplitude * std::exp(complex(0.0, w.omega * t + w.phase));
    force += (component_force_[c] * phasor).real();
  }
  return force;
}

void Simulator::begin_step(std::size_t n) {
  // History sums for the step n -> n+1 (O(M) once per step; each RK stage is then O(1)):
  // [0] sum_{m>=1} G_m v_{n-m}, [1] sum_{m>=1} G_m v_{n+1-m}, [2] sum_{m>=1} H_m v_{n-m}.
  if (memory_length_ == 0) return;
  const std::size_t index_n = history_offset_ + n;  // index of v_n
  const std::size_t first_low = index_n - memory_length_;
  auto sums = [&](const Weights& w, const std::vector<double>& h) -> std::array<double, 3> {
    return {dot(w.grid, h, first_low), dot(w.grid, h, first_low + 1), dot(w.half, h, first_low)};
  };
  for (int kj = 0; kj < 9; ++kj) {
    if (radiation_active_[kj]) memory_sums_[kj] = sums(radiation_weights_[kj], history_[kj % 3]);
  }
  if (options_.restoring == RestoringModel::nonlinear && options_.free_surface == FreeSurfaceModel::full) {
    for (int sm = 0; sm < 6; ++sm) elevation_sums_[sm] = sums(elevation_weights_[sm], history_[sm % 3]);
  }
}

namespace {
// The convolution at sub-step `stage` (0, 1/2 or 1) from the step's history sums and the
// provisional velocity at the sub-step time, and v_n.
double convolution_at(double stage, const std::array<double, 3>& sums, double zero, double half_provisional,
                      double half_current, double provisional, double current) {
  if (stage == 0.0) return zero * current + sums[0];
  if (stage == 1.0) return zero * provisional + sums[1];
  return half_provisional * provisional + half_current * current + sums[2];
}
}  // namespace

void Simulator::derivatives(double t, double stage, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                            const Eigen::VectorXd& z, Eigen::Vector3d& acceleration, Eigen::VectorXd& z_rate) {
  const double ramp = (ramp_time_ > 0.0 && t < ramp_time_) ? 0.5 * (1.0 - std::cos(pi * t / ramp_time_)) : 1.0;
  Eigen::Vector3d force = exciting_force(t, ramp);
  // Radiation memory.
  Eigen::Vector3d memory_force = Eigen::Vector3d::Zero();
  if (options_.engine == RadiationEngine::convolution) {
    for (int kj = 0; kj < 9; ++kj) {
      if (!radiation_active_[kj]) continue;
      const auto& w = radiation_weights_[kj];
      memory_force(kj / 3) += convolution_at(stage, memory_sums_[kj], w.zero, w.half_provisional, w.half_current,
                                             v(kj % 3), current_velocity_(kj % 3));
    }
  } else {
    for (int kj = 0; kj < 9; ++kj) {
      const auto& e = hydro_.state_space.entry(kj / 3, kj % 3);
      if (e.order() == 0) continue;
      const auto states = z.segment(state_offset_[kj], e.order());
      memory_force(kj / 3) += e.c.dot(states);
      z_rate.segment(state_offset_[kj], e.order()) = e.a * states + e.b * v(kj % 3);
    }
  }
  // Restoring.
  Eigen::Vector3d restoring = Eigen::Vector3d::Zero();
  if (wetted_) {
    FreeSurfaceLine line;
    const auto& sides = hydro_.data.side_y;
    line.y0 = sides[0];
    line.y1 = sides[1];
    double z_side[2] = {0.0, 0.0};
    thread_local std::vector<PressureComponent> components;
    components.clear();
    for (std::size_t c = 0; c < waves_.size(); ++c) {
      const auto& w = waves_[c];
      const double k = component_wave_number_[c];
      const double a = ramp * w.amplitude;
      const double phase = w.omega * t + w.phase;
      if (options_.free_surface != FreeSurfaceModel::still_water) {
        for (int side = 0; side < 2; ++side) z_side[side] += a * std::cos(phase - k * sides[side] * sin_heading_);
      }
      if (options_.free_surface == FreeSurfaceModel::full) {
        const complex phasor = a * std::exp(complex(0.0, phase));
        for (int side = 0; side < 2; ++side) z_side[side] += (component_diffracted_[c][side] * phasor).real();
      }
      if (options_.nonlinear_froude_krylov) append_incident_pressure(components, a, k, phase, sin_heading_, hydro_.data.water_depth);
    }
    if (options_.restoring == RestoringModel::nonlinear && options_.free_surface == FreeSurfaceModel::full) {
      for (int side = 0; side < 2; ++side) {
        for (int j = 0; j < 3; ++j) {
          const int sm = side * 3 + j;
          const auto& w = elevation_weights_[sm];
          z_side[side] += convolution_at(stage, elevation_sums_[sm], w.zero, w.half_provisional, w.half_current, v(j),
                                         current_velocity_(j));
        }
      }
    }
    line.z0 = z_side[0];
    line.z1 = z_side[1];
    const auto pressure = wetted_->forces(x, line, rho_, g_, components);
    if (options_.restoring == RestoringModel::nonlinear) {
      restoring = -pressure.hydrostatic;
      restoring(1) += body_.mass * g_;  // weight
      if (pressure.deck_wet && !deck_warning_) {
        deck_warning_ = true;
        warnings_.push_back(fmt::format("the deck is immersed at t = {:.3f} s (freeboard too small for these motions: "
                                        "raise simulation.freeboard, or green water is being ignored)",
                                        t));
      }
    } else {
      restoring = linear_restoring_ * x;
    }
    if (options_.nonlinear_froude_krylov) force += pressure.froude_krylov;
  } else {
    restoring = linear_restoring_ * x;
  }
  // Viscous roll damping (a pure couple) and mooring.
  double viscous = 0.0;
  switch (options_.viscous_roll) {
    case ViscousRollModel::none:
      break;
    case ViscousRollModel::quadratic:
      viscous = (options_.roll_linear_damping + options_.roll_quadratic_damping * std::abs(v(2))) * v(2);
      break;
    case ViscousRollModel::amplitude_dependent:
      viscous = amplitude_dependent_damping_ * v(2);
      break;
  }
  force(2) -= viscous;
  force(0) -= options_.sway_stiffness * x(0);
  acceleration = inertia_inverse_ * (force - memory_force - restoring);
}

TimeSeries Simulator::run(const std::function<void(double, double)>& progress) const {
  Simulator work(*this);  // the histories, sums, roll-damping estimate and warnings of this run
  return work.integrate(progress);
}

TimeSeries Simulator::integrate(const std::function<void(double, double)>& progress) {
  TimeSeries series;
  const auto steps = static_cast<std::size_t>(std::ceil(duration_ / dt_));
  const std::size_t output_every =
      options_.output_interval > 0.0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(options_.output_interval / dt_))) : 1;
  Eigen::Vector3d x = options_.initial_offset;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(state_size_);
  // Start from the frequency-domain solution: initial motion, velocity and state-space states.
  if (options_.start == Start::frequency_domain) {
    const auto& w = waves_.front();
    x = (fd_motion_ * fd_wave_).real();
    const Eigen::Vector3cd velocity = fd_motion_ * fd_wave_ * complex(0.0, w.omega);
    v = velocity.real();
    if (options_.engine == RadiationEngine::state_space) {
      for (int kj = 0; kj < 9; ++kj) {
        const auto& e = hydro_.state_space.entry(kj / 3, kj % 3);
        if (e.order() == 0) continue;
        const Eigen::MatrixXcd system =
            complex(0.0, w.omega) * Eigen::MatrixXcd::Identity(e.order(), e.order()) - e.a.cast<complex>();
        const Eigen::VectorXcd states = system.partialPivLu().solve(e.b.cast<complex>() * velocity(kj % 3));
        z.segment(state_offset_[kj], e.order()) = states.real();
      }
    }
  }
  auto record = [&](double t) {
    const double ramp = (ramp_time_ > 0.0 && t < ramp_time_) ? 0.5 * (1.0 - std::cos(pi * t / ramp_time_)) : 1.0;
    double zeta = 0.0;
    for (const auto& w : waves_) zeta += ramp * w.amplitude * std::cos(w.omega * t + w.phase);
    series.time.push_back(t);
    series.wave_elevation.push_back(zeta);
    series.motion.push_back(x);
    series.velocity.push_back(v);
  };
  auto check = [&](double t) {
    if (!x.allFinite() || !v.allFinite()) {
      throw NumericalError(fmt::format("simulate2d: the solution diverged at t = {:.4f} s; reduce the time step "
                                       "(now {:.4g} s) or check the inputs",
                                       t, dt_));
    }
    if (std::abs(x(2)) > 0.5 * pi) {
      throw NumericalError(fmt::format("simulate2d: the section capsized at t = {:.4f} s (roll {:.1f} deg); the "
                                       "waves are too steep for this GM, or the roll damping is too low",
                                       t, x(2) * 180.0 / pi));
    }
  };
  auto store_history = [&](std::size_t n) {
    if (memory_length_ > 0) {
      for (int j = 0; j < 3; ++j) history_[j][history_offset_ + n] = v(j);
    }
    roll_history_[n] = x(2);
    if (options_.viscous_roll == ViscousRollModel::amplitude_dependent && n > 0) {
      // Half the peak-to-peak roll over the last wave period (the thesis' estimate).
      const auto per_period = static_cast<std::size_t>(std::lround(2.0 * pi / waves_.front().omega / dt_));
      if (n >= per_period) {
        const auto first = roll_history_.begin() + static_cast<long>(n - per_period);
        const auto last = roll_history_.begin() + static_cast<long>(n + 1);
        const auto [low, high] = std::minmax_element(first, last);
        roll_amplitude_estimate_ = 0.5 * (*high - *low);
        update_roll_damping();
      }
    }
  };
  store_history(0);
  record(0.0);
  const double progress_every = std::max(1.0, duration_ / 100.0);
  double next_progress = 0.0;

  if (options_.integrator == Integrator::adaptive) {
    namespace odeint = boost::numeric::odeint;
    using state_type = std::vector<double>;
    const auto n_state = static_cast<std::size_t>(6 + state_size_);
    state_type y(n_state, 0.0);
    std::copy(x.data(), x.data() + 3, y.begin());
    std::copy(v.data(), v.data() + 3, y.begin() + 3);
    std::copy(z.data(), z.data() + state_size_, y.begin() + 6);
    Eigen::Vector3d xa, va, acceleration;
    Eigen::VectorXd za(state_size_), z_rate(state_size_);
    auto rhs = [&](const state_type& s, state_type& ds, double t) {
      for (int i = 0; i < 3; ++i) {
        xa(i) = s[i];
        va(i) = s[3 + i];
      }
      for (int i = 0; i < state_size_; ++i) za(i) = s[6 + i];
      derivatives(t, 0.0, xa, va, za, acceleration, z_rate);
      for (int i = 0; i < 3; ++i) {
        ds[i] = va(i);
        ds[3 + i] = acceleration(i);
      }
      for (int i = 0; i < state_size_; ++i) ds[6 + i] = z_rate(i);
    };
    std::vector<double> times;
    for (std::size_t n = 1; n <= steps; ++n) {
      if (n % output_every == 0) times.push_back(static_cast<double>(n) * dt_);
    }
    times.insert(times.begin(), 0.0);
    long accepted = 0;
    auto observer = [&](const state_type& s, double t) {
      if (t == 0.0) return;
      for (int i = 0; i < 3; ++i) {
        x(i) = s[i];
        v(i) = s[3 + i];
      }
      check(t);
      record(t);
      if (progress && t >= next_progress) {
        progress(t, duration_);
        next_progress += progress_every;
      }
    };
    auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<state_type>>(1e-9, options_.relative_tolerance);
    accepted = static_cast<long>(odeint::integrate_times(stepper, rhs, y, times.begin(), times.end(), dt_, observer));
    series.steps = accepted;
  } else {
    Eigen::Vector3d a1, a2, a3, a4;
    Eigen::VectorXd r1(state_size_), r2(state_size_), r3(state_size_), r4(state_size_);
    for (std::size_t n = 0; n < steps; ++n) {
      const double t = static_cast<double>(n) * dt_;
      begin_step(n);
      current_velocity_ = v;
      // Classical RK4 on (x, v, z).
      derivatives(t, 0.0, x, v, z, a1, r1);
      const Eigen::Vector3d v1 = v;
      const Eigen::Vector3d x2 = x + 0.5 * dt_ * v1;
      const Eigen::Vector3d v2 = v + 0.5 * dt_ * a1;
      derivatives(t + 0.5 * dt_, 0.5, x2, v2, z + 0.5 * dt_ * r1, a2, r2);
      const Eigen::Vector3d x3 = x + 0.5 * dt_ * v2;
      const Eigen::Vector3d v3 = v + 0.5 * dt_ * a2;
      derivatives(t + 0.5 * dt_, 0.5, x3, v3, z + 0.5 * dt_ * r2, a3, r3);
      const Eigen::Vector3d x4 = x + dt_ * v3;
      const Eigen::Vector3d v4 = v + dt_ * a3;
      derivatives(t + dt_, 1.0, x4, v4, z + dt_ * r3, a4, r4);
      x += dt_ / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      v += dt_ / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      if (state_size_ > 0) z += dt_ / 6.0 * (r1 + 2.0 * r2 + 2.0 * r3 + r4);
      const double t_next = static_cast<double>(n + 1) * dt_;
      check(t_next);
      store_history(n + 1);
      if ((n + 1) % output_every == 0) record(t_next);
      if (progress && t_next >= next_progress) {
        progress(t_next, duration_);
        next_progress += progress_every;
      }
    }
    series.steps = static_cast<long>(steps);
  }
  series.warnings = warnings_;
  return series;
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
  // Mean, drift velocity and first harmonic: least-squares fit of
  // x(t) = c0 + c1 (t - t_mid) + a cos(omega t) + b sin(omega t) over the window, so that a slow
  // drift (free sway has no restoring) does not leak into the harmonic.
  const double t_mid = 0.5 * (start + end);
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> right = Eigen::Matrix<double, 4, 3>::Zero();
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] < start) continue;
    const double t = series.time[i];
    const Eigen::Vector4d basis(1.0, t - t_mid, std::cos(omega * t), std::sin(omega * t));
    normal += basis * basis.transpose();
    right += basis * series.motion[i].transpose();
  }
  const Eigen::Matrix<double, 4, 3> fit = normal.ldlt().solve(right);
  for (int k = 0; k < 3; ++k) {
    result.mean(k) = fit(0, k);
    result.mean_velocity(k) = fit(1, k);
    result.first_harmonic(k) = complex(fit(2, k), -fit(3, k));  // Re[X e^{i omega t}] = Xr cos - Xi sin
  }
  return result;
}

}  // namespace seastrip::timedomain
