#pragma once
// Private to bem2d: the table of the exponential integral's entire part, in a header so that the
// panel kernel's assembly loop (wave_kernel.hpp) evaluates it inline. Through a call the complex
// arguments and results went through the stack in halves and were read back whole, a stalled
// store-to-load forward on each side that cost about as much as the polynomial itself (perf).

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <vector>

#include "seastrip/bem2d/exponential_integral.hpp"

namespace seastrip::bem2d::detail {

// Vectors of Width doubles (GCC vector extensions): 2 lanes are SSE2's, 4 AVX2's (in an SSE2
// function, two halves). An alias template cannot carry the attribute of a dependent size.
template <int Width>
struct DoubleLanes;
template <>
struct DoubleLanes<2> {
  using type = double __attribute__((vector_size(16)));
};
template <>
struct DoubleLanes<4> {
  using type = double __attribute__((vector_size(32)));
};

// g(w) = e^w (-gamma - sum_{k>=1} (-w)^k / (k k!)) (DLMF 6.6.2) is entire, and
// e^w E1(w) = g(w) - e^w ln w, F(w) = g(w) - (e^w - 1) ln w. The power series needs about
// e |w| terms (120 at |w| = 40 near the negative real axis, where it is the stable choice), so g
// is tabulated as Taylor polynomials of 16 terms about the centres c of unit cells covering
// -40 < Re w <= 0, |Im w| < 40, the region the free-surface Green function evaluates
// (w = K(z + zeta) - i K(y - eta) with the field point and the node in the fluid): |w - c| <=
// 0.71 leaves a truncation below 1e-15 (|g^(n)| <= |g| + sum_{m<n} 1/(m+1)). The coefficients
// are Cauchy integrals of g on a circle of radius 1.5 about c, 32 points of the trapezoidal rule
// (exact to rounding for an entire function), from the series / continued fraction / asymptotic
// values (g = e^w E1(w) + e^w ln w is continuous across the cut, where both terms jump).
class EntirePartTable {
 public:
  static constexpr int re_cells = 40, im_cells = 80, terms = 16;
  static_assert(terms % 2 == 0, "the even/odd split of the Horner scheme needs an even number of terms");
  EntirePartTable();  // exponential_integral.cpp
  [[nodiscard]] static bool covers(std::complex<double> w) {
    return w.real() <= 0.0 && w.real() > -static_cast<double>(re_cells) && std::abs(w.imag()) < 0.5 * im_cells;
  }
  /// g(w) for covers(w).
  [[nodiscard]] std::complex<double> operator()(std::complex<double> w) const {
    const std::complex<double>* a = cell(w);
    const std::complex<double> c = centre_of(w);
    const double tr = w.real() - c.real(), ti = w.imag() - c.imag();
    // p(t) = E(t^2) + t O(t^2): two Horner chains of 8 terms that the processor runs side by
    // side instead of one of 16, in real arithmetic (a std::complex product checks for NaN).
    const double ur = tr * tr - ti * ti, ui = 2.0 * tr * ti;  // u = t^2
    double er = a[terms - 2].real(), ei = a[terms - 2].imag();
    double or_ = a[terms - 1].real(), oi = a[terms - 1].imag();
    for (int n = terms - 4; n >= 0; n -= 2) {
      const double e_r = er * ur - ei * ui + a[n].real();
      ei = er * ui + ei * ur + a[n].imag();
      er = e_r;
      const double o_r = or_ * ur - oi * ui + a[n + 1].real();
      oi = or_ * ui + oi * ur + a[n + 1].imag();
      or_ = o_r;
    }
    return {er + tr * or_ - ti * oi, ei + tr * oi + ti * or_};
  }
  /// g(w[k]) for Width * Vectors points that covers(): operator()'s arithmetic for all of them
  /// at once, in vectors of Width (2 or 4) lanes (GCC vector extensions: SSE2 on x86-64, AVX2
  /// in the kernels' four-lane build, core/vector_lanes.hpp), each lane's operations in operator()'s
  /// order, so each value to the bit as alone. Several vectors give the processor independent
  /// Horner chains (one is latency-bound). operator() keeps its own scalar
  /// copy of the recurrence: taken as one lane of this, the scalar callers (points' influence,
  /// groups with a node off the table) cost 2 % more of the main example's preparation.
  template <int Vectors, int Width = 2>
  void evaluate(const std::complex<double>* w, std::complex<double>* g) const {
    using lanes = typename DoubleLanes<Width>::type;
    lanes re[Vectors], im[Vectors];
    evaluate_in_lanes<Vectors, Width>(w, re, im);
    for (int v = 0; v < Vectors; ++v) {
      for (int l = 0; l < Width; ++l) g[Width * v + l] = {re[v][l], im[v][l]};
    }
  }
  /// evaluate()'s values left in the lanes: g(w[Width v + l]) = re[v][l] + i im[v][l].
  template <int Vectors, int Width>
  void evaluate_in_lanes(const std::complex<double>* w, typename DoubleLanes<Width>::type* g_re, typename DoubleLanes<Width>::type* g_im) const {
    using lanes = typename DoubleLanes<Width>::type;
    const std::complex<double>* a[Width * Vectors];
    lanes tr[Vectors], ti[Vectors], ur[Vectors], ui[Vectors], er[Vectors], ei[Vectors], or_[Vectors], oi[Vectors];
    // Lane l of vector v from x(l): the two- or four-lane initialiser (set one lane at a time,
    // the lanes went through memory).
    const auto gather = [&](int v, auto x, lanes& out) {
      if constexpr (Width == 2) {
        out = lanes{x(Width * v), x(Width * v + 1)};
      } else {
        out = lanes{x(Width * v), x(Width * v + 1), x(Width * v + 2), x(Width * v + 3)};
      }
    };
    // Coefficient n of vector v's cells, real and imaginary parts: each cell's complex number
    // loaded whole and the lanes interleaved (unpack), not each part loaded into its lane.
    using pair = typename DoubleLanes<2>::type;
    const auto load = [&](int k, int n) {
      pair p;
      std::memcpy(&p, &a[k][n], sizeof p);
      return p;
    };
    const auto coefficients = [&](int v, int n, lanes& re, lanes& im) {
      if constexpr (Width == 2) {
        const pair p0 = load(2 * v, n), p1 = load(2 * v + 1, n);
        re = __builtin_shufflevector(p0, p1, 0, 2), im = __builtin_shufflevector(p0, p1, 1, 3);
      } else {
        const lanes low = __builtin_shufflevector(load(4 * v, n), load(4 * v + 2, n), 0, 1, 2, 3);
        const lanes high = __builtin_shufflevector(load(4 * v + 1, n), load(4 * v + 3, n), 0, 1, 2, 3);
        re = __builtin_shufflevector(low, high, 0, 4, 2, 6), im = __builtin_shufflevector(low, high, 1, 5, 3, 7);
      }
    };
    std::complex<double> c[Width * Vectors];
    for (int k = 0; k < Width * Vectors; ++k) a[k] = cell(w[k]), c[k] = centre_of(w[k]);
    for (int v = 0; v < Vectors; ++v) {
      gather(v, [&](int k) { return w[k].real() - c[k].real(); }, tr[v]);
      gather(v, [&](int k) { return w[k].imag() - c[k].imag(); }, ti[v]);
      ur[v] = tr[v] * tr[v] - ti[v] * ti[v];
      ui[v] = 2.0 * tr[v] * ti[v];
      coefficients(v, terms - 2, er[v], ei[v]);
      coefficients(v, terms - 1, or_[v], oi[v]);
    }
    for (int n = terms - 4; n >= 0; n -= 2) {
      for (int v = 0; v < Vectors; ++v) {
        lanes even_re, even_im, odd_re, odd_im;
        coefficients(v, n, even_re, even_im);
        coefficients(v, n + 1, odd_re, odd_im);
        const lanes e_r = er[v] * ur[v] - ei[v] * ui[v] + even_re;
        ei[v] = er[v] * ui[v] + ei[v] * ur[v] + even_im;
        er[v] = e_r;
        const lanes o_r = or_[v] * ur[v] - oi[v] * ui[v] + odd_re;
        oi[v] = or_[v] * ui[v] + oi[v] * ur[v] + odd_im;
        or_[v] = o_r;
      }
    }
    for (int v = 0; v < Vectors; ++v) {
      g_re[v] = er[v] + tr[v] * or_[v] - ti[v] * oi[v], g_im[v] = ei[v] + tr[v] * oi[v] + ti[v] * or_[v];
    }
  }

 private:
  [[nodiscard]] const std::complex<double>* cell(std::complex<double> w) const {
    const int i = std::min(static_cast<int>(-w.real()), re_cells - 1);
    const int j = std::min(static_cast<int>(w.imag() + 0.5 * im_cells), im_cells - 1);
    return &coefficients_[(static_cast<std::size_t>(i) * im_cells + j) * terms];
  }
  [[nodiscard]] static std::complex<double> centre_of(std::complex<double> w) {
    return centre(std::min(static_cast<int>(-w.real()), re_cells - 1), std::min(static_cast<int>(w.imag() + 0.5 * im_cells), im_cells - 1));
  }
  static std::complex<double> centre(int i, int j) {
    return {-static_cast<double>(i) - 0.5, static_cast<double>(j) - 0.5 * im_cells + 0.5};
  }
  std::vector<std::complex<double>> coefficients_;
};

/// The process's table, built on first use (thread-safe).
[[nodiscard]] const EntirePartTable& entire_part_table();

/// scaled_exponential_integral_and_antiderivative where the table does not cover w (or |w| >= 40).
[[nodiscard]] ScaledE1AndAntiderivative scaled_e1_and_antiderivative_off_table(std::complex<double> w, std::complex<double> exp_w,
                                                                               std::complex<double> log_w, bool need_scaled);

/// |w|^2 below which F's e^w - 1 is not taken as the difference (it would cancel).
inline constexpr double near_zero_modulus_squared = 0.0025;  // |w| < 0.05

/// e^w - 1 for |w| < 0.05 by its Taylor polynomial to w^9 / 9! (Horner), without the
/// cancellation of e^w - 1: the first term left out, w^10 / 10!, is below 6e-19 |w|. A sine,
/// a cosine and an expm1 (complex_expm1) cost several times as much, and at low frequencies many
/// of a section's nodes lie this close to w = 0.
[[nodiscard]] inline std::complex<double> expm1_near_zero(std::complex<double> w) {
  std::complex<double> sum = 1.0;
  for (int k = 9; k >= 2; --k) sum = 1.0 + (w * (1.0 / k)) * sum;
  return w * sum;
}

/// |w|^2 below which the kernel takes the table (|w| < 40; beyond, the asymptotic form).
inline constexpr double table_modulus_squared_limit = 1600.0;

/// Whether the table covers w for the kernel: w != 0 and |w| < 40 in the table's cells.
[[nodiscard]] inline bool table_covers(std::complex<double> w) {
  const double modulus_squared = w.real() * w.real() + w.imag() * w.imag();
  return w != 0.0 && modulus_squared < table_modulus_squared_limit && EntirePartTable::covers(w);
}

/// e^w - 1 as F needs it: by expm1_near_zero for |w| < 0.05, else from e^w.
[[nodiscard]] inline std::complex<double> exp_minus_one(std::complex<double> w, std::complex<double> exp_w) {
  return w.real() * w.real() + w.imag() * w.imag() < near_zero_modulus_squared ? expm1_near_zero(w) : exp_w - 1.0;
}

/// F (and e^w E1) from the table's g and e^w - 1 given: F = g - (e^w - 1) ln w.
[[nodiscard]] inline ScaledE1AndAntiderivative from_entire_part_with(std::complex<double> entire, std::complex<double> exp_w,
                                                                     std::complex<double> exp_minus_one_w, std::complex<double> log_w,
                                                                     bool need_scaled) {
  return {need_scaled ? entire - exp_w * log_w : std::complex<double>(0.0), entire - exp_minus_one_w * log_w};
}

/// F (and e^w E1) of w from the table's g: F = g - (e^w - 1) ln w.
[[nodiscard]] inline ScaledE1AndAntiderivative from_entire_part(std::complex<double> w, std::complex<double> entire, std::complex<double> exp_w,
                                                                std::complex<double> log_w, bool need_scaled) {
  return from_entire_part_with(entire, exp_w, exp_minus_one(w, exp_w), log_w, need_scaled);
}

/// scaled_exponential_integral_and_antiderivative(w, exp_w, log_w, need_scaled), inline.
[[nodiscard]] inline ScaledE1AndAntiderivative scaled_e1_and_antiderivative(std::complex<double> w, std::complex<double> exp_w,
                                                                            std::complex<double> log_w, bool need_scaled) {
  if (table_covers(w)) return from_entire_part(w, entire_part_table()(w), exp_w, log_w, need_scaled);
  return scaled_e1_and_antiderivative_off_table(w, exp_w, log_w, need_scaled);
}

}  // namespace seastrip::bem2d::detail
