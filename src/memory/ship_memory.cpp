#include "seastrip/memory/ship_memory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kernel_transforms.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip::memory {
namespace {

// Scale of entry (k, j): rotations are made comparable with translations through the length.
double entry_unit(int k, int j, double length) {
  return (k >= 3 ? length : 1.0) * (j >= 3 ? length : 1.0);
}

}  // namespace

std::vector<double> ship_frequency_grid(const strip::ShipModel& ship, int count) {
  const double g = ship.options().gravity;
  const double reference = std::sqrt(g / ship.length());
  double longest_panel = 0.0;
  for (const auto& st : ship.stations()) {
    const auto* coarse = st.solver->coarse_mesh_solver();
    for (const auto& p : (coarse != nullptr ? coarse : st.solver.get())->hull_panels()) {
      longest_panel = std::max(longest_panel, p.length);
    }
  }
  const double resolved = std::sqrt(g * 2.0 * pi / (6.0 * longest_panel));
  const double high = std::min(12.0 * reference, resolved);
  const double low = 0.05 * reference;
  std::vector<double> omegas;
  for (int i = 0; i < count; ++i) omegas.push_back(low + (high - low) * i / (count - 1));
  return omegas;
}

ShipRadiationData compute_ship_radiation_data(const strip::ShipModel& ship, double speed, const std::vector<double>& omegas) {
  if (omegas.size() < 8) {
    throw InputError({{"ship radiation memory", 0, "frequencies", std::to_string(omegas.size()), "need at least 8"}});
  }
  for (std::size_t i = 1; i < omegas.size(); ++i) {
    if (!(omegas[i] > omegas[i - 1])) {
      throw InputError({{"ship radiation memory", 0, "frequencies", fmt::format("{:g}", omegas[i]), "must increase"}});
    }
  }
  ShipRadiationData data;
  data.speed = speed;
  data.omegas = omegas;
  data.length = ship.length();
  for (const auto& c : strip::radiation_coefficients(ship, omegas, speed)) {
    data.added_mass.push_back(c.added_mass);
    data.damping.push_back(c.damping);
  }
  data.infinite = strip::infinite_frequency_terms(ship, speed);
  return data;
}

ShipRetardation::ShipRetardation(const ShipRadiationData& data, const RetardationOptions& options)
    : kernels_(36), active_(36, false), infinite_(data.infinite) {
  options.validate();
  if (data.omegas.size() < 8 || data.damping.size() != data.omegas.size()) {
    throw InputError({{"ship radiation memory", 0, "frequencies", std::to_string(data.omegas.size()),
                       "need at least 8 frequencies with coefficients"}});
  }
  const double omega_max = data.omegas.back();
  dt_ = options.time_step > 0.0 ? options.time_step : pi / (32.0 * omega_max);
  std::vector<std::vector<double>> b(36);
  std::vector<Tail> tails(36);
  double overall = 0.0;
  for (const auto& m : data.damping) {
    for (int kj = 0; kj < 36; ++kj) overall = std::max(overall, std::abs(m(kj / 6, kj % 6)) / entry_unit(kj / 6, kj % 6, data.length));
  }
  double peak = 0.0, peak_omega = data.omegas.front();
  for (int kj = 0; kj < 36; ++kj) {
    const int k = kj / 6, j = kj % 6;
    auto& values = b[static_cast<std::size_t>(kj)];
    values.resize(data.omegas.size());
    double scale = 0.0;
    for (std::size_t i = 0; i < data.omegas.size(); ++i) {
      values[i] = data.damping[i](k, j) - data.infinite.damping(k, j);
      scale = std::max(scale, std::abs(data.damping[i](k, j)) / entry_unit(k, j, data.length));
    }
    active_[static_cast<std::size_t>(kj)] = scale > 1e-6 * overall;
    if (!active_[static_cast<std::size_t>(kj)]) continue;
    tails[static_cast<std::size_t>(kj)] = fit_tail(data.omegas, values);
    if (k == j) {
      for (std::size_t i = 0; i < data.omegas.size(); ++i) {
        if (std::abs(values[i]) / entry_unit(k, j, data.length) > peak) {
          peak = std::abs(values[i]) / entry_unit(k, j, data.length);
          peak_omega = data.omegas[i];
        }
      }
    }
  }
  const double window = options.maximum_time > 0.0 ? options.maximum_time : 60.0 * 2.0 * pi / peak_omega;
  const auto total = static_cast<std::size_t>(std::ceil(window / dt_)) + 1;
  detail::tabulate_kernels(data.omegas, b, tails, active_, dt_, total, kernels_, {}, options.relative_cutoff);
  samples_ = detail::cutoff_samples(kernels_, active_, options.relative_cutoff);
  for (std::size_t kj = 0; kj < kernels_.size(); ++kj) {
    if (active_[kj]) kernels_[kj].resize(samples_);  // the others are zero and stay empty
  }
}

strip::Matrix6 ShipRetardation::rebuilt_added_mass(double omega) const {
  strip::Matrix6 a = infinite_.added_mass - infinite_.stiffness / (omega * omega);
  for (std::size_t kj = 0; kj < 36; ++kj) {
    if (active_[kj]) a(static_cast<Eigen::Index>(kj / 6), static_cast<Eigen::Index>(kj % 6)) -= detail::fourier_of_samples(kernels_[kj], dt_, omega).second / omega;
  }
  return a;
}

strip::Matrix6 ShipRetardation::rebuilt_damping(double omega) const {
  strip::Matrix6 b = infinite_.damping;
  for (std::size_t kj = 0; kj < 36; ++kj) {
    if (active_[kj]) b(static_cast<Eigen::Index>(kj / 6), static_cast<Eigen::Index>(kj % 6)) += detail::fourier_of_samples(kernels_[kj], dt_, omega).first;
  }
  return b;
}

std::vector<KramersKronigError> ShipRetardation::kramers_kronig(const ShipRadiationData& data, double minimum_omega) const {
  std::vector<KramersKronigError> errors;
  std::vector<strip::Matrix6> a, b;
  for (double omega : data.omegas) {
    a.push_back(rebuilt_added_mass(omega));
    b.push_back(rebuilt_damping(omega));
  }
  for (int kj = 0; kj < 36; ++kj) {
    if (!active_[static_cast<std::size_t>(kj)]) continue;
    const int k = kj / 6, j = kj % 6;
    errors.push_back({k, j,
                      detail::relative_error(data.omegas, minimum_omega, [&](std::size_t i) { return data.added_mass[i](k, j); },
                                             [&](std::size_t i) { return a[i](k, j); }),
                      detail::relative_error(data.omegas, minimum_omega, [&](std::size_t i) { return data.damping[i](k, j); },
                                             [&](std::size_t i) { return b[i](k, j); })});
  }
  return errors;
}

}  // namespace seastrip::memory
