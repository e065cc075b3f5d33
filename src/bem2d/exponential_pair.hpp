#pragma once
// Private to bem2d: e^{-x} and e^{+x} together, for the incident wave at a panel's outer Gauss
// points (the midpoint's value times e^{-+x}, x = (gauss_offset / 2) k (chord_z + i chord_y
// sin(beta))). A strip station evaluates them for every panel and heading; an exponential, a
// sine and a cosine (glibc's sincos saves and restores the rounding mode) and two divisions
// were most of the incident wave's time.

#include <array>
#include <cmath>
#include <complex>
#include <utility>

namespace seastrip::bem2d::detail {

/// |x|^2 up to which exponential_pair sums the series.
inline constexpr double exponential_pair_series_limit = 0.0625;  // |x| <= 1/4

/// {e^{-x}, e^{+x}}. For |x| <= 1/4 from the even and odd parts of e^x's Taylor series, E -+ O,
/// summed to x^13 by Horner in u = x^2: the first term left out, x^14 / 14!, is below 5e-20.
/// Beyond, from e^{Re x} and the cosine and sine of Im x.
[[nodiscard]] inline std::pair<std::complex<double>, std::complex<double>> exponential_pair(std::complex<double> x) {
  if (x.real() * x.real() + x.imag() * x.imag() <= exponential_pair_series_limit) {
    constexpr int terms = 7;  // u^0 .. u^6
    constexpr auto inverse_factorials = [](int first) {
      std::array<double, terms> values{};
      double factorial = 1.0;
      for (int k = 2; k <= first; ++k) factorial *= k;
      for (int j = 0; j < terms; ++j) {
        values[j] = 1.0 / factorial;
        factorial *= (first + 2 * j + 1) * (first + 2 * j + 2);
      }
      return values;
    };
    constexpr std::array<double, terms> even = inverse_factorials(0), odd = inverse_factorials(1);  // 1/(2j)!, 1/(2j+1)!
    const std::complex<double> u = x * x;
    std::complex<double> e = even[terms - 1], o = odd[terms - 1];
    for (int j = terms - 2; j >= 0; --j) {
      e = e * u + even[j];
      o = o * u + odd[j];
    }
    o *= x;
    return {e - o, e + o};
  }
  const double growth = std::exp(x.real());
  const double c = std::cos(x.imag()), s = std::sin(x.imag());
  return {std::complex<double>(c / growth, -s / growth), std::complex<double>(growth * c, growth * s)};
}

}  // namespace seastrip::bem2d::detail
