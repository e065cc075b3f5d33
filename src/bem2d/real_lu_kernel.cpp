#include "real_lu_kernel.hpp"

#include <cmath>
#include <cstddef>
#include <utility>

#include "vector_lanes.hpp"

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

#if SEASTRIP_BEM2D_FOUR_LANE_BUILD
__attribute__((target("avx2"), flatten))  // no FMA: a fused product would round otherwise
#endif
void factorise_in_four_lanes(double* a, int n, int* transpositions) {
  factorise_two_steps_per_sweep(a, n, transpositions);
}

}  // namespace

void factorise_real_lu(double* a, int n, int* transpositions) {
  if (four_lane_kernels()) {
    factorise_in_four_lanes(a, n, transpositions);
  } else {
    factorise_in_two_lanes(a, n, transpositions);
  }
}

}  // namespace seastrip::bem2d::detail
