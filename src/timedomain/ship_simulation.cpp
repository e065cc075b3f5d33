#include "seastrip/timedomain/ship_simulation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "seastrip/core/error.hpp"

namespace seastrip::timedomain {
namespace {

using strip::Matrix6;
using strip::Vector6;

// Entries of a 6x6 kernel that are not identically zero.
std::vector<std::pair<int, int>> active_entries(const memory::StripMemory& memory) {
  std::vector<std::pair<int, int>> active;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (std::size_t n = 0; n < memory.samples() && !any; ++n) {
        any = memory.velocity_kernel(n)(k, j) != 0.0 || memory.displacement_kernel(n)(k, j) != 0.0;
      }
      if (any) active.emplace_back(k, j);
    }
  }
  return active;
}

}  // namespace

void ShipSimulationOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (!(duration > 0.0) || !std::isfinite(duration)) issues.add({source, 0, "duration", fmt::format("{}", duration), "must be > 0"});
  if (!(ramp_time >= 0.0)) issues.add({source, 0, "ramp_time", fmt::format("{}", ramp_time), "must be >= 0"});
  if (!(roll_linear_damping >= 0.0) || !(roll_quadratic_damping >= 0.0)) {
    issues.add({source, 0, "roll damping", "", "roll_linear_damping and roll_quadratic_damping must be >= 0"});
  }
  if (record_every < 1) issues.add({source, 0, "record_every", std::to_string(record_every), "must be >= 1"});
  issues.throw_if_any();
}

std::complex<double> first_harmonic(const ShipTimeSeries& series, int mode, double omega, int periods) {
  const double start = series.time.back() - periods * 2.0 * pi / std::abs(omega);
  Eigen::MatrixXd design;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] >= start) rows.push_back(i);
  }
  design.resize(static_cast<Eigen::Index>(rows.size()), 4);
  Eigen::VectorXd values(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double t = series.time[rows[r]];
    const auto i = static_cast<Eigen::Index>(r);
    design(i, 0) = std::cos(omega * t);
    design(i, 1) = std::sin(omega * t);
    design(i, 2) = 1.0;
    design(i, 3) = t - start;
    values(i) = series.motions[rows[r]](mode);
  }
  const Eigen::VectorXd fit = design.colPivHouseholderQr().solve(values);
  return {fit(0), -fit(1)};  // a cos + b sin = Re[(a - i b) e^{i omega t}]
}

QuadraticRollDamping ship_quadratic_roll_damping(const strip::ShipModel& ship, const strip::ShipRollDampingModel& model,
                                                 double omega_e, double speed, double wave_damping_about_g) {
  return fit_quadratic_roll_damping(
      [&](double amplitude) {
        return strip::ship_roll_damping(ship, model, amplitude, omega_e, speed, wave_damping_about_g).added();
      },
      omega_e);
}

PeakStatistics peak_statistics(const ShipTimeSeries& series, int mode, double start) {
  PeakStatistics p;
  std::vector<double> values;
  for (std::size_t i = 0; i < series.time.size(); ++i) {
    if (series.time[i] >= start) values.push_back(series.motions[i](mode));
  }
  if (values.size() < 3) return p;
  for (double v : values) p.mean += v;
  p.mean /= static_cast<double>(values.size());
  double high = -1e300, low = 1e300;
  bool started = false;
  double sum_high = 0.0, sum_low = 0.0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double a = values[i - 1] - p.mean, b = values[i] - p.mean;
    if (a < 0.0 && b >= 0.0) {  // zero up-crossing closes a cycle
      if (started && high > -1e300 && low < 1e300) {
        sum_high += high;
        sum_low += low;
        p.positive_max = std::max(p.positive_max, high);
        p.negative_max = std::max(p.negative_max, -low);
        ++p.cycles;
      }
      started = true;
      high = -1e300;
      low = 1e300;
    }
    high = std::max(high, b);
    low = std::min(low, b);
  }
  if (p.cycles > 0) {
    p.positive_mean = sum_high / p.cycles;
    p.negative_mean = -sum_low / p.cycles;
  }
  return p;
}

ShipSimulator::ShipSimulator(const strip::ShipModel& ship, const memory::StripMemory& memory, std::vector<ShipWave> waves,
                             const ShipSimulationOptions& options)
    : ship_(ship), memory_(memory), waves_(std::move(waves)), options_(options) {
  options_.validate();
  if (std::abs(memory.time_step() - 0.5 * options_.time_step) > 1e-9 * options_.time_step) {
    throw InputError({{"ship simulation", 0, "time_step", fmt::format("{:g}", options_.time_step),
                       fmt::format("the memory kernels must be sampled at half the time step ({:g} s), not {:g} s",
                                   0.5 * options_.time_step, memory.time_step())}});
  }
  std::vector<strip::WaveCondition> conditions;
  for (const auto& w : waves_) conditions.push_back({memory.speed(), w.heading_deg, w.omega});
  const auto hydrodynamics = strip::compute_hydrodynamics(ship, conditions);
  for (const auto& r : hydrodynamics) {
    if (!r.valid) throw InputError({{"ship simulation", 0, "waves", "", r.message}});
    encounter_.push_back(r.encounter_frequency);
    excitation_.push_back(r.excitation);
    froude_krylov_.push_back(r.froude_krylov);
    wave_numbers_.push_back(r.wave_number);
  }
  if (options_.force_model != ShipForceModel::linear) wetted_hull_ = std::make_unique<ShipWettedHull>(ship);
}

ShipTimeSeries ShipSimulator::run(const std::function<void(double, double)>& progress) const {
  const double h = options_.time_step;
  const auto steps = static_cast<std::size_t>(std::ceil(options_.duration / h));
  const auto& inf = memory_.infinite();
  Matrix6 inertia = ship_.mass_matrix() + inf.added_mass;
  const bool surge = ship_.options().include_surge;
  if (surge) inertia(0, 0) += ship_.options().surge_added_mass_fraction * ship_.mass().mass;
  const Matrix6 stiffness = inf.stiffness + options_.external.stiffness;  // hydrostatics: wave_and_restoring
  const Matrix6 damping = inf.damping + options_.external.damping;
  Matrix6 solve_matrix = inertia;
  if (!surge) {
    solve_matrix.row(0).setZero();
    solve_matrix.col(0).setZero();
    solve_matrix(0, 0) = 1.0;
  }
  const Eigen::PartialPivLU<Matrix6> lu(solve_matrix);
  const auto active = active_entries(memory_);
  const std::size_t kernel_samples = memory_.samples();

  std::vector<Vector6> history_position{options_.initial_motions}, history_velocity{Vector6::Zero()};
  const bool nonlinear_fk = options_.force_model == ShipForceModel::nonlinear_hydrostatics_fk;
  std::vector<IncidentComponent> incident(waves_.size());
  // Exciting and restoring forces at time t for the motions x (every model; see the header).
  const auto wave_and_restoring = [&](double t, const Vector6& x) {
    Vector6 f = Vector6::Zero();
    const double ramp = options_.ramp_time > 0.0 && t < options_.ramp_time ? 0.5 * (1.0 - std::cos(pi * t / options_.ramp_time)) : 1.0;
    for (std::size_t c = 0; c < waves_.size(); ++c) {
      const std::complex<double> phase = std::polar(waves_[c].amplitude * ramp, encounter_[c] * t + waves_[c].phase);
      strip::Vector6c linear = excitation_[c];
      if (nonlinear_fk) linear.tail<5>() -= froude_krylov_[c].tail<5>();
      f += (linear * phase).real();
      const double beta = waves_[c].heading_deg * pi / 180.0;
      incident[c] = {waves_[c].amplitude * ramp, wave_numbers_[c], std::cos(beta), std::sin(beta),
                     encounter_[c] * t + waves_[c].phase};
    }
    if (wetted_hull_) {
      const auto nonlinear = wetted_hull_->forces(x, incident, nonlinear_fk);
      f += nonlinear.hydrostatic + nonlinear.froude_krylov;
    } else {
      f -= ship_.restoring() * x;
    }
    return f;
  };
  // Memory forces by the trapezoidal rule over the stored history (kernels at half the step, so
  // the stage at t_n + f h, f = 0, 1/2, 1, uses lags 2 (n - m) + 2 f). The history part does not
  // depend on the stage state, so the three sums are formed once per step in one pass over the
  // history with the active kernel entries packed lag by lag.
  const std::size_t active_count = active.size();
  std::vector<double> packed_velocity(kernel_samples * active_count), packed_displacement(kernel_samples * active_count);
  for (std::size_t lag = 0; lag < kernel_samples; ++lag) {
    for (std::size_t e = 0; e < active_count; ++e) {
      packed_velocity[lag * active_count + e] = memory_.velocity_kernel(lag)(active[e].first, active[e].second);
      packed_displacement[lag * active_count + e] = memory_.displacement_kernel(lag)(active[e].first, active[e].second);
    }
  }
  // sums[o] = sum_m w_m (K_v(2 (n - m) + o) v_m + K_d(...) x_m), w = h inside, h/2 at m = 0 and
  // m = n (0 at m = n = 0); the stage's own part is added in memory_force.
  std::array<Vector6, 3> history_sums{};
  const auto form_history_sums = [&](std::size_t n) {
    for (auto& sum : history_sums) sum.setZero();
    const std::size_t oldest = n + 1 > kernel_samples / 2 + 1 ? n - kernel_samples / 2 : 0;
    for (std::size_t m = oldest; m <= n; ++m) {
      double weight = h;
      if (m == 0) weight = 0.5 * h;
      if (m == n) weight = n == 0 ? 0.0 : 0.5 * h;
      if (weight == 0.0) continue;
      const Vector6& xm = history_position[m];
      const Vector6& vm = history_velocity[m];
      for (std::size_t o = 0; o < 3; ++o) {
        const std::size_t lag = 2 * (n - m) + o;
        if (lag >= kernel_samples) break;
        const double* kv = &packed_velocity[lag * active_count];
        const double* kd = &packed_displacement[lag * active_count];
        Vector6& sum = history_sums[o];
        for (std::size_t e = 0; e < active_count; ++e) {
          const auto [k, j] = active[e];
          sum(k) += weight * (kv[e] * vm(j) + kd[e] * xm(j));
        }
      }
    }
  };
  // Memory force at t_n + fraction h for the stage state (x, v).
  const auto memory_force = [&](std::size_t n, double fraction, const Vector6& x, const Vector6& v) {
    const auto offset = static_cast<std::size_t>(std::lround(2.0 * fraction));  // in kernel steps
    Vector6 f = -history_sums[offset];
    const auto add = [&](std::size_t lag, double weight, const Vector6& xm, const Vector6& vm) {
      if (lag >= kernel_samples || weight == 0.0) return;
      const Matrix6& kv = memory_.velocity_kernel(lag);
      const Matrix6& kd = memory_.displacement_kernel(lag);
      for (const auto& [k, j] : active) f(k) -= weight * (kv(k, j) * vm(j) + kd(k, j) * xm(j));
    };
    add(offset, 0.5 * fraction * h, history_position[n], history_velocity[n]);
    add(0, 0.5 * fraction * h, x, v);
    return f;
  };
  const auto acceleration = [&](std::size_t n, double fraction, const Vector6& x, const Vector6& v) {
    const double t = (static_cast<double>(n) + fraction) * h;
    Vector6 rhs = wave_and_restoring(t, x) - damping * v - stiffness * x + memory_force(n, fraction, x, v);
    rhs(3) -= (options_.roll_linear_damping + options_.roll_quadratic_damping * std::abs(v(3))) * v(3);
    if (!surge) rhs(0) = 0.0;
    return Vector6(lu.solve(rhs));
  };

  ShipTimeSeries out;
  const auto record = [&](std::size_t n, const Vector6& x) {
    const double t = static_cast<double>(n) * h;
    double zeta = 0.0;
    for (std::size_t c = 0; c < waves_.size(); ++c) zeta += waves_[c].amplitude * std::cos(encounter_[c] * t + waves_[c].phase);
    out.time.push_back(t);
    out.wave.push_back(zeta);
    out.motions.push_back(x);
  };
  Vector6 x = options_.initial_motions, v = Vector6::Zero();
  record(0, x);
  const std::size_t report = std::max<std::size_t>(1, steps / 100);
  for (std::size_t n = 0; n < steps; ++n) {
    // RK4 on (x, v); stages at t_n, t_n + h/2 (twice), t_n + h.
    form_history_sums(n);
    const Vector6 a1 = acceleration(n, 0.0, x, v);
    const Vector6 x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1;
    const Vector6 a2 = acceleration(n, 0.5, x2, v2);
    const Vector6 x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
    const Vector6 a3 = acceleration(n, 0.5, x3, v3);
    const Vector6 x4 = x + h * v3, v4 = v + h * a3;
    const Vector6 a4 = acceleration(n, 1.0, x4, v4);
    x += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    if (std::abs(x(3)) > 0.5 * pi) {
      throw NumericalError(fmt::format(
          "ship simulation: the ship capsized (roll {:.0f} deg) at t = {:.4g} s; check GM, the roll damping and the "
          "wave steepness (parametric roll?), and at speed give course keeping (yaw is unstable without it)",
          x(3) * 180.0 / pi, static_cast<double>(n + 1) * h));
    }
    if (!x.allFinite() || !v.allFinite() || x.cwiseAbs().maxCoeff() > 1e6) {
      throw NumericalError(fmt::format("ship simulation diverged at t = {:.4g} s; reduce the time step", static_cast<double>(n + 1) * h));
    }
    history_position.push_back(x);
    history_velocity.push_back(v);
    if ((n + 1) % static_cast<std::size_t>(options_.record_every) == 0) record(n + 1, x);
    if (progress && (n + 1) % report == 0) progress(static_cast<double>(n + 1) * h, options_.duration);
  }
  return out;
}

}  // namespace seastrip::timedomain
