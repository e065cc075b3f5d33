#pragma once
// Private to the memory module: the loops over a section's frequencies that the K(t) tabulation
// and the Kramers-Kronig report run at every sample, in two builds (core/vector_lanes.hpp) that
// give the same results to the bit: each lane's operations are the scalar loop's, and the sums
// are four fixed partial sums in either build.
#include <cstddef>

namespace seastrip::memory::detail {

/// One step of the phases e^{i omega_i n dt} -> e^{i omega_i (n + 1) dt}, in place:
/// (c, s) <- (c cs - s ss, s cs + c ss) with the steps' (cs, ss) = (cos, sin)(omega_i dt).
void rotate_phases(double* cosines, double* sines, const double* step_cosines, const double* step_sines, std::size_t count);

/// out[e] = sum_i weights[e * count + i] x[i] for e < rows, each sum in four partial sums over
/// i mod 4 added as (s0 + s1) + (s2 + s3).
void weighted_sums(const double* weights, std::size_t rows, const double* x, std::size_t count, double* out);

/// sums[e * count + i] += values[e] x[i] for e < rows and i < count.
void add_scaled(const double* values, std::size_t rows, const double* x, std::size_t count, double* sums);

}  // namespace seastrip::memory::detail
