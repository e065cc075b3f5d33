#pragma once
// Private to the timedomain module: dot products of several vectors, the time-stepping kernels'
// sums (the memory convolutions' history sums, the depth profiles' coefficients), compiled for
// FMA/AVX as well (core/vector_clones.hpp).
#include <cstddef>

#include "seastrip/core/vector_clones.hpp"

namespace seastrip::timedomain::detail {

SEASTRIP_VECTOR_CLONES inline double dot(const double* a, const double* x, std::size_t count) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (std::size_t i = 0; i < count; ++i) sum += a[i] * x[i];
  return sum;
}

// dot(a[k], x, count) for two, three or four vectors a[k] against one x, each sum in dot's own
// order (one vector accumulator per a[k], the same lanes), so to the bit. One running sum is
// latency-bound, a multiply-add waiting for the one before; independent sums run side by side
// and share the loads of x.
SEASTRIP_VECTOR_CLONES inline void dot2(const double* const* a, const double* x, std::size_t count, double* sums) {
  const double *a0 = a[0], *a1 = a[1];
  double s0 = 0.0, s1 = 0.0;
#pragma omp simd reduction(+ : s0, s1)
  for (std::size_t i = 0; i < count; ++i) {
    s0 += a0[i] * x[i];
    s1 += a1[i] * x[i];
  }
  sums[0] = s0, sums[1] = s1;
}
SEASTRIP_VECTOR_CLONES inline void dot3(const double* const* a, const double* x, std::size_t count, double* sums) {
  const double *a0 = a[0], *a1 = a[1], *a2 = a[2];
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2)
  for (std::size_t i = 0; i < count; ++i) {
    s0 += a0[i] * x[i];
    s1 += a1[i] * x[i];
    s2 += a2[i] * x[i];
  }
  sums[0] = s0, sums[1] = s1, sums[2] = s2;
}
SEASTRIP_VECTOR_CLONES inline void dot4(const double* const* a, const double* x, std::size_t count, double* sums) {
  const double *a0 = a[0], *a1 = a[1], *a2 = a[2], *a3 = a[3];
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
  for (std::size_t i = 0; i < count; ++i) {
    s0 += a0[i] * x[i];
    s1 += a1[i] * x[i];
    s2 += a2[i] * x[i];
    s3 += a3[i] * x[i];
  }
  sums[0] = s0, sums[1] = s1, sums[2] = s2, sums[3] = s3;
}

/// sums[k] = dot(kernels[k], x, count) for any number of vectors, four at a time.
inline void dots(const double* const* kernels, std::size_t kernel_count, const double* x, std::size_t count, double* sums) {
  std::size_t k = 0;
  for (; k + 4 <= kernel_count; k += 4) dot4(kernels + k, x, count, sums + k);
  if (kernel_count - k == 3) dot3(kernels + k, x, count, sums + k);
  if (kernel_count - k == 2) dot2(kernels + k, x, count, sums + k);
  if (kernel_count - k == 1) sums[k] = dot(kernels[k], x, count);
}

}  // namespace seastrip::timedomain::detail
