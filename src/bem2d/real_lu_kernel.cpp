#include "real_lu_kernel.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

#include "../core/four_partial_sums.hpp"
#include "../core/vector_lanes.hpp"

namespace seastrip::bem2d::detail {
namespace {

// Column k, brought up to date by the previous steps: its pivot, the row exchange across the
// whole matrix, and the multipliers l_ik = a_ik / a_kk.
inline void pivot_column(double* a, int n, int k, int* transpositions) {
  double* column = a + static_cast<std::ptrdiff_t>(k) * n;
  int pivot_row = k;
  double largest = std::abs(column[k]);
  for (int i = k + 1; i < n; ++i) {
    if (std::abs(column[i]) > largest) largest = std::abs(column[i]), pivot_row = i;
  }
  transpositions[k] = pivot_row;
  if (pivot_row != k) {
    for (int j = 0; j < n; ++j) std::swap(a[static_cast<std::ptrdiff_t>(j) * n + k], a[static_cast<std::ptrdiff_t>(j) * n + pivot_row]);
  }
  const double pivot = column[k];
  if (pivot == 0.0) return;
  for (int i = k + 1; i < n; ++i) column[i] /= pivot;
}

// Right-looking elimination, two pivot steps per sweep of the trailing columns:
//   a_ij <- (a_ij - l_ik u_kj) - l_i,k+1 u_k+1,j,
// the two rank-1 updates' operations in their order, so the factors are those of one step at a
// time to the bit, with half the trailing matrix's loads and stores. (Eigen's blocked kernel,
// which the solver used before, sums its block products in another order. Against it, measured:
// in four lanes 49 % faster at 39 unknowns, 44 % at 78 and 28 % at 156; in two lanes 40 %, 25 %
// and about even.) Row
// exchanges of step k + 1 reach trailing columns before step k's update does, which is the same:
// the update acts on each row alike.
[[gnu::always_inline]] inline void factorise_two_steps_per_sweep(double* a, int n, int* transpositions) {
  int k = 0;
  for (; k + 1 < n; k += 2) {
    pivot_column(a, n, k, transpositions);
    const double* first = a + static_cast<std::ptrdiff_t>(k) * n;
    double* second = a + static_cast<std::ptrdiff_t>(k + 1) * n;
    const double second_u = second[k];
    for (int i = k + 1; i < n; ++i) second[i] -= first[i] * second_u;
    pivot_column(a, n, k + 1, transpositions);
    for (int j = k + 2; j < n; ++j) {
      double* column = a + static_cast<std::ptrdiff_t>(j) * n;
      const double u_first = column[k];
      column[k + 1] -= first[k + 1] * u_first;
      const double u_second = column[k + 1];
      for (int i = k + 2; i < n; ++i) column[i] = (column[i] - first[i] * u_first) - second[i] * u_second;
    }
  }
  if (k < n) pivot_column(a, n, k, transpositions);
}

void factorise_in_two_lanes(double* a, int n, int* transpositions) { factorise_two_steps_per_sweep(a, n, transpositions); }

#if SEASTRIP_FOUR_LANE_BUILD
__attribute__((target("avx2"), flatten))  // no FMA: a fused product would round otherwise
#endif
void factorise_in_four_lanes(double* a, int n, int* transpositions) {
  factorise_two_steps_per_sweep(a, n, transpositions);
}

// Forward and back substitution of two right-hand sides at once (`second` may be null: one),
// so that each factor entry is loaded once for both.
[[gnu::always_inline]] inline void substitute_by_columns(const double* __restrict lu, int n, double* __restrict first,
                                                         double* __restrict second) {
  for (int k = 0; k < n; ++k) {
    const double* __restrict l = lu + static_cast<std::ptrdiff_t>(k) * n;
    const double x = first[k];
    if (second == nullptr) {
      for (int i = k + 1; i < n; ++i) first[i] -= l[i] * x;
      continue;
    }
    const double y = second[k];
    for (int i = k + 1; i < n; ++i) first[i] -= l[i] * x, second[i] -= l[i] * y;
  }
  for (int k = n - 1; k >= 0; --k) {
    const double* __restrict u = lu + static_cast<std::ptrdiff_t>(k) * n;
    first[k] /= u[k];
    const double x = first[k];
    if (second == nullptr) {
      for (int i = 0; i < k; ++i) first[i] -= u[i] * x;
      continue;
    }
    second[k] /= u[k];
    const double y = second[k];
    for (int i = 0; i < k; ++i) first[i] -= u[i] * x, second[i] -= u[i] * y;
  }
}

[[gnu::always_inline]] inline void solve_by_columns(const double* lu, int n, const int* transpositions, double* columns, int count,
                                                    std::ptrdiff_t stride) {
  for (int c = 0; c < count; ++c) {
    double* x = columns + c * stride;
    for (int k = 0; k < n; ++k) std::swap(x[k], x[transpositions[k]]);  // P b, as Eigen's Transpositions
  }
  int c = 0;
  for (; c + 1 < count; c += 2) substitute_by_columns(lu, n, columns + c * stride, columns + (c + 1) * stride);
  if (c < count) substitute_by_columns(lu, n, columns + c * stride, nullptr);
}

// U^T w = b: w_k = (b_k - sum_{i<k} u_ik w_i) / u_kk, u_ik down column k of U; then L^T y = w:
// y_k = w_k - sum_{i>k} l_ik y_i, l_ik down column k of L; then P^T y. Two right-hand sides at
// once (`second` may be null).
[[gnu::always_inline]] inline void substitute_transposed(const double* lu, int n, const int* transpositions, double* first, double* second) {
  for (int k = 0; k < n; ++k) {
    const double* u = lu + static_cast<std::ptrdiff_t>(k) * n;
    const core::detail::TwoDots d = core::detail::dots_in_four_sums(u, first, second, k);
    first[k] = (first[k] - d.x) / u[k];
    if (second != nullptr) second[k] = (second[k] - d.y) / u[k];
  }
  for (int k = n - 2; k >= 0; --k) {
    const double* l = lu + static_cast<std::ptrdiff_t>(k) * n + k + 1;
    const core::detail::TwoDots d = core::detail::dots_in_four_sums(l, first + k + 1, second == nullptr ? nullptr : second + k + 1, n - 1 - k);
    first[k] -= d.x;
    if (second != nullptr) second[k] -= d.y;
  }
  for (int k = n - 1; k >= 0; --k) {
    std::swap(first[k], first[transpositions[k]]);
    if (second != nullptr) std::swap(second[k], second[transpositions[k]]);
  }
}

[[gnu::always_inline]] inline void solve_transposed_by_columns(const double* lu, int n, const int* transpositions, double* columns, int count,
                                                               std::ptrdiff_t stride) {
  int c = 0;
  for (; c + 1 < count; c += 2) substitute_transposed(lu, n, transpositions, columns + c * stride, columns + (c + 1) * stride);
  if (c < count) substitute_transposed(lu, n, transpositions, columns + c * stride, nullptr);
}

void solve_in_two_lanes(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  solve_by_columns(lu, n, transpositions, columns, count, stride);
}
void solve_transposed_in_two_lanes(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  solve_transposed_by_columns(lu, n, transpositions, columns, count, stride);
}

#if SEASTRIP_FOUR_LANE_BUILD
__attribute__((target("avx2"), flatten))  // no FMA
#endif
void solve_in_four_lanes(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  solve_by_columns(lu, n, transpositions, columns, count, stride);
}

#if SEASTRIP_FOUR_LANE_BUILD
__attribute__((target("avx2"), flatten))  // no FMA
#endif
void solve_transposed_in_four_lanes(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  solve_transposed_by_columns(lu, n, transpositions, columns, count, stride);
}

}  // namespace

void solve_real_lu(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  if (core::detail::four_lane_kernels()) {
    solve_in_four_lanes(lu, n, transpositions, columns, count, stride);
  } else {
    solve_in_two_lanes(lu, n, transpositions, columns, count, stride);
  }
}

void solve_transposed_real_lu(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride) {
  if (core::detail::four_lane_kernels()) {
    solve_transposed_in_four_lanes(lu, n, transpositions, columns, count, stride);
  } else {
    solve_transposed_in_two_lanes(lu, n, transpositions, columns, count, stride);
  }
}

void factorise_real_lu(double* a, int n, int* transpositions) {
  if (core::detail::four_lane_kernels()) {
    factorise_in_four_lanes(a, n, transpositions);
  } else {
    factorise_in_two_lanes(a, n, transpositions);
  }
}

}  // namespace seastrip::bem2d::detail
