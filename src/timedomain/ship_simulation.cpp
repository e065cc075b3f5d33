#include "seastrip/timedomain/ship_simulation.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <limits>

#include "seastrip/core/error.hpp"
#include "convolution_history.hpp"
#include "deck_wetness.hpp"
#include "heading.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {
namespace {

using detail::heading_direction;
using detail::history_sum;
using detail::kernel_run;
using detail::KernelRun;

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
  std::vector<double> values;
  for (const auto& m : series.motions) values.push_back(m(mode));
  return first_harmonic(series.time, values, omega, periods);
}

std::complex<double> first_harmonic(const std::vector<double>& time, const std::vector<double>& values, double omega,
                                    int periods) {
  const double start = time.back() - periods * 2.0 * pi / std::abs(omega);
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
    design(i, 3) = t - start;
    samples(i) = values[rows[r]];
  }
  const Eigen::VectorXd fit = design.colPivHouseholderQr().solve(samples);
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

PeakStatistics peak_statistics(const ShipTimeSeries& series, int mode, double start, double exposure) {
  std::vector<double> values;
  for (const auto& m : series.motions) values.push_back(m(mode));
  return peak_statistics(series.time, values, start, exposure);
}

PeakStatistics peak_statistics(const std::vector<double>& time, const std::vector<double>& record, double start,
                               double exposure) {
  PeakStatistics p;
  p.exposure = exposure;
  std::vector<double> values, times;
  for (std::size_t i = 0; i < time.size() && i < record.size(); ++i) {
    if (time[i] >= start) {
      values.push_back(record[i]);
      times.push_back(time[i]);
    }
  }
  if (values.size() < 3) return p;
  for (double v : values) p.mean += v;
  p.mean /= static_cast<double>(values.size());
  std::vector<double> highs, lows;  // per cycle, both as positive amplitudes
  double high = -1e300, low = 1e300, first_crossing = 0.0, last_crossing = 0.0;
  bool started = false;
  for (std::size_t i = 1; i < values.size(); ++i) {
    const double a = values[i - 1] - p.mean, b = values[i] - p.mean;
    if (a < 0.0 && b >= 0.0) {  // zero up-crossing closes a cycle
      if (started) {
        highs.push_back(high);
        lows.push_back(-low);
        last_crossing = times[i];
      } else {
        first_crossing = times[i];
      }
      started = true;
      high = -1e300;
      low = 1e300;
    }
    high = std::max(high, b);
    low = std::min(low, b);
  }
  p.cycles = static_cast<int>(highs.size());
  if (p.cycles == 0) return p;
  p.positive_peaks = highs;
  p.negative_peaks = lows;
  p.zero_crossing_period = (last_crossing - first_crossing) / p.cycles;
  const auto summarise = [&](std::vector<double> peaks, double& mean, double& largest, double& significant, double& extreme) {
    double sum = 0.0, square = 0.0;
    for (double v : peaks) {
      sum += v;
      square += v * v;
    }
    mean = sum / static_cast<double>(peaks.size());
    std::sort(peaks.begin(), peaks.end(), std::greater<>());
    largest = peaks.front();
    const std::size_t third = std::max<std::size_t>(1, peaks.size() / 3);
    significant = 0.0;
    for (std::size_t i = 0; i < third; ++i) significant += peaks[i];
    significant /= static_cast<double>(third);
    const double sigma = std::sqrt(0.5 * square / static_cast<double>(peaks.size()));
    const double count = exposure / p.zero_crossing_period;
    extreme = count > 1.0 ? sigma * std::sqrt(2.0 * std::log(count)) : largest;
  };
  summarise(highs, p.positive_mean, p.positive_max, p.positive_significant, p.positive_extreme);
  summarise(lows, p.negative_mean, p.negative_max, p.negative_significant, p.negative_extreme);
  return p;
}

ShipSimulator::ShipSimulator(const strip::ShipModel& ship, const memory::StripMemory& memory, std::vector<ShipWave> waves,
                             const ShipSimulationOptions& options, const strip::VerticalLoadModel* loads)
    : ship_(ship), memory_(memory), waves_(std::move(waves)), options_(options), loads_(loads) {
  options_.validate();
  if (std::abs(memory.time_step() - 0.5 * options_.time_step) > 1e-9 * options_.time_step) {
    throw InputError({{"ship simulation", 0, "time_step", fmt::format("{:g}", options_.time_step),
                       fmt::format("the memory kernels must be sampled at half the time step ({:g} s), not {:g} s",
                                   0.5 * options_.time_step, memory.time_step())}});
  }
  std::vector<strip::WaveCondition> conditions;
  for (const auto& w : waves_) conditions.push_back({memory.speed(), w.heading_deg, w.omega});
  if (options_.diffraction_elevation && options_.force_model == ShipForceModel::linear) {
    throw InputError({{"ship simulation", 0, "diffraction_elevation", "true",
                       "applies to the non-linear force models only (the linear model has no wetted surface)"}});
  }
  const auto hydrodynamics = strip::compute_hydrodynamics(ship, conditions, {}, options_.diffraction_elevation);
  for (const auto& r : hydrodynamics) {
    if (!r.valid) throw InputError({{"ship simulation", 0, "waves", "", r.message}});
    encounter_.push_back(r.encounter_frequency);
    excitation_.push_back(r.excitation);
    froude_krylov_.push_back(r.froude_krylov);
    wave_numbers_.push_back(r.wave_number);
  }
  if (options_.engine == RadiationEngine::state_space) {
    state_space_ = std::make_unique<memory::ShipStateSpace>(memory, options_.state_space);
  }
  if (options_.integrator == ShipIntegrator::abm4) {
    // ABM4's stability region (ShipIntegrator): |lambda| h <= 0.8 for the motions and the
    // realisations' states.
    const auto& inf = memory.infinite();
    Matrix6 inertia = ship.mass_matrix() + inf.added_mass;
    if (ship.options().include_surge) inertia(0, 0) += ship.options().surge_added_mass_fraction * ship.mass().mass;
    Matrix6 damping = inf.damping + options_.external.damping;
    damping(3, 3) += options_.roll_linear_damping;
    double rate = largest_mechanical_rate(inertia, ship.restoring() + inf.stiffness + options_.external.stiffness, damping,
                                          {!ship.options().include_surge, false, false, false, false, false});
    std::string what = "the motions (natural frequencies and damping)";
    if (state_space_) {
      for (const auto& e : state_space_->entries()) {
        const double r = Eigen::EigenSolver<Eigen::MatrixXd>(e.realisation.a, false).eigenvalues().cwiseAbs().maxCoeff();
        if (r > rate) {
          rate = r;
          what = fmt::format("the state-space realisation of entry ({},{})", e.row + 1, e.column + 1);
        }
      }
    }
    if (rate * options_.time_step > 0.8) {
      throw InputError({{"ship simulation", 0, "time_step", fmt::format("{:g}", options_.time_step),
                         fmt::format("too long for the ABM4 integrator: {} has |lambda| = {:.3g} 1/s, |lambda| h = {:.2f} > 0.8; "
                                     "reduce the time step to {:.3g} s or use integrator = \"rk4\"",
                                     what, rate, rate * options_.time_step, 0.8 / rate)}});
    }
  }
  if (options_.force_model != ShipForceModel::linear) {
    wetted_hull_ = std::make_unique<ShipWettedHull>(ship);
    std::vector<IncidentComponent> components;
    for (std::size_t c = 0; c < waves_.size(); ++c) {
      const auto [cos_heading, sin_heading] = heading_direction(waves_[c].heading_deg);
      components.push_back({waves_[c].amplitude, wave_numbers_[c], cos_heading, sin_heading, waves_[c].phase});
    }
    // Many long-crested components: tabulated depth profiles (ShipWettedHull::prepare_waves); a
    // few: every vertex exactly, which is then cheaper.
    if (components.size() >= 8) wetted_hull_->prepare_waves(components);
    if (options_.diffraction_elevation) {
      std::vector<std::vector<std::array<std::complex<double>, 2>>> side(waves_.size());
      for (std::size_t c = 0; c < hydrodynamics.size(); ++c) {
        const auto& r = hydrodynamics[c];
        if (r.section_side_diffracted_elevation.size() != ship.stations().size()) {
          throw InputError({{"ship simulation", 0, "diffraction_elevation", "true",
                             fmt::format("wave component {} (omega {:.4g} rad/s, heading {:g} deg) overtakes the ship "
                                         "(omega_e = {:.4g} rad/s): the diffracted elevation is only available for "
                                         "omega_e > 0",
                                         c + 1, waves_[c].omega, waves_[c].heading_deg, r.encounter_frequency)}});
        }
        side[c].assign(ship.hull().stations().size(), {std::complex<double>(0.0), std::complex<double>(0.0)});
        for (std::size_t s = 0; s < ship.stations().size(); ++s) side[c][ship.stations()[s].hull_index] = r.section_side_diffracted_elevation[s];
      }
      wetted_hull_->set_side_diffraction(side);
    }
  }
  if (loads_) {
    load_radiation_ = memory.vertical_load_radiation(*loads_);
    // Linear wave forces of the forward part of each cut (strip/loads.hpp): the Froude-Krylov
    // force unless it is integrated over the exact wetted hull, and the diffraction force with
    // its speed terms U / (i omega_e) h(x_c) and U / (i omega_e) int h.
    const bool linear_froude_krylov = options_.force_model != ShipForceModel::nonlinear_hydrostatics_fk;
    const auto& stations = ship.stations();
    for (std::size_t c = 0; c < hydrodynamics.size(); ++c) {
      const auto& r = hydrodynamics[c];
      const std::complex<double> speed_factor = memory.speed() / std::complex<double>(0.0, r.encounter_frequency);
      std::vector<std::complex<double>> shear, moment;
      for (const auto& cut : loads_->cuts()) {
        std::complex<double> v = 0.0, m = 0.0, diffraction_at_cut = 0.0, diffraction_forward = 0.0;
        for (std::size_t s = 0; s < stations.size(); ++s) {
          const std::size_t h = stations[s].hull_index;
          const std::complex<double> diffraction = r.section_diffraction[s](1);
          const std::complex<double> f = diffraction + (linear_froude_krylov ? r.section_froude_krylov[s](1) : 0.0);
          v += cut.shear_weights[h] * f;
          m += cut.moment_weights[h] * f;
          diffraction_at_cut += cut.boundary_weights[h] * diffraction;
          diffraction_forward += cut.shear_weights[h] * diffraction;
        }
        shear.push_back(v + speed_factor * diffraction_at_cut);
        moment.push_back(m + speed_factor * diffraction_forward);
      }
      wave_shear_.push_back(std::move(shear));
      wave_moment_.push_back(std::move(moment));
    }
  }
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
  const auto active = detail::active_entries(memory_.kernels());
  const std::size_t kernel_samples = memory_.samples();

  // The state at the start of the current step (the history itself is kept mode by mode below).
  Vector6 start_position = options_.initial_motions, start_velocity = Vector6::Zero();
  const bool nonlinear_fk = options_.force_model == ShipForceModel::nonlinear_hydrostatics_fk;
  std::vector<IncidentComponent> incident(waves_.size());
  std::vector<double> station_force;           // per hull station, filled when captured
  std::vector<double>* capture_station_force = nullptr;
  // Each component's e^{i (omega_e t + phase)} once per time (RK4's two half-step stages, ABM4's
  // predictor and the next step's first evaluation, the record, the loads and the wetted hull
  // share it). The times are multiples of h/2: from the previous one by the rotation
  // e^{i omega_e h/2}, exactly by the library every 32 half-steps (the rounding of the products,
  // ~1e-16 each, then stays below 1e-14).
  std::vector<std::complex<double>> unit_phasor(waves_.size()), half_step_rotation(waves_.size());
  for (std::size_t c = 0; c < waves_.size(); ++c) half_step_rotation[c] = std::polar(1.0, encounter_[c] * 0.5 * h);
  double phasor_time = std::numeric_limits<double>::quiet_NaN();
  long phasor_half_steps = -1;  // t / (h/2) of unit_phasor
  const auto phasors_at = [&](double t) -> const std::vector<std::complex<double>>& {
    if (!(t == phasor_time)) {
      const long half_steps = std::lround(2.0 * t / h);
      if (half_steps == phasor_half_steps + 1 && half_steps % 32 != 0) {
        for (std::size_t c = 0; c < waves_.size(); ++c) {
          const std::complex<double> a = unit_phasor[c], b = half_step_rotation[c];
          unit_phasor[c] = {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
        }
      } else if (half_steps == phasor_half_steps + 2 && half_steps % 32 > 1) {
        for (std::size_t c = 0; c < waves_.size(); ++c) {
          const std::complex<double> b = half_step_rotation[c];
          const std::complex<double> r{b.real() * b.real() - b.imag() * b.imag(), 2.0 * b.real() * b.imag()};
          const std::complex<double> a = unit_phasor[c];
          unit_phasor[c] = {a.real() * r.real() - a.imag() * r.imag(), a.real() * r.imag() + a.imag() * r.real()};
        }
      } else {
        for (std::size_t c = 0; c < waves_.size(); ++c) unit_phasor[c] = std::polar(1.0, encounter_[c] * t + waves_[c].phase);
      }
      phasor_time = t;
      phasor_half_steps = half_steps;
    }
    return unit_phasor;
  };
  // The linear exciting force per unit amplitude that stays in the model.
  std::vector<strip::Vector6c> linear_excitation = excitation_;
  if (nonlinear_fk) {
    for (std::size_t c = 0; c < waves_.size(); ++c) linear_excitation[c].tail<5>() -= froude_krylov_[c].tail<5>();
  }
  std::vector<std::pair<double, double>> direction;
  for (const auto& w : waves_) direction.push_back(heading_direction(w.heading_deg));
  const auto ramp_at = [&](double t) {
    return options_.ramp_time > 0.0 && t < options_.ramp_time ? 0.5 * (1.0 - std::cos(pi * t / options_.ramp_time)) : 1.0;
  };
  double frozen_surge_time = std::numeric_limits<double>::quiet_NaN(), frozen_surge = 0.0;
  long deck_wet_evaluations = 0;
  double first_deck_wet = 0.0;
  // Exciting and restoring forces at time t for the motions x (every model; see the header).
  const auto wave_and_restoring = [&](double t, const Vector6& x) {
    Vector6 f = Vector6::Zero();
    const double ramp = ramp_at(t);
    const auto& phasor = phasors_at(t);
    for (std::size_t c = 0; c < waves_.size(); ++c) {
      const double amplitude = waves_[c].amplitude * ramp;
      for (int k = 0; k < 6; ++k) {
        const std::complex<double> e = linear_excitation[c](k);
        f(k) += amplitude * (e.real() * phasor[c].real() - e.imag() * phasor[c].imag());
      }
      incident[c] = {amplitude, wave_numbers_[c], direction[c].first, direction[c].second, encounter_[c] * t + waves_[c].phase,
                     phasor[c]};
    }
    if (wetted_hull_) {
      // ABM4: the corrector's evaluation (the next step's first) takes the predictor's surge for
      // the wave phases, so the wetted hull reuses the predictor's depth profiles (the surge
      // only shifts the phases; the two differ by the corrector's change, O(h^5)).
      Vector6 hull_motion = x;
      if (t == frozen_surge_time) hull_motion(0) = frozen_surge;
      const auto nonlinear = wetted_hull_->forces(hull_motion, incident, nonlinear_fk, capture_station_force);
      f += nonlinear.hydrostatic + nonlinear.froude_krylov;
      if (nonlinear.deck_wet && deck_wet_evaluations++ == 0) first_deck_wet = t;
    } else {
      f -= ship_.restoring() * x;
    }
    return f;
  };
  // Memory forces by the trapezoidal rule over the stored history (kernels at half the step, so
  // the stage at t_n + f h, f = 0, 1/2, 1, uses lags 2 (n - m) + 2 f). The history part does not
  // depend on the stage state, so it is formed once per step: each active kernel entry as a dot
  // product of its reversed even- or odd-lag samples with the history of its mode (KernelRun).
  // sums[o] = sum_m w_m (K_v(2 (n - m) + o) v_m + K_d(...) x_m), w = h inside, h/2 at m = 0 and
  // m = n (0 at m = n = 0); the stage's own part is added in memory_force. The offset-0 sum
  // needs no pass of its own: it has the lags of the previous step's offset-2 sum, whose weights
  // differ at m = n - 1 only, so sums[0](n) = sums[2](n - 1) + h/2 (K(2) y_{n-1} + K(0) y_n).
  std::vector<KernelRun> even_runs, odd_runs;
  for (const auto& entry : active) {
    const int k = entry.first, j = entry.second;
    const auto sample = [&, k, j](std::size_t lag, bool velocity) {
      return velocity ? memory_.velocity_kernel(lag)(k, j) : memory_.displacement_kernel(lag)(k, j);
    };
    even_runs.push_back(kernel_run(k, j, 0, kernel_samples, sample));
    odd_runs.push_back(kernel_run(k, j, 1, kernel_samples, sample));
  }
  std::array<std::vector<double>, 6> position_by_mode, velocity_by_mode;  // the history, mode by mode
  for (int j = 0; j < 6; ++j) {
    position_by_mode[j].reserve(steps + 2);
    velocity_by_mode[j].reserve(steps + 2);
    position_by_mode[j].push_back(options_.initial_motions(j));
    velocity_by_mode[j].push_back(0.0);
  }
  std::array<Vector6, 3> history_sums{};
  Vector6 previous_offset2 = Vector6::Zero();  // sums[2] of the previous step
  const std::size_t cut_count = loads_ ? loads_->cuts().size() : 0;
  // The loads' memory at t_n (stage 1): per cut, its rows' even-lag runs (row = 0 shear, 1 moment).
  std::vector<std::vector<KernelRun>> load_runs(cut_count);
  for (std::size_t c = 0; c < cut_count; ++c) {
    const auto& kernels = load_radiation_.cuts[c];
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < 6; ++j) {
        bool any = false;
        for (std::size_t lag = 0; lag < kernels.velocity_kernel.size() && !any; ++lag) {
          any = kernels.velocity_kernel[lag](r, j) != 0.0 || kernels.displacement_kernel[lag](r, j) != 0.0;
        }
        if (!any) continue;
        load_runs[c].push_back(kernel_run(r, j, 0, kernels.velocity_kernel.size(), [&](std::size_t lag, bool velocity) {
          return velocity ? kernels.velocity_kernel[lag](r, j) : kernels.displacement_kernel[lag](r, j);
        }));
      }
    }
  }
  std::vector<Eigen::Vector2d> load_history_sums(cut_count);
  bool want_load_sums = false;
  const bool want_motion_sums = !state_space_;
  bool want_odd_offset = true;  // RK4 steps: the half-step stages (offset 1)
  const auto form_history_sums = [&](std::size_t n) {
    if (want_motion_sums) {
      for (auto& sum : history_sums) sum.setZero();
      if (n > 0) {
        history_sums[0] = previous_offset2;
        for (const auto& [k, j] : active) {
          if (kernel_samples > 2) {
            history_sums[0](k) += 0.5 * h * (memory_.velocity_kernel(2)(k, j) * velocity_by_mode[j][n - 1] +
                                             memory_.displacement_kernel(2)(k, j) * position_by_mode[j][n - 1]);
          }
          history_sums[0](k) += 0.5 * h * (memory_.velocity_kernel(0)(k, j) * velocity_by_mode[j][n] +
                                           memory_.displacement_kernel(0)(k, j) * position_by_mode[j][n]);
        }
      }
      for (std::size_t e = 0; e < active.size(); ++e) {
        const auto [k, j] = active[e];
        history_sums[2](k) += history_sum(even_runs[e], 1, velocity_by_mode[j], position_by_mode[j], n, h);
        if (want_odd_offset) history_sums[1](k) += history_sum(odd_runs[e], 0, velocity_by_mode[j], position_by_mode[j], n, h);
      }
      previous_offset2 = history_sums[2];
    }
    if (want_load_sums) {
      for (std::size_t c = 0; c < cut_count; ++c) {
        load_history_sums[c].setZero();
        for (const auto& run : load_runs[c]) {
          load_history_sums[c](run.row) += history_sum(run, 0, velocity_by_mode[run.column], position_by_mode[run.column], n, h);
        }
      }
    }
  };
  // Memory force at t_n + fraction h for the stage state (x, v).
  const auto memory_force = [&](double fraction, const Vector6& x, const Vector6& v) {
    const auto offset = static_cast<std::size_t>(std::lround(2.0 * fraction));  // in kernel steps
    Vector6 f = -history_sums[offset];
    const auto add = [&](std::size_t lag, double weight, const Vector6& xm, const Vector6& vm) {
      if (lag >= kernel_samples || weight == 0.0) return;
      const Matrix6& kv = memory_.velocity_kernel(lag);
      const Matrix6& kd = memory_.displacement_kernel(lag);
      for (const auto& [k, j] : active) f(k) -= weight * (kv(k, j) * vm(j) + kd(k, j) * xm(j));
    };
    add(offset, 0.5 * fraction * h, start_position, start_velocity);
    add(0, 0.5 * fraction * h, x, v);
    return f;
  };
  // State-space engine: the realisations' states z, their rates and their force -sum C z.
  const int state_size = state_space_ ? state_space_->total_order() : 0;
  const auto state_force = [&](const Eigen::VectorXd& z) {
    Vector6 f = Vector6::Zero();
    Eigen::Index offset = 0;
    for (const auto& e : state_space_->entries()) {
      const int r = e.realisation.order();
      f(e.row) -= e.realisation.c.dot(z.segment(offset, r));
      offset += r;
    }
    return f;
  };
  const auto state_rate = [&](const Vector6& x, const Vector6& v, const Eigen::VectorXd& z, Eigen::VectorXd& rate) {
    Eigen::Index offset = 0;
    for (const auto& e : state_space_->entries()) {
      const int r = e.realisation.order();
      const double u = e.velocity ? v(e.column) : x(e.column);
      rate.segment(offset, r).noalias() = e.realisation.a * z.segment(offset, r);
      rate.segment(offset, r) += e.realisation.b * u;
      offset += r;
    }
  };
  const auto acceleration = [&](std::size_t n, double fraction, const Vector6& x, const Vector6& v, const Eigen::VectorXd& z) {
    const double t = (static_cast<double>(n) + fraction) * h;
    const Vector6 radiation_memory = state_space_ ? state_force(z) : memory_force(fraction, x, v);
    Vector6 rhs = wave_and_restoring(t, x) - damping * v - stiffness * x + radiation_memory;
    rhs(3) -= (options_.roll_linear_damping + options_.roll_quadratic_damping * std::abs(v(3))) * v(3);
    if (!surge) rhs(0) = 0.0;
    return Vector6(lu.solve(rhs));
  };

  ShipTimeSeries out;
  // Vertical loads at t_n from the stage-1 state and acceleration (strip/loads.hpp convention).
  std::vector<double> station_x;
  for (const auto& st : ship_.hull().stations()) station_x.push_back(st.x - ship_.hull().midship_x());
  const double gravity = ship_.options().gravity;
  const auto fluid_station_forces = [&](const Vector6& x, std::vector<double>& forces) {
    // Linear model: still-water buoyancy minus rho g B times the section's heave.
    forces.assign(station_x.size(), 0.0);
    for (std::size_t i = 0; i < station_x.size(); ++i) {
      forces[i] = loads_->station_buoyancy()[i] - loads_->station_heave_stiffness()[i] * (x(2) - station_x[i] * x(4));
    }
  };
  std::vector<double> still_station_force;
  if (loads_) {
    if (wetted_hull_) {
      (void)wetted_hull_->forces(Vector6::Zero(), {}, false, &still_station_force);
    } else {
      fluid_station_forces(Vector6::Zero(), still_station_force);
    }
    for (const auto& cut : loads_->cuts()) {
      double v = gravity * cut.mass, m = gravity * cut.mass_lever;
      for (std::size_t i = 0; i < station_x.size(); ++i) {
        v -= cut.shear_weights[i] * still_station_force[i];
        m -= cut.moment_weights[i] * still_station_force[i];
      }
      out.still_water_shear.push_back(v);
      out.still_water_moment.push_back(m);
    }
  }
  std::vector<double> shear_now(cut_count), moment_now(cut_count);
  std::vector<std::complex<double>> wave_phase(waves_.size());
  const auto compute_loads = [&](std::size_t n, const Vector6& x, const Vector6& v, const Vector6& a) {
    const double t = static_cast<double>(n) * h;
    if (!wetted_hull_) fluid_station_forces(x, station_force);
    const double ramp = ramp_at(t);
    const auto& phasor = phasors_at(t);
    for (std::size_t w = 0; w < waves_.size(); ++w) wave_phase[w] = waves_[w].amplitude * ramp * phasor[w];
    for (std::size_t c = 0; c < cut_count; ++c) {
      const auto& cut = loads_->cuts()[c];
      const auto& radiation = load_radiation_.cuts[c];
      Eigen::Vector2d fluid = -(radiation.added_mass * a + radiation.damping * v + radiation.stiffness * x) - load_history_sums[c];
      for (std::size_t i = 0; i < station_x.size(); ++i) {
        fluid(0) += cut.shear_weights[i] * station_force[i];
        fluid(1) += cut.moment_weights[i] * station_force[i];
      }
      for (std::size_t w = 0; w < waves_.size(); ++w) {
        fluid(0) += (wave_shear_[w][c] * wave_phase[w]).real();
        fluid(1) += (wave_moment_[w][c] * wave_phase[w]).real();
      }
      shear_now[c] = cut.mass * a(2) - cut.mass_x * a(4) + gravity * cut.mass - fluid(0) - out.still_water_shear[c];
      moment_now[c] = cut.mass_lever * a(2) - cut.mass_lever_x * a(4) + gravity * cut.mass_lever - fluid(1) -
                      out.still_water_moment[c];
    }
  };
  // Stage 1 of step n with the loads captured (the record of t_n gets them).
  const auto first_stage = [&](std::size_t n, const Vector6& x, const Vector6& v, const Eigen::VectorXd& z) {
    const bool with_loads = loads_ && n % static_cast<std::size_t>(options_.record_every) == 0;
    want_load_sums = with_loads;
    if (!state_space_ || with_loads) form_history_sums(n);
    capture_station_force = with_loads && wetted_hull_ ? &station_force : nullptr;
    const Vector6 a = acceleration(n, 0.0, x, v, z);
    capture_station_force = nullptr;
    if (with_loads) {
      compute_loads(n, x, v, a);
      out.shear.push_back(shear_now);
      out.moment.push_back(moment_now);
    }
    return a;
  };
  const auto record = [&](std::size_t n, const Vector6& x) {
    const double t = static_cast<double>(n) * h;
    double zeta = 0.0;
    const auto& phasor = phasors_at(t);
    for (std::size_t c = 0; c < waves_.size(); ++c) zeta += waves_[c].amplitude * phasor[c].real();
    zeta *= ramp_at(t);  // the wave the forces see
    out.time.push_back(t);
    out.wave.push_back(zeta);
    out.motions.push_back(x);
  };
  Vector6 x = options_.initial_motions, v = Vector6::Zero();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(state_size), z_stage = z;  // allocated once per run
  std::array<Eigen::VectorXd, 4> z_rate{z, z, z, z};
  record(0, x);
  const std::size_t report = std::max<std::size_t>(1, steps / 100);
  // ABM4: the rates (v, a, z') of the last four steps, newest first.
  const bool multistep = options_.integrator == ShipIntegrator::abm4;
  std::array<Vector6, 4> past_velocity, past_acceleration;
  std::array<Eigen::VectorXd, 4> past_state_rate{z, z, z, z};
  Eigen::VectorXd predicted_state_rate = z;
  for (std::size_t n = 0; n < steps; ++n) {
    const bool runge_kutta = !multistep || n < 3;
    want_odd_offset = runge_kutta;
    const Vector6 a1 = first_stage(n, x, v, z);
    if (state_space_) state_rate(x, v, z, z_rate[0]);
    if (multistep) {
      std::rotate(past_velocity.rbegin(), past_velocity.rbegin() + 1, past_velocity.rend());
      std::rotate(past_acceleration.rbegin(), past_acceleration.rbegin() + 1, past_acceleration.rend());
      std::rotate(past_state_rate.rbegin(), past_state_rate.rbegin() + 1, past_state_rate.rend());
      past_velocity[0] = v;
      past_acceleration[0] = a1;
      if (state_space_) past_state_rate[0] = z_rate[0];
    }
    if (!runge_kutta) {
      // ABM4 PECE: Adams-Bashforth predictor, evaluation at t_n + h, Adams-Moulton corrector; the
      // corrected state is evaluated at the next step's start (first_stage), which is the last E.
      const auto& pv = past_velocity;
      const auto& pa = past_acceleration;
      const double c = h / 24.0;
      const Vector6 x_predicted = x + c * (55.0 * pv[0] - 59.0 * pv[1] + 37.0 * pv[2] - 9.0 * pv[3]);
      const Vector6 v_predicted = v + c * (55.0 * pa[0] - 59.0 * pa[1] + 37.0 * pa[2] - 9.0 * pa[3]);
      if (state_space_) {
        const auto& pz = past_state_rate;
        z_stage = z + c * (55.0 * pz[0] - 59.0 * pz[1] + 37.0 * pz[2] - 9.0 * pz[3]);
      }
      const Vector6 a_predicted = acceleration(n, 1.0, x_predicted, v_predicted, z_stage);
      frozen_surge_time = static_cast<double>(n + 1) * h;
      frozen_surge = x_predicted(0);
      if (state_space_) {
        state_rate(x_predicted, v_predicted, z_stage, predicted_state_rate);
        const auto& pz = past_state_rate;
        z += c * (9.0 * predicted_state_rate + 19.0 * pz[0] - 5.0 * pz[1] + pz[2]);
      }
      x += c * (9.0 * v_predicted + 19.0 * pv[0] - 5.0 * pv[1] + pv[2]);
      v += c * (9.0 * a_predicted + 19.0 * pa[0] - 5.0 * pa[1] + pa[2]);
    } else {
      // RK4 on (x, v); stages at t_n, t_n + h/2 (twice), t_n + h.
      // (The state-space states z ride along; empty with the convolution engine.)
      if (state_space_) z_stage = z + 0.5 * h * z_rate[0];
      const Vector6 x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1;
      const Vector6 a2 = acceleration(n, 0.5, x2, v2, z_stage);
      if (state_space_) {
        state_rate(x2, v2, z_stage, z_rate[1]);
        z_stage = z + 0.5 * h * z_rate[1];
      }
      const Vector6 x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
      const Vector6 a3 = acceleration(n, 0.5, x3, v3, z_stage);
      if (state_space_) {
        state_rate(x3, v3, z_stage, z_rate[2]);
        z_stage = z + h * z_rate[2];
      }
      const Vector6 x4 = x + h * v3, v4 = v + h * a3;
      const Vector6 a4 = acceleration(n, 1.0, x4, v4, z_stage);
      if (state_space_) {
        state_rate(x4, v4, z_stage, z_rate[3]);
        z += h / 6.0 * (z_rate[0] + 2.0 * z_rate[1] + 2.0 * z_rate[2] + z_rate[3]);
      }
      x += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    if (std::abs(x(3)) > 0.5 * pi) {
      throw NumericalError(fmt::format(
          "ship simulation: the ship capsized (roll {:.0f} deg) at t = {:.4g} s; check GM, the roll damping and the "
          "wave steepness (parametric roll?), and at speed give course keeping (yaw is unstable without it)",
          x(3) * 180.0 / pi, static_cast<double>(n + 1) * h));
    }
    if (!x.allFinite() || !v.allFinite() || x.cwiseAbs().maxCoeff() > 1e6) {
      throw NumericalError(fmt::format("ship simulation diverged at t = {:.4g} s; reduce the time step", static_cast<double>(n + 1) * h));
    }
    start_position = x;
    start_velocity = v;
    for (int j = 0; j < 6; ++j) {
      position_by_mode[j].push_back(x(j));
      velocity_by_mode[j].push_back(v(j));
    }
    if ((n + 1) % static_cast<std::size_t>(options_.record_every) == 0) record(n + 1, x);
    if (progress && (n + 1) % report == 0) progress(static_cast<double>(n + 1) * h, options_.duration);
  }
  if (loads_ && steps % static_cast<std::size_t>(options_.record_every) == 0) (void)first_stage(steps, x, v, z);
  if (deck_wet_evaluations > 0) {
    out.warnings.push_back(detail::deck_wet_warning(first_deck_wet, deck_wet_evaluations));
  }
  return out;
}

}  // namespace seastrip::timedomain
