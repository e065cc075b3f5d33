#pragma once
// Private to the timedomain module: the section's convolutions over its stored velocity history
// (the radiation memory int K(t - tau) x'(tau) d tau and the radiated elevation beside the
// section int h(t - tau) x'(tau) d tau). The velocity is linear between the step nodes, and each
// kernel is integrated exactly against that hat basis (HatWeights), so the kernels' fast
// oscillations count even when the step is much longer than their sampling. The history part
// of every stage's sum is formed once per step (O(M)); each stage adds its provisional velocity.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace seastrip::timedomain::detail {

/// Weights W_i = int_0^T kernel(s) hat_i(s) ds of the piecewise-linear (hat) basis on the node
/// lags `lags` (ascending, lags[0] = 0): the convolution of the kernel with a velocity that is
/// linear between the nodes is then exactly sum_i W_i v_i. Composite Simpson with steps below
/// `resolution` (the kernel's own sampling).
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

/// One kernel's weights for the stages of a step: at fraction 0 and 1 the node lags are 0, h,
/// 2h, ... (the grid set); at 1/2 they are 0, h/2, 3h/2, ... (the half set).
struct HatWeights {
  std::vector<double> grid;        ///< G_m, m = M .. 1 (reversed, so the history dot products run forwards)
  std::vector<double> half;        ///< H_m, m = M .. 1 (reversed)
  double zero = 0.0;               ///< G_0 (the velocity at the stage)
  double half_provisional = 0.0;   ///< H weight of the provisional velocity at t_n + h/2
  double half_current = 0.0;       ///< H weight of v_n (lag h/2)
};

template <class Kernel>
HatWeights hat_kernel_weights(const Kernel& kernel, double end, double resolution, double h, std::size_t memory_length) {
  std::vector<double> grid_lags(memory_length + 1), half_lags(memory_length + 2);
  for (std::size_t m = 0; m <= memory_length; ++m) grid_lags[m] = static_cast<double>(m) * h;
  half_lags[0] = 0.0;
  for (std::size_t m = 0; m <= memory_length; ++m) half_lags[m + 1] = (static_cast<double>(m) + 0.5) * h;
  const auto grid = hat_weights(kernel, grid_lags, end, resolution);
  const auto half = hat_weights(kernel, half_lags, end, resolution);
  HatWeights w;
  w.zero = grid[0];
  w.half_provisional = half[0];
  w.half_current = half[1];
  w.grid.assign(memory_length, 0.0);
  w.half.assign(memory_length, 0.0);
  for (std::size_t i = 0; i < memory_length; ++i) {
    const std::size_t m = memory_length - i;  // m = M .. 1
    w.grid[i] = grid[m];
    w.half[i] = half[m + 1];
  }
  return w;
}

/// The velocities of the three modes at the step nodes, prefilled with the past (M nodes
/// before t = 0: zero from rest, the periodic solution from the frequency domain).
class SectionVelocityHistory {
 public:
  SectionVelocityHistory(std::size_t memory_length, std::size_t steps, double h,
                         const std::function<Eigen::Vector3d(double)>& past)
      : memory_length_(memory_length) {
    for (auto& mode : velocity_) mode.assign(memory_length + steps + 2, 0.0);
    if (!past) return;
    for (std::size_t i = 0; i < memory_length; ++i) {
      const Eigen::Vector3d v = past(-static_cast<double>(memory_length - i) * h);
      for (int j = 0; j < 3; ++j) velocity_[j][i] = v(j);
    }
  }

  /// v_n, stored after the step to t_n (n = 0: the initial velocity).
  void store(std::size_t n, const Eigen::Vector3d& v) {
    for (int j = 0; j < 3; ++j) velocity_[j][memory_length_ + n] = v(j);
  }

  /// The history parts of step n -> n + 1: [0] sum_{m>=1} G_m v_{n-m}, [1] sum_{m>=1} G_m
  /// v_{n+1-m} (the lags of fraction 1), [2] sum_{m>=1} H_m v_{n-m} (only with `half_steps`).
  [[nodiscard]] std::array<double, 3> sums(const HatWeights& w, int mode, std::size_t n, bool half_steps) const {
    const std::size_t first = n;  // index of v_{n-M}
    const auto& h = velocity_[static_cast<std::size_t>(mode)];
    return {dot(w.grid, h, first), dot(w.grid, h, first + 1), half_steps ? dot(w.half, h, first) : 0.0};
  }

 private:
  static double dot(const std::vector<double>& kernel, const std::vector<double>& history, std::size_t first) {
    const Eigen::Map<const Eigen::VectorXd> k(kernel.data(), static_cast<Eigen::Index>(kernel.size()));
    const Eigen::Map<const Eigen::VectorXd> v(history.data() + first, static_cast<Eigen::Index>(kernel.size()));
    return k.dot(v);
  }
  std::size_t memory_length_;
  std::array<std::vector<double>, 3> velocity_;
};

/// The convolution at stage `fraction` (0, 1/2 or 1) from the step's history sums, the
/// provisional velocity at the stage and v_n.
inline double convolution_at(double fraction, const std::array<double, 3>& sums, const HatWeights& w, double provisional,
                             double current) {
  if (fraction == 0.0) return w.zero * current + sums[0];
  if (fraction == 1.0) return w.zero * provisional + sums[1];
  return w.half_provisional * provisional + w.half_current * current + sums[2];
}

}  // namespace seastrip::timedomain::detail
