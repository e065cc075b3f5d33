#pragma once
// Private to the library: which build of the kernels that have two runs (bem2d's node terms and
// real LU, the memory's loops over a section's frequencies). Their four-lane build is compiled
// for AVX2 (without FMA, so that each lane's operations round as in the two-lane build and the
// results are the same to the bit on any x86-64 processor), and it runs where the processor has
// AVX2.

namespace seastrip::core::detail {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define SEASTRIP_FOUR_LANE_BUILD 1
#else
#define SEASTRIP_FOUR_LANE_BUILD 0
#endif

/// Whether the four-lane build runs: it was compiled, the processor has AVX2, and
/// allow_four_lane_kernels(false) has not turned it off.
[[nodiscard]] bool four_lane_kernels();

/// For tests that compare the builds: false makes every kernel run its two-lane build, true
/// lets the four-lane build run again where it can. Not for use while solvers run.
void allow_four_lane_kernels(bool allowed);

}  // namespace seastrip::core::detail
