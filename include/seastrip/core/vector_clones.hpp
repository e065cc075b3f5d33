#pragma once
/// \file
/// SEASTRIP_VECTOR_CLONES: marks a hot loop kernel to be compiled twice on x86-64 with GCC, for
/// the baseline instruction set (SSE2) and with FMA (which brings 256-bit AVX; Haswell and later,
/// chosen by feature, not by processor model as "arch=" clones are); the
/// loader picks the version the processor runs (GCC function multiversioning, glibc ifunc), so the
/// binaries stay portable while the time-stepping kernels (memory convolutions, depth-profile
/// series, profile coefficients) use 4-wide vectors where available. Elsewhere it is empty.
/// Results of the two versions differ by rounding only (fused multiply-adds).

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
#define SEASTRIP_VECTOR_CLONES __attribute__((target_clones("fma", "default")))
#else
#define SEASTRIP_VECTOR_CLONES
#endif
