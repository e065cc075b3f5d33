#include "seastrip/memory/strip_memory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "../core/parallel_for.hpp"
#include "kernel_transforms.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::memory {

namespace {

// The bytes of everything a section's radiation data depend on, and what they hold.
std::string section_key(const bem2d::SectionSolver& solver, const std::vector<double>& omegas) {
  std::string key = "radiation coefficients;";
  solver.append_identity(key);
  for (double w : omegas) key.append(reinterpret_cast<const char*>(&w), sizeof w);
  return key;
}

}  // namespace

std::shared_ptr<const RadiationData> SectionRadiationCache::get(const bem2d::SectionSolver& solver, const std::vector<double>& omegas) {
  const auto key = section_key(solver, omegas);
  std::promise<std::shared_ptr<const RadiationData>> promise;
  std::shared_future<std::shared_ptr<const RadiationData>> future;
  bool compute = false;
  {
    std::lock_guard lock(mutex_);
    if (const auto it = entries_.find(key); it != entries_.end()) {
      future = it->second;
      ++reused_;
    } else {
      future = promise.get_future().share();
      entries_.emplace(key, future);
      compute = true;
    }
  }
  if (compute) {
    try {
      std::shared_ptr<const RadiationData> data = store_ ? store_->load(key) : nullptr;
      const bool from_store = data != nullptr;
      if (!from_store) data = std::make_shared<const RadiationData>(compute_radiation_coefficients(solver, omegas));
      {
        std::lock_guard lock(mutex_);
        ++(from_store ? loaded_ : computed_);
      }
      if (store_ && !from_store) store_->save(key, *data);
      promise.set_value(std::move(data));
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        entries_.erase(key);  // a later request tries again
      }
      promise.set_exception(std::current_exception());
    }
  }
  return future.get();
}

std::size_t SectionRadiationCache::computed() const {
  std::lock_guard lock(mutex_);
  return computed_;
}

std::size_t SectionRadiationCache::reused() const {
  std::lock_guard lock(mutex_);
  return reused_;
}

std::size_t SectionRadiationCache::loaded() const {
  std::lock_guard lock(mutex_);
  return loaded_;
}

void StripMemoryOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (frequencies < 16) issues.add({source, 0, "frequencies", std::to_string(frequencies), "must be >= 16"});
  if (!(relative_cutoff > 0.0 && relative_cutoff < 0.5)) {
    issues.add({source, 0, "relative_cutoff", fmt::format("{}", relative_cutoff), "must be in (0, 0.5)"});
  }
  if (!(window >= 0.0)) issues.add({source, 0, "window", fmt::format("{}", window), "must be >= 0"});
  issues.throw_if_any();
}

namespace {

// Every station's radiation coefficients on its automatic frequency grid. With a cache, station
// by station through it (a sweep's cases share it from their own threads; a station's solves then
// run in parallel, or on one thread inside a parallel case). Without, as one parallel batch over
// stations x frequencies: each solve its own task, so that the threads share the work whatever
// the number of stations (each station in parallel with its frequencies in turn kept 24
// stations from spreading over more than 24 cores). compute_radiation_coefficients' own two
// steps, so the same to the bit on any number of threads.
std::vector<std::shared_ptr<const RadiationData>> station_radiation_data(const strip::ShipModel& ship, const StripMemoryOptions& options,
                                                                         const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto& stations = ship.stations();
  std::vector<std::shared_ptr<const RadiationData>> data(stations.size());
  std::vector<std::vector<double>> grids(stations.size());
  for (std::size_t s = 0; s < stations.size(); ++s) grids[s] = automatic_frequency_grid(*stations[s].solver, options.frequencies);
  std::size_t total = 0;
  for (const auto& grid : grids) total += grid.size();
  std::size_t done = 0;
  const auto report = [&](std::size_t solved) {
#pragma omp critical(strip_memory_progress)
    {
      done += solved;
      if (progress) progress(done, total);
    }
  };
  if (options.cache) {
    for (std::size_t s = 0; s < stations.size(); ++s) {
      data[s] = options.cache->get(*stations[s].solver, grids[s]);
      report(grids[s].size());
    }
    return data;
  }
  std::vector<RadiationData> computed(stations.size());
  std::vector<std::pair<std::size_t, std::size_t>> solves;  // (station, frequency)
  core::parallel_for(stations.size(), [&](std::size_t s) {  // a_inf is a solve of its own
    computed[s] = radiation_coefficients_frame(*stations[s].solver, grids[s]);
  });
  for (std::size_t s = 0; s < stations.size(); ++s) {
    for (std::size_t f = 0; f < grids[s].size(); ++f) solves.emplace_back(s, f);
  }
  core::parallel_for(solves.size(), [&](std::size_t i) {
    const auto [s, f] = solves[i];
    solve_radiation_coefficients(*stations[s].solver, f, computed[s]);
    report(1);
  });
  for (std::size_t s = 0; s < stations.size(); ++s) data[s] = std::make_shared<const RadiationData>(std::move(computed[s]));
  return data;
}

}  // namespace

StripMemory::StripMemory(const strip::ShipModel& ship, double speed, const StripMemoryOptions& options,
                         const std::function<void(std::size_t, std::size_t)>& progress)
    : speed_(speed) {
  kernels_.time_step = options.time_step;
  options.validate();
  if (!(speed >= 0.0) || !std::isfinite(speed)) {
    throw InputError({{"strip memory", 0, "speed", fmt::format("{}", speed), "must be >= 0"}});
  }
  const auto& stations = ship.stations();
  RetardationOptions section_options;
  section_options.relative_cutoff = options.relative_cutoff;
  const auto station_data = station_radiation_data(ship, options, progress);
  // Each station's K(t) and Kramers-Kronig report, the stations in parallel. Every station's
  // result is its own, so the memory is the same on any number of threads.
  std::vector<RetardationFunctions> kernels(stations.size());
  std::vector<std::vector<std::pair<double, double>>> station_errors(stations.size());  // absolute heave errors (b, a)
  std::vector<double> station_a_scale(stations.size(), 0.0), station_b_scale(stations.size(), 0.0);
  core::parallel_for(stations.size(), [&](std::size_t s) {
    const RadiationData& data = *station_data[s];
    kernels[s] = RetardationFunctions(data, section_options);
    double peak = data.omegas.front(), peak_b = 0.0;
    for (std::size_t i = 0; i < data.omegas.size(); ++i) {
      if (data.damping[i](1, 1) > peak_b) {
        peak_b = data.damping[i](1, 1);
        peak = data.omegas[i];
      }
    }
    // Errors relative to this section's own scale, weighted by its size against the largest
    // section (a 1 m stern section's poor fit does not matter to a 25 m ship).
    for (std::size_t i = 0; i < data.omegas.size(); ++i) {
      station_a_scale[s] = std::max(station_a_scale[s], std::abs(data.added_mass[i](1, 1)));
      station_b_scale[s] = std::max(station_b_scale[s], std::abs(data.damping[i](1, 1)));
    }
    if (const auto e = kernels[s].kramers_kronig(data, 0.1 * peak, 1, 1)) {  // heave's
      station_errors[s].push_back({e->damping * station_b_scale[s], e->added_mass * station_a_scale[s]});
    }
  });
  double longest = 0.0, largest_a = 0.0, largest_b = 0.0;
  for (std::size_t s = 0; s < stations.size(); ++s) {
    longest = std::max(longest, kernels[s].cutoff_time());
    largest_a = std::max(largest_a, station_a_scale[s]);
    largest_b = std::max(largest_b, station_b_scale[s]);
  }
  for (const auto& errors : station_errors) {
    for (const auto& [b_error, a_error] : errors) {
      section_kk_damping_ = std::max(section_kk_damping_, largest_b > 0.0 ? b_error / largest_b : 0.0);
      section_kk_added_mass_ = std::max(section_kk_added_mass_, largest_a > 0.0 ? a_error / largest_a : 0.0);
    }
  }
  kernels_.infinite = strip::infinite_frequency_terms(ship, speed);
  const double window = options.window > 0.0 ? options.window : 3.0 * longest;
  const auto count = static_cast<std::size_t>(std::ceil(window / kernels_.time_step)) + 1;
  assemble_ship_kernels(ship, kernels, count);
}

// The ship's kernels from its sections' (STF's strip sums at speed U, as in
// strip::strip_coefficients): K_v = sum_s w_s (P^T K P + U S^T Lambda P) and
// K_d = -sum_s w_s (U P^T K S + U^2 S^T Lambda S), Lambda = int_0^t K, with P = P_0 + x S the
// section's motion map (strip::section_motion_map) and S its slope. Expanded in x, the sums need
// only the sections' moments sum_s w_s x_s^m K_s (m = 0, 1, 2) and sum_s w_s x_s^m Lambda_s
// (m = 0, 1) at each time: the 6 x 6 products once per sample instead of once per section and
// sample, which had been a twentieth of the S-175's memory on one core (perf).
void StripMemory::assemble_ship_kernels(const strip::ShipModel& ship, const std::vector<RetardationFunctions>& kernels, std::size_t count) {
  const auto& stations = ship.stations();
  const double dt = kernels_.time_step;
  const double u = speed_;
  const strip::Matrix36 slope = strip::section_motion_slope(), at_origin = strip::section_motion_map(0.0);
  kernels_.velocity.assign(count, strip::Matrix6::Zero());
  kernels_.displacement.assign(count, strip::Matrix6::Zero());
  std::vector<Eigen::Matrix3d> lambda(stations.size(), Eigen::Matrix3d::Zero()), previous(stations.size());
  for (std::size_t s = 0; s < stations.size(); ++s) {
    previous[s] = kernels[s](0.0);
    sections_.push_back({stations[s].x, stations[s].hull_index, {}, {}, stations[s].solver->infinite_frequency_added_mass()});
  }
  for (std::size_t n = 0; n < count; ++n) {
    const double t = static_cast<double>(n) * dt;
    std::array<Eigen::Matrix3d, 3> k_moment{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    std::array<Eigen::Matrix3d, 2> lambda_moment{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    for (std::size_t s = 0; s < stations.size(); ++s) {
      const Eigen::Matrix3d k = kernels[s](t);
      if (n > 0) lambda[s] += 0.5 * dt * (previous[s] + k);  // Lambda(t) = int_0^t K
      previous[s] = k;
      sections_[s].heave_kernel.push_back(k.row(1));
      sections_[s].heave_integrated_kernel.push_back(lambda[s].row(1));
      const double w = stations[s].weight, x = stations[s].x;
      k_moment[0] += w * k, k_moment[1] += (w * x) * k, k_moment[2] += (w * x * x) * k;
      lambda_moment[0] += w * lambda[s], lambda_moment[1] += (w * x) * lambda[s];
    }
    const auto& [k0, k1, k2] = k_moment;
    const auto& [l0, l1] = lambda_moment;
    kernels_.velocity[n] = at_origin.transpose() * k0 * at_origin + at_origin.transpose() * k1 * slope + slope.transpose() * k1 * at_origin +
                           slope.transpose() * k2 * slope + u * (slope.transpose() * l0 * at_origin + slope.transpose() * l1 * slope);
    kernels_.displacement[n] = -(u * (at_origin.transpose() * k0 * slope + slope.transpose() * k1 * slope) + u * u * slope.transpose() * l0 * slope);
    if (ship.options().transom_terms && !stations.empty()) {
      // Boundary term -U P_A^T (Lambda * V_A) of the integration by parts at the aft end.
      const strip::Matrix36 p = strip::section_motion_map(stations[0].x);
      kernels_.velocity[n] += u * p.transpose() * lambda[0] * p;
      kernels_.displacement[n] -= u * u * p.transpose() * lambda[0] * slope;
    }
  }
}

LoadRadiation StripMemory::vertical_load_radiation(const strip::VerticalLoadModel& loads) const {
  const strip::Matrix36 slope = strip::section_motion_slope();
  const double u = speed_;
  LoadRadiation out;
  for (const auto& cut : loads.cuts()) {
    LoadRadiation::Cut c;
    c.velocity_kernel.assign(kernels_.samples(), LoadRadiation::Rows::Zero());
    c.displacement_kernel.assign(kernels_.samples(), LoadRadiation::Rows::Zero());
    for (const auto& section : sections_) {
      if (section.hull_index >= cut.shear_weights.size()) {
        throw InputError({{"vertical loads", 0, "ship", "", "the load model was built for another ship"}});
      }
      const strip::Matrix36 p = strip::section_motion_map(section.x);
      // Row 0 (shear): -d/dt int_fwd mu - U mu(x_c); row 1 (moment): -d/dt int_fwd (x - x_c) mu - U int_fwd mu.
      const std::array<double, 2> integral{cut.shear_weights[section.hull_index], cut.moment_weights[section.hull_index]};
      const std::array<double, 2> flux{cut.boundary_weights[section.hull_index], cut.shear_weights[section.hull_index]};
      for (int row = 0; row < 2; ++row) {
        const double cd = integral[row], cu = flux[row];
        if (cd == 0.0 && cu == 0.0) continue;
        const Eigen::RowVector3d a = section.added_mass_infinite.row(1);  // heave force row
        c.added_mass.row(row) += cd * a * p;
        c.damping.row(row) += -u * cd * a * slope + u * cu * a * p;
        c.stiffness.row(row) += -u * u * cu * a * slope;
        for (std::size_t n = 0; n < c.velocity_kernel.size(); ++n) {
          const Eigen::RowVector3d& k = section.heave_kernel[n];
          const Eigen::RowVector3d& lambda = section.heave_integrated_kernel[n];
          c.velocity_kernel[n].row(row) += cd * k * p + u * cu * lambda * p;
          c.displacement_kernel[n].row(row) += -u * cd * k * slope - u * u * cu * lambda * slope;
        }
      }
    }
    out.cuts.push_back(std::move(c));
  }
  return out;
}

ShipStateSpace::ShipStateSpace(const RadiationKernels& memory, const StateSpaceOptions& options) : infinite_(memory.infinite) {
  options.validate();
  // Entries below 1e-6 of the largest entry of their kernel family are left out (numerical zeros
  // of couplings that vanish by symmetry).
  for (int which = 0; which < 2; ++which) {
    double largest = 0.0;
    for (std::size_t n = 0; n < memory.samples(); ++n) {
      if (which == 1 && !memory.has_displacement_kernel()) break;
      const auto& kernel = which == 0 ? memory.velocity[n] : memory.displacement[n];
      largest = std::max(largest, kernel.cwiseAbs().maxCoeff());
    }
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) {
        if (which == 1 && !memory.has_displacement_kernel()) continue;
        std::vector<double> values(memory.samples());
        double entry_largest = 0.0;
        for (std::size_t n = 0; n < values.size(); ++n) {
          values[n] = which == 0 ? memory.velocity[n](k, j) : memory.displacement[n](k, j);
          entry_largest = std::max(entry_largest, std::abs(values[n]));
        }
        if (!(entry_largest > 1e-6 * largest)) continue;
        Entry e{k, j, which == 0,
                realise_kernel(values, memory.time_step, options, fmt::format("ship {}{}{}", which == 0 ? "K_v" : "K_d", k + 1, j + 1))};
        total_order_ += e.realisation.order();
        entries_.push_back(std::move(e));
      }
    }
  }
}

strip::Matrix6c ShipStateSpace::response(double omega) const {
  using complex = std::complex<double>;
  const complex i_omega(0.0, omega);
  strip::Matrix6c h = (omega * omega * infinite_.added_mass - infinite_.stiffness).cast<complex>() -
                      i_omega * infinite_.damping.cast<complex>();
  for (const auto& e : entries_) {
    // C (i omega - A)^-1 B = int K e^{-i omega t} dt of the realisation.
    h(e.row, e.column) -= (e.velocity ? i_omega : complex(1.0, 0.0)) * e.realisation.transfer(omega);
  }
  return h;
}

strip::Matrix6 ShipStateSpace::model_added_mass(double omega) const { return response(omega).real() / (omega * omega); }

strip::Matrix6 ShipStateSpace::model_damping(double omega) const { return -response(omega).imag() / omega; }

}  // namespace seastrip::memory
