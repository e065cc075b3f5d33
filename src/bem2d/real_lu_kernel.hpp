#pragma once
// Private to bem2d: the LU factorisation with partial pivoting of a small dense real matrix (the
// section solver's influence matrices, tens to a few hundred unknowns), in two builds
// (vector_lanes.hpp) that give the same factors to the bit.

namespace seastrip::bem2d::detail {

/// P A = L U of the n x n column-major matrix `a` (leading dimension n), in place: L unit lower
/// below the diagonal, U on and above it; row k was exchanged with row transpositions[k] >= k
/// (LAPACK's ipiv, 0-based; Eigen's Transpositions). The pivot is the first entry of largest
/// magnitude in its column, as Eigen's and LAPACK's; a zero pivot leaves its column unscaled
/// (U singular: the solves then give non-finite values, which the condition bound reports).
void factorise_real_lu(double* a, int n, int* transpositions);

}  // namespace seastrip::bem2d::detail
