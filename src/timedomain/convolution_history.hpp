#pragma once
// Private to the timedomain module: the memory integrals of a 6x6 radiation memory over the
// stored history, by the trapezoidal rule with the kernels sampled at half the time step (so that
// RK4's half-step stages fall on samples). Shared by the ship simulator and the radiation
// convolution force model.
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "seastrip/core/vector_clones.hpp"
#include "seastrip/memory/radiation_kernels.hpp"

namespace seastrip::timedomain::detail {

/// One kernel entry's samples at even (parity 0) or odd (parity 1) lags in reverse,
/// velocity[r] = K_v(2 (top - r) + parity), for dot products with a contiguous history. A
/// kernel that is zero at every lag (many K_d entries) stays empty and costs nothing.
struct KernelRun {
  int row = 0, column = 0;
  std::vector<double> velocity, displacement;
};

template <class Sample>
KernelRun kernel_run(int row, int column, std::size_t parity, std::size_t samples, const Sample& sample) {
  KernelRun run{row, column, {}, {}};
  if (samples <= parity) return run;
  const std::size_t top = (samples - 1 - parity) / 2;  // largest i with 2 i + parity < samples
  bool any_velocity = false, any_displacement = false;
  for (std::size_t r = 0; r <= top; ++r) {
    run.velocity.push_back(sample(2 * (top - r) + parity, true));
    run.displacement.push_back(sample(2 * (top - r) + parity, false));
    any_velocity |= run.velocity.back() != 0.0;
    any_displacement |= run.displacement.back() != 0.0;
  }
  if (!any_velocity) run.velocity.clear();
  if (!any_displacement) run.displacement.clear();
  return run;
}

SEASTRIP_VECTOR_CLONES inline double dot(const double* a, const double* x, std::size_t count) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (std::size_t i = 0; i < count; ++i) sum += a[i] * x[i];
  return sum;
}

/// Trapezoidal sum over the history y_0..y_n of sum_i w K(2 i + parity + 2 skip) y_{n-i} (lags
/// below the kernel's length; w = h, h/2 at i = 0 and at m = 0, so 0 for n = 0), the velocity
/// and displacement kernels of one run together.
inline double history_sum(const KernelRun& run, std::size_t skip, const std::vector<double>& velocity,
                          const std::vector<double>& position, std::size_t n, double h) {
  const std::size_t size = std::max(run.velocity.size(), run.displacement.size());
  if (size <= skip) return 0.0;
  const std::size_t top = size - 1 - skip;         // sample of i = 0
  const std::size_t count = std::min(n, top) + 1;  // i = 0 .. count - 1
  const std::size_t first = top + 1 - count;       // sample of the oldest term
  const std::size_t oldest = n + 1 - count;
  double sum = 0.0;
  // One kernel against its history: the dot product, minus half of its two end terms.
  const auto add = [&](const std::vector<double>& kernel, const std::vector<double>& history) {
    if (kernel.empty()) return;
    const double* k = kernel.data();
    sum += dot(k + first, history.data() + oldest, count) - 0.5 * k[top] * history[n];
    if (oldest == 0) sum -= 0.5 * k[first] * history[0];
  };
  add(run.velocity, velocity);
  add(run.displacement, position);
  return h * sum;
}

/// The entries (k, j) of the kernels that are not identically zero.
inline std::vector<std::pair<int, int>> active_entries(const memory::RadiationKernels& kernels) {
  std::vector<std::pair<int, int>> active;
  for (int k = 0; k < 6; ++k) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (std::size_t n = 0; n < kernels.samples() && !any; ++n) {
        any = kernels.velocity[n](k, j) != 0.0 || (kernels.has_displacement_kernel() && kernels.displacement[n](k, j) != 0.0);
      }
      if (any) active.emplace_back(k, j);
    }
  }
  return active;
}

/// K_v (velocity) or K_d of entry (k, j) at a lag, 0 without a displacement kernel.
inline double kernel_sample(const memory::RadiationKernels& kernels, int k, int j, std::size_t lag, bool velocity) {
  if (velocity) return kernels.velocity[lag](k, j);
  return kernels.has_displacement_kernel() ? kernels.displacement[lag](k, j) : 0.0;
}

}  // namespace seastrip::timedomain::detail
