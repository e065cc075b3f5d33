#include "seastrip/bem2d/exponential_integral.hpp"

#include <cmath>
#include <limits>

#include "seastrip/core/constants.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;
constexpr double series_tolerance = 1e-17;
constexpr double series_tolerance_squared = series_tolerance * series_tolerance;

// |z|^2 without the overflow-safe (and slow) hypot that std::abs and std::norm use.
inline double magnitude_squared(complex z) { return z.real() * z.real() + z.imag() * z.imag(); }

// sum_{k>=1} (-z)^k / (k k!)   (DLMF 6.6.2 without -gamma - ln z)
complex power_series_tail(complex z) {
  complex term = -z;  // (-z)^k / k!
  complex sum = term;
  for (int k = 2; k < 400; ++k) {
    term *= -z / static_cast<double>(k);
    const complex contribution = term / static_cast<double>(k);
    sum += contribution;
    if (magnitude_squared(contribution) <= series_tolerance_squared * magnitude_squared(sum)) break;
  }
  return sum;
}

// e^z E1(z) ~ (1/z) sum_k (-1)^k k! / z^k, stopped at the smallest term (DLMF 6.12.1).
complex asymptotic_scaled(complex z) {
  const complex inverse = 1.0 / z;
  complex term = inverse;
  complex sum = term;
  double previous = magnitude_squared(term);
  for (int k = 1; k < 200; ++k) {
    term *= -static_cast<double>(k) * inverse;
    const double magnitude = magnitude_squared(term);
    if (magnitude >= previous) break;  // the series has started to diverge
    sum += term;
    if (magnitude <= series_tolerance_squared * magnitude_squared(sum)) break;
    previous = magnitude;
  }
  return sum;
}

// e^z E1(z) = 1/(z+1 - 1^2/(z+3 - 2^2/(z+5 - ...))) by the modified Lentz method (DLMF 6.9.1,
// even contraction).
complex continued_fraction_scaled(complex z) {
  constexpr double tiny = 1e-300;
  complex f = z + 1.0;
  complex c = f;
  complex d = 0.0;
  for (int n = 1; n < 2000; ++n) {
    const double a = -static_cast<double>(n) * static_cast<double>(n);
    const complex b = z + static_cast<double>(2 * n + 1);
    d = b + a * d;
    if (d == 0.0) d = tiny;
    c = b + a / c;
    if (c == 0.0) c = tiny;
    d = 1.0 / d;
    const complex delta = c * d;
    f *= delta;
    if (magnitude_squared(delta - 1.0) < 1e-32) break;
  }
  return 1.0 / f;
}

bool use_power_series(complex z) {
  // |z| + Re z <= 6  <=>  |z|^2 <= (6 - Re z)^2 (both sides >= 0)
  const double bound = 6.0 - z.real();
  return magnitude_squared(z) <= bound * bound;
}

}  // namespace

complex complex_expm1(complex z) {
  // expm1(x + iy) = expm1(x) cos y - 2 sin^2(y/2) + i e^x sin y
  const double half_sin = std::sin(0.5 * z.imag());
  return {std::expm1(z.real()) * std::cos(z.imag()) - 2.0 * half_sin * half_sin,
          std::exp(z.real()) * std::sin(z.imag())};
}

complex scaled_exponential_integral(complex z) {
  if (z == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  if (magnitude_squared(z) >= 1600.0) {  // |z| >= 40
    complex value = asymptotic_scaled(z);
    // Exactly on the cut the exponentially small Stokes term fixes the sign of Im: -+ i pi e^z.
    if (z.imag() == 0.0 && z.real() < 0.0) {
      value -= complex(0.0, std::copysign(pi, z.imag())) * std::exp(z.real());
    }
    return value;
  }
  if (use_power_series(z)) {
    // std::log honours the sign of a zero imaginary part, which selects the side of the cut.
    const complex e1 = -euler_gamma - std::log(z) - power_series_tail(z);
    return std::exp(z) * e1;
  }
  return continued_fraction_scaled(z);
}

complex exponential_integral(complex z) {
  if (z == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  if (magnitude_squared(z) < 1600.0 && use_power_series(z)) {
    return -euler_gamma - std::log(z) - power_series_tail(z);
  }
  return std::exp(-z) * scaled_exponential_integral(z);
}

complex scaled_exponential_integral_antiderivative(complex w) {
  if (w == 0.0) return {-euler_gamma, 0.0};
  if (magnitude_squared(w) < 0.25) {  // |w| < 0.5
    // F = e^w (-gamma - sum) - (e^w - 1) ln w : the logarithms cancel analytically.
    return std::exp(w) * (-euler_gamma - power_series_tail(w)) - complex_expm1(w) * std::log(w);
  }
  return scaled_exponential_integral(w) + std::log(w);
}

}  // namespace seastrip::bem2d
