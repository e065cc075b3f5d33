#pragma once
// Private to the memory module: the exact transforms behind every retardation function.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/memory/retardation.hpp"

namespace seastrip::memory::detail {

/// int_0^inf f(omega) cos(omega t) d omega for f linear between ascending frequencies, linear from
/// (0, f_zero) to the first one, plus the analytic tail; cos_table/sin_table hold cos, sin(omega_i t).
double cosine_transform(const std::vector<double>& omegas, const std::vector<double>& values, double f_zero,
                        const Tail& tail, double t, const std::vector<double>& cos_table,
                        const std::vector<double>& sin_table);

/// int_0^T f(t) {cos, sin}(omega t) dt of a piecewise-linear f sampled every dt, exactly.
std::pair<double, double> fourier_of_samples(const std::vector<double>& f, double dt, double omega);

/// cos(omega_i t), sin(omega_i t) for all omegas.
void trig_tables(const std::vector<double>& omegas, double t, std::vector<double>& c, std::vector<double>& s);

/// Tabulates K_kj(n dt) = (2/pi) int_0^inf b_kj cos(omega n dt) d omega for n < total, for every
/// active entry (b linear from `at_zero[kj]` at omega = 0 to the first frequency, 0 when
/// `at_zero` is empty; analytic tails), into `kernels` (resized to total).
template <class Kernels, class Values, class Tails, class Active>
void tabulate_kernels(const std::vector<double>& omegas, const Values& b, const Tails& tails, const Active& active,
                      double dt, std::size_t total, Kernels& kernels, const std::vector<double>& at_zero = {}) {
  for (auto& kernel : kernels) kernel.assign(total, 0.0);
  std::vector<double> cos_table, sin_table;
  for (std::size_t n = 0; n < total; ++n) {
    const double t = static_cast<double>(n) * dt;
    trig_tables(omegas, t, cos_table, sin_table);
    for (std::size_t kj = 0; kj < kernels.size(); ++kj) {
      if (!active[kj]) continue;
      const double zero = at_zero.empty() ? 0.0 : at_zero[kj];
      kernels[kj][n] = 2.0 / pi * cosine_transform(omegas, b[kj], zero, tails[kj], t, cos_table, sin_table);
    }
  }
}

/// Samples of the kernels to keep: up to one past the last time any active kernel exceeds
/// `relative_cutoff` of its own maximum (at least 2, at most all).
template <class Kernels, class Active>
std::size_t cutoff_samples(const Kernels& kernels, const Active& active, double relative_cutoff) {
  std::size_t last = 1;
  std::size_t total = 0;
  for (std::size_t kj = 0; kj < kernels.size(); ++kj) {
    total = std::max(total, kernels[kj].size());
    if (!active[kj]) continue;
    double maximum = 0.0;
    for (double v : kernels[kj]) maximum = std::max(maximum, std::abs(v));
    for (std::size_t n = kernels[kj].size(); n-- > 0;) {
      if (std::abs(kernels[kj][n]) > relative_cutoff * maximum) {
        last = std::max(last, n + 1);
        break;
      }
    }
  }
  return std::min(total, last + 1);
}

/// max |model(i) - reference(i)| / max |reference(i)| over the frequencies >= minimum_omega
/// (0 when the reference is 0 there).
template <class Reference, class Model>
double relative_error(const std::vector<double>& omegas, double minimum_omega, Reference&& reference, Model&& model) {
  double scale = 0.0, error = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (omegas[i] < minimum_omega) continue;
    scale = std::max(scale, std::abs(reference(i)));
    error = std::max(error, std::abs(model(i) - reference(i)));
  }
  return scale > 0.0 ? error / scale : 0.0;
}

}  // namespace seastrip::memory::detail
