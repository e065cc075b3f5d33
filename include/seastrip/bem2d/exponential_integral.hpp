#pragma once
/// \file
/// Complex exponential integral E1(z) for the 2D free-surface Green function.
///
/// Principal branch, cut along the negative real axis. On the cut the sign of a signed-zero
/// imaginary part selects the side: E1(x + i0) = -Ei(-x) - i pi, E1(x - i0) = -Ei(-x) + i pi for
/// x < 0 (DLMF 6.2, 6.7). Accuracy: better than 1e-12 relative over the whole plane (tested
/// against DLMF/Zhang & Jin values and independent quadrature).
///
/// Algorithm (numerics brief section 1.3; Zhang & Jin 1996, DLMF 6.6.2, 6.9.1, 6.12.1), chosen by
/// region so that no branch loses more than ~3 significant digits to cancellation:
///  - power series -gamma - ln z - sum (-z)^k/(k k!) where |z| + Re z <= 6 (the series cancels by
///    about e^{|z| + Re z}, which is small near the negative real axis even for large |z|);
///  - asymptotic series (1/z) sum (-1)^k k!/z^k for |z| >= 40;
///  - the even (contracted) continued fraction 1/(z+1- 1/(z+3- 4/(z+5- ...))) elsewhere.
/// The power series needs about e |z| terms far out near the negative real axis, so where the
/// free-surface Green function evaluates it (-40 < Re z <= 0, |Im z| < 40, |z| >= 0.5) e^z E1(z)
/// is g(z) - e^z ln z with the entire g tabulated as Taylor polynomials (to 4e-15 of the direct
/// evaluation, scaled_exponential_integral_direct).

#include <array>
#include <complex>

namespace seastrip::bem2d {

/// The scaled exponential integral e^z E1(z). Returns +inf at z = 0.
[[nodiscard]] std::complex<double> scaled_exponential_integral(std::complex<double> z);

/// e^z E1(z) by the region's series or continued fraction alone (the list above), without the
/// table of the entire part g(z) = e^z E1(z) + e^z ln z that scaled_exponential_integral and the
/// panel kernel use over -40 < Re z <= 0, |Im z| < 40, |z| >= 0.5 (Taylor polynomials of 16
/// terms about unit-cell centres, built once per process from this function: 3,200 cells); for
/// tests of the table.
[[nodiscard]] std::complex<double> scaled_exponential_integral_direct(std::complex<double> z);

/// The exponential integral E1(z) = e^{-z} * scaled_exponential_integral(z).
[[nodiscard]] std::complex<double> exponential_integral(std::complex<double> z);

/// F(w) = e^w E1(w) + ln w, the antiderivative of e^w E1(w) (d/dw F = e^w E1(w)). Regular at
/// w = 0 with F(0) = -gamma; used for the analytic panel integral of the wave term
/// (numerics brief 1.2). Across the negative real axis F jumps by 2 pi i (1 - e^w).
[[nodiscard]] std::complex<double> scaled_exponential_integral_antiderivative(std::complex<double> w);

/// e^w E1(w) and F(w) from one evaluation, for the panel-integral kernel. `exp_w` must be e^w
/// (the caller has it already); `need_scaled` = false skips e^w E1(w) where only F is used.
struct ScaledE1AndAntiderivative {
  std::complex<double> scaled_e1;       ///< e^w E1(w) (+inf at w = 0; 0 if not requested)
  std::complex<double> antiderivative;  ///< F(w)
};
[[nodiscard]] ScaledE1AndAntiderivative scaled_exponential_integral_and_antiderivative(
    std::complex<double> w, std::complex<double> exp_w, bool need_scaled);
/// The same with `log_w` = Log(w), the principal logarithm (ignored at w = 0), given too: the
/// assembly takes it as ln K + Log(w / K), the second part fixed by the geometry.
[[nodiscard]] ScaledE1AndAntiderivative scaled_exponential_integral_and_antiderivative(
    std::complex<double> w, std::complex<double> exp_w, std::complex<double> log_w, bool need_scaled);

/// e^z - 1 without cancellation for small |z|.
[[nodiscard]] std::complex<double> complex_expm1(std::complex<double> z);

/// (e^z - 1) / z, exact as z -> 0 (integral of e^{z s} over s in [0, 1]).
[[nodiscard]] std::complex<double> complex_exprel(std::complex<double> z);

/// linear_exponent_integral's closed form, L (e^{w2} - e^{w1}) / delta, with scale = L / |delta|^2
/// given (a panel's chord gives it once for all field points).
[[nodiscard]] inline std::complex<double> linear_exponent_closed_form(double scale, std::complex<double> exp_start,
                                                                      std::complex<double> exp_end, std::complex<double> delta) {
  const double dr = delta.real(), di = delta.imag();
  const std::complex<double> difference = exp_end - exp_start;  // L / delta = L conj(delta) / |delta|^2
  return {scale * (difference.real() * dr + difference.imag() * di), scale * (difference.imag() * dr - difference.real() * di)};
}

/// (e^delta - 1) / delta by its Taylor series, for |delta| < 1/64 (linear_exponent_series). It
/// depends on the panel alone, not on the field point, so an assembly forms it once per panel.
/// Its real coefficients make the value at conj(delta) the conjugate, to the bit.
[[nodiscard]] inline std::complex<double> linear_exponent_series_factor(std::complex<double> delta) {
  // (e^d - 1)/d = sum_n d^n / (n + 1)! = 1 + (d/2)(1 + (d/3)(1 + ...)), in real arithmetic.
  constexpr int terms = 7;
  constexpr std::array<double, terms + 1> inverse = [] {
    std::array<double, terms + 1> values{};
    for (int n = 1; n <= terms; ++n) values[n] = 1.0 / static_cast<double>(n);
    return values;
  }();
  const double dr = delta.real(), di = delta.imag();
  double sr = 1.0, si = 0.0;
  for (int n = terms - 1; n >= 1; --n) {
    const double r = 1.0 + inverse[n + 1] * (sr * dr - si * di);
    si = inverse[n + 1] * (sr * di + si * dr);
    sr = r;
  }
  return {sr, si};
}

/// linear_exponent_integral's series form for |delta| < 1/64: L e^{w1} (e^delta - 1) / delta,
/// with the factor (e^delta - 1) / delta given (linear_exponent_series_factor).
[[nodiscard]] inline std::complex<double> linear_exponent_series_with_factor(double length, std::complex<double> exp_start,
                                                                             std::complex<double> factor) {
  return length * exp_start * factor;
}

/// linear_exponent_integral's series form for |delta| < 1/64: L e^{w1} (e^delta - 1) / delta.
[[nodiscard]] inline std::complex<double> linear_exponent_series(double length, std::complex<double> exp_start, std::complex<double> delta) {
  return linear_exponent_series_with_factor(length, exp_start, linear_exponent_series_factor(delta));
}

/// |delta|^2 from which linear_exponent_integral takes the closed form (|delta| >= 1/64).
inline constexpr double closed_form_modulus_squared = 1.0 / 4096.0;

/// Integral of e^{w(s)} ds over a straight panel of length L along which w is linear, from the
/// exponentials at its ends, exp_start = e^{w1} and exp_end = e^{w2}, and delta = w2 - w1:
/// L (e^{w2} - e^{w1}) / delta, which needs no exponential of its own. Its relative error is the
/// end values' over |delta|: 64 times theirs at most, for |delta| >= 1/64 (ulp-accurate ends:
/// about 1e-14). Below, where the difference cancels, L e^{w1} (e^delta - 1) / delta by its
/// Taylor series: 7 terms, the first omitted, (1/64)^7 / 8!, below 1e-17.
[[nodiscard]] inline std::complex<double> linear_exponent_integral(double length, std::complex<double> exp_start,
                                                                   std::complex<double> exp_end,
                                                                   std::complex<double> delta) {
  const double modulus_squared = delta.real() * delta.real() + delta.imag() * delta.imag();
  if (modulus_squared >= closed_form_modulus_squared) return linear_exponent_closed_form(length / modulus_squared, exp_start, exp_end, delta);
  return linear_exponent_series(length, exp_start, delta);
}

}  // namespace seastrip::bem2d
