#pragma once
// Private to bem2d: the LU factorisation with partial pivoting of a small dense real matrix (the
// section solver's influence matrices, tens to a few hundred unknowns) and its solves of a few
// right-hand sides, in two builds (core/vector_lanes.hpp) that give the same factors and solutions to
// the bit. (Eigen's blocked triangular solves spent more on packing than on products at these
// sizes: with these, the 60-panel half-section 0.465 -> 0.444 ms, the S-175 memory 630 -> 612 ms.)

#include <cstddef>

namespace seastrip::bem2d::detail {

/// P A = L U of the n x n column-major matrix `a` (leading dimension n), in place: L unit lower
/// below the diagonal, U on and above it; row k was exchanged with row transpositions[k] >= k
/// (LAPACK's ipiv, 0-based; Eigen's Transpositions). The pivot is the first entry of largest
/// magnitude in its column, as Eigen's and LAPACK's; a zero pivot leaves its column unscaled
/// (U singular: the solves then give non-finite values, which the condition bound reports).
void factorise_real_lu(double* a, int n, int* transpositions);

/// Solves A X = B in place from factorise_real_lu's factors `lu` and `transpositions`: `columns`
/// holds the n x count right-hand sides (column-major, leading dimension `stride`) on entry and
/// the solutions on return. The row interchanges, then L (unit lower) and U by columns,
/// x_i -= l_ik x_k below k and x_k /= u_kk, x_i -= u_ik x_k above it. No value's operations
/// depend on the vector width, so both builds give the same bits.
void solve_real_lu(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride);

/// Solves A^T X = B in place likewise: U^T w = b, L^T y = w, both by dot products with the
/// factors' contiguous columns (four partial sums in a fixed order, the same bits in both
/// builds), then the row interchanges undone.
void solve_transposed_real_lu(const double* lu, int n, const int* transpositions, double* columns, int count, std::ptrdiff_t stride);

}  // namespace seastrip::bem2d::detail
