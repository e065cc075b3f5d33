#include "seastrip/bem2d/exponential_integral.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "entire_part_table.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;
constexpr double series_tolerance = 1e-17;
constexpr double series_tolerance_squared = series_tolerance * series_tolerance;

// |z|^2 without the overflow-safe (and slow) hypot that std::abs and std::norm use.
inline double magnitude_squared(complex z) { return z.real() * z.real() + z.imag() * z.imag(); }

// 1/z by the conjugate: std::complex division is a library call (__divdc3) guarding against
// overflow; the arguments here are moderate, and the library path is kept for |z|^2 underflow.
inline complex reciprocal(complex z) {
  const double m = magnitude_squared(z);
  if (!(m > 1e-290)) return 1.0 / z;
  return {z.real() / m, -z.imag() / m};
}

// Coefficients 1/(k k!) of the power series, k = 0..max_series_terms (index 0 unused).
constexpr int max_series_terms = 200;
struct SeriesCoefficients {
  double value[max_series_terms + 1]{};
  constexpr SeriesCoefficients() {
    double reciprocal_factorial = 1.0;
    for (int k = 1; k <= max_series_terms; ++k) {
      reciprocal_factorial /= k;
      value[k] = reciprocal_factorial / k;
    }
  }
};
constexpr SeriesCoefficients series_coefficients{};

// Terms needed so that the first omitted term |z|^{n+1}/((n+1)(n+1)!) is below 1e-17 relative
// to the result for every |z| up to the bound (computed once; the series is used for |z| < 40).
struct SeriesLengths {
  static constexpr int buckets = 41;  // |z| in [0, 0.5), [0.5, 1), ... by halves up to 20, then 40
  int terms[buckets]{};
  SeriesLengths() {
    for (int b = 0; b < buckets; ++b) {
      const double bound = b + 1 < buckets ? 0.5 * (b + 1) : 40.0;
      double term = 1.0;  // bound^k / k!
      int k = 0;
      while (k < max_series_terms) {
        ++k;
        term *= bound / k;
        if (term / (k + 1) * bound / (k + 1) < 1e-18) break;
      }
      terms[b] = std::min(k + 1, max_series_terms);
    }
  }
};
const SeriesLengths series_lengths{};

// sum_{k>=1} (-z)^k / (k k!)   (DLMF 6.6.2 without -gamma - ln z), by Horner's rule.
complex power_series_tail(complex z) {
  const double modulus_squared = z.real() * z.real() + z.imag() * z.imag();
  const double modulus = std::sqrt(modulus_squared);
  const int bucket = std::min(static_cast<int>(2.0 * modulus), SeriesLengths::buckets - 1);
  const int terms = series_lengths.terms[bucket];
  const complex minus_z = -z;
  complex sum = series_coefficients.value[terms];
  for (int k = terms - 1; k >= 1; --k) sum = series_coefficients.value[k] + minus_z * sum;
  return minus_z * sum;
}

// Principal complex logarithm honouring the sign of a zero imaginary part (the side of the
// cut); avoids glibc's clog, which is exact but slow near |z| = 1.
complex principal_log(complex z) {
  return {0.5 * std::log(z.real() * z.real() + z.imag() * z.imag()), std::atan2(z.imag(), z.real())};
}

// e^z E1(z) ~ (1/z) sum_k (-1)^k k! / z^k, stopped at the smallest term (DLMF 6.12.1).
complex asymptotic_scaled(complex z) {
  const complex inverse = reciprocal(z);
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
    c = b + a * reciprocal(c);
    if (c == 0.0) c = tiny;
    d = reciprocal(d);
    const complex delta = c * d;
    f *= delta;
    if (magnitude_squared(delta - 1.0) < 1e-32) break;
  }
  return reciprocal(f);
}

bool use_power_series(complex z) {
  // |z| + Re z <= 6  <=>  |z|^2 <= (6 - Re z)^2 (both sides >= 0)
  const double bound = 6.0 - z.real();
  return magnitude_squared(z) <= bound * bound;
}

}  // namespace

complex complex_expm1(complex z) {
  // expm1(x + iy) = expm1(x) cos y - 2 sin^2(y/2) + i e^x sin y, from one expm1 and one sincos
  // of y/2: cos y = 1 - 2 s^2, sin y = 2 s c, e^x = expm1(x) + 1.
  const double half_sin = std::sin(0.5 * z.imag());
  const double half_cos = std::cos(0.5 * z.imag());
  const double expm1_x = std::expm1(z.real());
  const double two_sin_squared = 2.0 * half_sin * half_sin;
  return {expm1_x * (1.0 - two_sin_squared) - two_sin_squared, (expm1_x + 1.0) * (2.0 * half_sin * half_cos)};
}

namespace {
complex scaled_with_exp(complex z, complex exp_z) {
  if (magnitude_squared(z) >= 1600.0) {  // |z| >= 40
    complex value = asymptotic_scaled(z);
    if (z.imag() == 0.0 && z.real() < 0.0) {
      value -= complex(0.0, std::copysign(pi, z.imag())) * exp_z.real();
    }
    return value;
  }
  if (use_power_series(z)) return exp_z * (-euler_gamma - principal_log(z) - power_series_tail(z));
  return continued_fraction_scaled(z);
}
}  // namespace

namespace detail {

// The table's layout and error bound: entire_part_table.hpp.
EntirePartTable::EntirePartTable() : coefficients_(static_cast<std::size_t>(re_cells) * im_cells * terms) {
  constexpr int points = 32;
  constexpr double radius = 1.5;
  std::vector<complex> unit(points);
  for (int p = 0; p < points; ++p) unit[p] = std::polar(1.0, 2.0 * pi * p / points);
  std::vector<complex> values(points);
  for (int i = 0; i < re_cells; ++i) {
    for (int j = 0; j < im_cells; ++j) {
      const complex c = centre(i, j);
      for (int p = 0; p < points; ++p) {
        const complex w = c + radius * unit[p];
        const complex exp_w = std::exp(w);
        values[p] = scaled_with_exp(w, exp_w) + exp_w * principal_log(w);
      }
      complex* a = &coefficients_[(static_cast<std::size_t>(i) * im_cells + j) * terms];
      double inverse_power = 1.0;  // radius^-n
      for (int n = 0; n < terms; ++n) {
        complex sum = 0.0;
        for (int p = 0; p < points; ++p) sum += values[p] * std::conj(unit[(n * p) % points]);
        a[n] = sum * (inverse_power / points);
        inverse_power /= radius;
      }
    }
  }
}

const EntirePartTable& entire_part_table() {
  static const EntirePartTable table;
  return table;
}

// Where the table does not cover w: w = 0, |w| >= 40 and Re w > 0 (the inline
// scaled_e1_and_antiderivative takes the table elsewhere).
ScaledE1AndAntiderivative scaled_e1_and_antiderivative_off_table(complex w, complex exp_w, complex log_w, bool need_scaled) {
  if (w == 0.0) return {{std::numeric_limits<double>::infinity(), 0.0}, {-euler_gamma, 0.0}};
  const double modulus_squared = magnitude_squared(w);
  if (modulus_squared < 0.25) {  // |w| < 0.5 outside the table (Re w > 0)
    // F = e^w (-gamma - tail) - (e^w - 1) ln w: near w = 0 the logarithms of e^w E1 and ln w
    // cancel analytically, with e^w - 1 taken without cancellation (exp_minus_one).
    const complex tail = power_series_tail(w);
    ScaledE1AndAntiderivative result;
    result.antiderivative = exp_w * (-euler_gamma - tail) - exp_minus_one(w, exp_w) * log_w;
    if (need_scaled) result.scaled_e1 = exp_w * (-euler_gamma - log_w - tail);
    return result;
  }
  const complex scaled = scaled_with_exp(w, exp_w);
  return {need_scaled ? scaled : complex(0.0), scaled + log_w};
}

}  // namespace detail

ScaledE1AndAntiderivative scaled_exponential_integral_and_antiderivative(complex w, complex exp_w,
                                                                         bool need_scaled) {
  return scaled_exponential_integral_and_antiderivative(w, exp_w, w == 0.0 ? complex(0.0) : principal_log(w), need_scaled);
}

ScaledE1AndAntiderivative scaled_exponential_integral_and_antiderivative(complex w, complex exp_w, complex log_w,
                                                                         bool need_scaled) {
  return detail::scaled_e1_and_antiderivative(w, exp_w, log_w, need_scaled);
}

complex complex_exprel(complex z) {
  if (magnitude_squared(z) < 1e-16) return 1.0 + 0.5 * z;
  return complex_expm1(z) * reciprocal(z);
}

complex scaled_exponential_integral_direct(complex z) {
  if (z == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  return scaled_with_exp(z, std::exp(z));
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
  if (magnitude_squared(z) >= 0.25 && detail::EntirePartTable::covers(z)) {  // g(z) - e^z ln z (see the table)
    return detail::entire_part_table()(z) - std::exp(z) * principal_log(z);
  }
  if (use_power_series(z)) {
    // The logarithm honours the sign of a zero imaginary part, which selects the side of the cut.
    const complex e1 = -euler_gamma - principal_log(z) - power_series_tail(z);
    return std::exp(z) * e1;
  }
  return continued_fraction_scaled(z);
}

complex exponential_integral(complex z) {
  if (z == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  if (magnitude_squared(z) < 1600.0 && use_power_series(z)) {
    return -euler_gamma - principal_log(z) - power_series_tail(z);
  }
  return std::exp(-z) * scaled_exponential_integral(z);
}

complex scaled_exponential_integral_antiderivative(complex w) {
  if (w == 0.0) return {-euler_gamma, 0.0};
  if (magnitude_squared(w) < 0.25) {  // |w| < 0.5
    // F = e^w (-gamma - sum) - (e^w - 1) ln w : the logarithms cancel analytically.
    return std::exp(w) * (-euler_gamma - power_series_tail(w)) - complex_expm1(w) * principal_log(w);
  }
  return scaled_exponential_integral(w) + principal_log(w);
}

}  // namespace seastrip::bem2d
