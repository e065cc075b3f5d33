#pragma once
// Private to the timedomain module: the memory integrals of a 6x6 radiation memory over the
// stored history, by product integration with the kernels sampled at half the time step (so that
// RK4's half-step stages fall on samples). Shared by the radiation convolution force model and
// the vertical load observer.
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "dot_products.hpp"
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

/// Product integration of int_0^T K(T - tau) y(tau) d tau with y linear over each step h and K
/// linear between its samples at h/2 (`K(lag)`, 0 beyond its end). A history point at lag l
/// (in samples) weighs h F(l), the kernel filtered by the hat of y's interpolation,
///   F(l) = 5/12 K(l) + 1/4 (K(l - 1) + K(l + 1)) + 1/24 (K(l - 2) + K(l + 2)),   l >= 2,
/// the sum of its older half (h/2) (5/12 K(l) + 1/2 K(l + 1) + 1/12 K(l + 2)) and its newer
/// half (the same towards l - 1, l - 2). The oldest point (t = 0) has only its newer half.
template <class Sample>
double hat_filtered(const Sample& K, std::size_t l) {
  if (l < 2) return 0.0;  // the interior lags are >= 2
  return 5.0 / 12.0 * K(l) + 0.25 * (K(l - 1) + K(l + 1)) + (K(l - 2) + K(l + 2)) / 24.0;
}
template <class Sample>
double older_half_hat(const Sample& K, std::size_t l, double h) {
  return 0.5 * h * (5.0 / 12.0 * K(l) + 0.5 * K(l + 1) + K(l + 2) / 12.0);
}
template <class Sample>
double newer_half_hat(const Sample& K, std::size_t l, double h) {
  return 0.5 * h * (5.0 / 12.0 * K(l) + 0.5 * K(l - 1) + K(l - 2) / 12.0);
}

/// The overlap of a run of `size` samples with the history points m = 0 .. n - 1 for the lags
/// 2 (q0 + n - m) + parity: the run's samples from `first` against the points from `oldest`,
/// `count` of them (none when count == 0).
struct HistoryOverlap {
  std::size_t first = 0, oldest = 0, count = 0;
};
inline HistoryOverlap history_overlap(std::size_t size, std::size_t q0, std::size_t n) {
  if (size == 0 || n == 0) return {};
  const std::size_t top = size - 1;                             // run[r] holds q = top - r
  const std::size_t oldest = q0 + n > top ? q0 + n - top : 0;  // q <= top
  if (oldest >= n) return {};
  return {top + oldest - q0 - n, oldest, n - oldest};
}

/// h sum_m F(2 (q0 + n - m) + parity) y_m over the history points m = 0 .. n - 1 whose lags lie
/// inside a run (F the run's samples, velocity and displacement kernels together, y the mode's
/// velocity and position): the interior of a product-integration sum, the ends corrected by the
/// caller. For several runs on one mode's history at once, out[i] for *runs[i]: each run's
/// velocity dot, then its displacement dot, added in that order (a run lacking a part skips
/// it), all the dots formed side by side (dots). The runs must have one length (their kernels
/// one sample count), as the runs of one kernel set have.
class HistoryDots {
 public:
  void compute(const std::vector<const KernelRun*>& runs, std::size_t q0, const std::vector<double>& velocity,
               const std::vector<double>& position, std::size_t n, double h, double* out) {
    velocity_kernels_.clear(), displacement_kernels_.clear();
    for (std::size_t i = 0; i < runs.size(); ++i) out[i] = 0.0;
    if (runs.empty()) return;
    const auto overlap = history_overlap(std::max(runs[0]->velocity.size(), runs[0]->displacement.size()), q0, n);
    if (overlap.count == 0) return;
    for (const KernelRun* run : runs) {
      if (!run->velocity.empty()) velocity_kernels_.push_back(run->velocity.data() + overlap.first);
      if (!run->displacement.empty()) displacement_kernels_.push_back(run->displacement.data() + overlap.first);
    }
    velocity_sums_.resize(velocity_kernels_.size());
    displacement_sums_.resize(displacement_kernels_.size());
    dots(velocity_kernels_.data(), velocity_kernels_.size(), velocity.data() + overlap.oldest, overlap.count, velocity_sums_.data());
    dots(displacement_kernels_.data(), displacement_kernels_.size(), position.data() + overlap.oldest, overlap.count,
         displacement_sums_.data());
    std::size_t v = 0, d = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      double sum = 0.0;  // the velocity part, then the displacement part
      if (!runs[i]->velocity.empty()) sum += velocity_sums_[v++];
      if (!runs[i]->displacement.empty()) sum += displacement_sums_[d++];
      out[i] = h * sum;
    }
  }

 private:
  std::vector<const double*> velocity_kernels_, displacement_kernels_;  // reused: no allocation once grown
  std::vector<double> velocity_sums_, displacement_sums_;
};

/// Runs on the same history (one mode, `column`) of one length, for HistoryDots: `runs[i]` is
/// entry `indices[i]` of the list they were grouped from.
struct RunGroup {
  int column = 0;
  std::vector<std::size_t> indices;
  std::vector<const KernelRun*> runs;
};

/// The runs grouped by mode and length, each group in the list's order.
inline std::vector<RunGroup> group_by_history(const std::vector<const KernelRun*>& runs) {
  std::vector<RunGroup> groups;
  const auto length = [](const KernelRun& run) { return std::max(run.velocity.size(), run.displacement.size()); };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](const RunGroup& g) {
      return g.column == runs[i]->column && length(*g.runs.front()) == length(*runs[i]);
    });
    if (group == groups.end()) group = groups.insert(groups.end(), RunGroup{runs[i]->column, {}, {}});
    group->indices.push_back(i);
    group->runs.push_back(runs[i]);
  }
  return groups;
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
