#pragma once
// Private to bem2d: the table of the exponential integral's entire part, in a header so that the
// panel kernel's assembly loop (wave_kernel.hpp) evaluates it inline. Through a call the complex
// arguments and results went through the stack in halves and were read back whole, a stalled
// store-to-load forward on each side that cost about as much as the polynomial itself (perf).

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "seastrip/bem2d/exponential_integral.hpp"

namespace seastrip::bem2d::detail {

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
    const int i = std::min(static_cast<int>(-w.real()), re_cells - 1);
    const int j = std::min(static_cast<int>(w.imag() + 0.5 * im_cells), im_cells - 1);
    const std::complex<double>* a = &coefficients_[(static_cast<std::size_t>(i) * im_cells + j) * terms];
    const std::complex<double> c = centre(i, j);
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

 private:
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

/// scaled_exponential_integral_and_antiderivative(w, exp_w, log_w, need_scaled), inline.
[[nodiscard]] inline ScaledE1AndAntiderivative scaled_e1_and_antiderivative(std::complex<double> w, std::complex<double> exp_w,
                                                                            std::complex<double> log_w, bool need_scaled) {
  const double modulus_squared = w.real() * w.real() + w.imag() * w.imag();
  if (w != 0.0 && modulus_squared < 0.0025) return scaled_e1_and_antiderivative_off_table(w, exp_w, log_w, need_scaled);
  if (w != 0.0 && modulus_squared < 1600.0 && EntirePartTable::covers(w)) {  // the table covers w = 0 too
    // F = g - (e^w - 1) ln w; near w = 0 (|w| < 0.05, above) e^w - 1 is taken without cancellation.
    const std::complex<double> entire = entire_part_table()(w);
    return {need_scaled ? entire - exp_w * log_w : std::complex<double>(0.0), entire - (exp_w - 1.0) * log_w};
  }
  return scaled_e1_and_antiderivative_off_table(w, exp_w, log_w, need_scaled);
}

}  // namespace seastrip::bem2d::detail
