#include "trig_lanes.hpp"

#include "../core/four_partial_sums.hpp"
#include "../core/vector_lanes.hpp"

namespace seastrip::memory::detail {
namespace {

[[gnu::always_inline]] inline void rotate_phases_body(double* __restrict cosines, double* __restrict sines, const double* __restrict step_cosines,
                                                      const double* __restrict step_sines, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const double c = cosines[i] * step_cosines[i] - sines[i] * step_sines[i];
    sines[i] = sines[i] * step_cosines[i] + cosines[i] * step_sines[i];
    cosines[i] = c;
  }
}

[[gnu::always_inline]] inline void weighted_sums_body(const double* __restrict weights, std::size_t rows, const double* __restrict x,
                                                      std::size_t count, double* __restrict out) {
  for (std::size_t e = 0; e < rows; ++e) out[e] = core::detail::dots_in_four_sums(weights + e * count, x, nullptr, static_cast<int>(count)).x;
}

[[gnu::always_inline]] inline void add_scaled_body(const double* __restrict values, std::size_t rows, const double* __restrict x, std::size_t count,
                                                   double* __restrict sums) {
  for (std::size_t e = 0; e < rows; ++e) {
    double* __restrict sum = sums + e * count;
    const double value = values[e];
    for (std::size_t i = 0; i < count; ++i) sum[i] += value * x[i];
  }
}

void rotate_phases_in_two_lanes(double* c, double* s, const double* sc, const double* ss, std::size_t count) { rotate_phases_body(c, s, sc, ss, count); }
void weighted_sums_in_two_lanes(const double* w, std::size_t rows, const double* x, std::size_t count, double* out) {
  weighted_sums_body(w, rows, x, count, out);
}
void add_scaled_in_two_lanes(const double* v, std::size_t rows, const double* x, std::size_t count, double* sums) { add_scaled_body(v, rows, x, count, sums); }

#if SEASTRIP_FOUR_LANE_BUILD
#define SEASTRIP_FOUR_LANES __attribute__((target("avx2"), flatten))  // no FMA: a fused product would round otherwise
#else
#define SEASTRIP_FOUR_LANES
#endif
SEASTRIP_FOUR_LANES void rotate_phases_in_four_lanes(double* c, double* s, const double* sc, const double* ss, std::size_t count) {
  rotate_phases_body(c, s, sc, ss, count);
}
SEASTRIP_FOUR_LANES void weighted_sums_in_four_lanes(const double* w, std::size_t rows, const double* x, std::size_t count, double* out) {
  weighted_sums_body(w, rows, x, count, out);
}
SEASTRIP_FOUR_LANES void add_scaled_in_four_lanes(const double* v, std::size_t rows, const double* x, std::size_t count, double* sums) {
  add_scaled_body(v, rows, x, count, sums);
}
#undef SEASTRIP_FOUR_LANES

}  // namespace

void rotate_phases(double* cosines, double* sines, const double* step_cosines, const double* step_sines, std::size_t count) {
  if (core::detail::four_lane_kernels()) {
    rotate_phases_in_four_lanes(cosines, sines, step_cosines, step_sines, count);
  } else {
    rotate_phases_in_two_lanes(cosines, sines, step_cosines, step_sines, count);
  }
}

void weighted_sums(const double* weights, std::size_t rows, const double* x, std::size_t count, double* out) {
  if (core::detail::four_lane_kernels()) {
    weighted_sums_in_four_lanes(weights, rows, x, count, out);
  } else {
    weighted_sums_in_two_lanes(weights, rows, x, count, out);
  }
}

void add_scaled(const double* values, std::size_t rows, const double* x, std::size_t count, double* sums) {
  if (core::detail::four_lane_kernels()) {
    add_scaled_in_four_lanes(values, rows, x, count, sums);
  } else {
    add_scaled_in_two_lanes(values, rows, x, count, sums);
  }
}

}  // namespace seastrip::memory::detail
