#pragma once
// Private to the library: dot products in four partial sums of a fixed order, so that a kernel's
// two builds (vector_lanes.hpp) give the same bits whatever their vector width (bem2d's real LU
// solves, the memory's telescoped sums).

namespace seastrip::core::detail {

// sum_i a_i x_i and sum_i a_i y_i over [0, count) (y may be null), each in four partial sums
// added as (s0 + s1) + (s2 + s3): the same order in any vector width; a's entries loaded once for
// both.
struct TwoDots {
  double x = 0.0, y = 0.0;
};
[[gnu::always_inline]] inline TwoDots dots_in_four_sums(const double* __restrict a, const double* __restrict x, const double* __restrict y,
                                                        int count) {
  double x0 = 0.0, x1 = 0.0, x2 = 0.0, x3 = 0.0, y0 = 0.0, y1 = 0.0, y2 = 0.0, y3 = 0.0;
  int i = 0;
  for (; i + 3 < count; i += 4) {
    x0 += a[i] * x[i], x1 += a[i + 1] * x[i + 1], x2 += a[i + 2] * x[i + 2], x3 += a[i + 3] * x[i + 3];
    if (y != nullptr) y0 += a[i] * y[i], y1 += a[i + 1] * y[i + 1], y2 += a[i + 2] * y[i + 2], y3 += a[i + 3] * y[i + 3];
  }
  for (; i < count; ++i) {
    x0 += a[i] * x[i];
    if (y != nullptr) y0 += a[i] * y[i];
  }
  return {(x0 + x1) + (x2 + x3), (y0 + y1) + (y2 + y3)};
}

}  // namespace seastrip::core::detail
