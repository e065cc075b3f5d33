// Complex exponential integral: published values, independent quadrature, branch-cut sides.
// References: numerics brief 1.3 (values checked there against quadrature to 3e-13);
// DLMF 6.2.1 (integral definition), 6.7 (values on the cut); Boost.Math expint for real Ei.
#include "seastrip/bem2d/exponential_integral.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/special_functions/expint.hpp>
#include <cmath>
#include <complex>
#include <cstdio>

#include "seastrip/core/constants.hpp"

namespace {

using seastrip::pi;
using seastrip::bem2d::exponential_integral;
using seastrip::bem2d::scaled_exponential_integral;
using seastrip::bem2d::scaled_exponential_integral_antiderivative;
using complex = std::complex<double>;

double relative_error(complex value, complex reference) {
  return std::abs(value - reference) / std::abs(reference);
}

TEST(ExponentialIntegral, PublishedValues) {
  EXPECT_LT(relative_error(exponential_integral(1.0), 0.21938393439552), 1e-12);
  EXPECT_LT(relative_error(exponential_integral(complex(-1.0, 0.0)), complex(-1.8951178163559, -pi)), 1e-12);
  EXPECT_LT(relative_error(exponential_integral(complex(-3.0, 2.0)),
                           complex(-2.807489082166907, 5.960335304796997)),
            1e-12);
  EXPECT_LT(relative_error(exponential_integral(complex(0.5, 10.0)),
                           complex(0.024822497963316, 0.054070327275356)),
            1e-12);
  EXPECT_LT(relative_error(scaled_exponential_integral(complex(-10.0, 1.0)),
                           complex(-0.111476027215753, -0.013035448428732)),
            1e-12);
}

// e^z E1(z) = integral_0^inf e^{-t} / (z + t) dt (DLMF 6.2.2 after t -> t - z), valid off the
// negative real axis; evaluated in long double by double-exponential quadrature.
complex quadrature_reference(complex z) {
  boost::math::quadrature::exp_sinh<long double> integrator;
  const std::complex<long double> zl(z.real(), z.imag());
  const auto part = [&](bool imaginary) {
    return integrator.integrate(
        [&](long double t) {
          const auto value = std::exp(-t) / (zl + t);
          return imaginary ? value.imag() : value.real();
        },
        1e-18L);
  };
  return {static_cast<double>(part(false)), static_cast<double>(part(true))};
}

TEST(ExponentialIntegral, MatchesQuadratureOverThePlane) {
  // A grid through every algorithm region (series, continued fraction, asymptotic) and across
  // their boundaries |z| + Re z = 6 and |z| = 40.
  double worst = 0.0;
  for (double re : {-45.0, -38.0, -20.0, -9.0, -5.0, -3.0, -1.0, -0.2, 0.0, 0.3, 1.0, 2.9, 3.1, 6.0, 15.0, 39.0, 41.0}) {
    for (double im : {-41.0, -12.0, -3.0, 3.0, 5.5, 6.5, 12.0, 25.0, 41.0}) {
      const complex z(re, im);
      const double error = relative_error(scaled_exponential_integral(z), quadrature_reference(z));
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-12) << "z = " << z;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", worst);
  RecordProperty("worst_relative_error", text);
  std::printf("e^z E1(z): worst relative error against quadrature %s\n", text);
}

TEST(ExponentialIntegral, RealAxisAgainstBoost) {
  for (double x : {1e-6, 0.01, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 45.0, 80.0}) {
    // E1(x) = -Ei(-x) for x > 0
    const double reference = -boost::math::expint(-x);
    EXPECT_LT(relative_error(exponential_integral(x), reference), 1e-12) << x;
    // E1(-x +- i0) = -Ei(x) -+ i pi (DLMF 6.7.1 / numerics brief 1.3)
    const complex above = exponential_integral(complex(-x, 0.0));
    const complex below = exponential_integral(complex(-x, -0.0));
    const double ei = boost::math::expint(x);
    if (x < 40.0) {
      EXPECT_LT(std::abs(above.real() + ei) / ei, 1e-12) << x;
      EXPECT_NEAR(above.imag(), -pi, 1e-12) << x;
      EXPECT_NEAR(below.imag(), pi, 1e-12) << x;
    }
    const complex scaled = scaled_exponential_integral(complex(-x, 0.0));
    EXPECT_LT(std::abs(scaled.real() + std::exp(-x) * ei) / (std::exp(-x) * ei), 1e-12) << x;
  }
}

TEST(ExponentialIntegral, NearTheCutAgainstLongDoubleSeries) {
  // The quadrature has a near-pole here; use the convergent series in long double instead.
  for (double re : {-35.0, -20.0, -8.0, -2.0}) {
    for (double im : {1e-8, 0.1, 1.0}) {
      const std::complex<long double> z(re, im);
      std::complex<long double> term = -z, sum = -z;
      for (int k = 2; k < 600; ++k) {
        term *= -z / static_cast<long double>(k);
        sum += term / static_cast<long double>(k);
      }
      const auto e1 = -static_cast<long double>(seastrip::euler_gamma) - std::log(z) - sum;
      const auto reference = std::exp(z) * e1;
      const complex ref(static_cast<double>(reference.real()), static_cast<double>(reference.imag()));
      EXPECT_LT(relative_error(scaled_exponential_integral(complex(re, im)), ref), 1e-12) << re << " " << im;
    }
  }
}

TEST(ExponentialIntegral, ConjugateSymmetry) {
  for (const complex z : {complex(-4.0, 2.0), complex(3.0, 7.0), complex(-30.0, 10.0), complex(0.1, 0.2)}) {
    EXPECT_LT(relative_error(scaled_exponential_integral(std::conj(z)), std::conj(scaled_exponential_integral(z))),
              1e-15);
  }
}

TEST(ExponentialIntegral, AntiderivativeIsRegularAndDifferentiates) {
  EXPECT_NEAR(scaled_exponential_integral_antiderivative(0.0).real(), -seastrip::euler_gamma, 1e-15);
  for (const complex w : {complex(-0.3, 0.2), complex(-2.0, -1.0), complex(-0.49, 0.0), complex(-0.51, 0.01),
                          complex(-7.0, 3.0), complex(-0.01, -0.02)}) {
    const double h = 1e-5;
    const complex derivative = (scaled_exponential_integral_antiderivative(w + h) -
                                scaled_exponential_integral_antiderivative(w - h)) /
                               (2.0 * h);
    EXPECT_LT(relative_error(derivative, scaled_exponential_integral(w)), 1e-7) << w;
  }
  // Continuity across the internal switch at |w| = 0.5
  const complex inside = scaled_exponential_integral_antiderivative(std::polar(0.4999999999, 2.0));
  const complex outside = scaled_exponential_integral_antiderivative(std::polar(0.5000000001, 2.0));
  EXPECT_LT(std::abs(inside - outside), 1e-9);
}

// The tabulated path of the panel kernel and of scaled_exponential_integral (the entire part g of
// e^w E1(w) as Taylor polynomials over -40 < Re w <= 0, |Im w| < 40) against the direct series /
// continued fraction (scaled_exponential_integral_direct), on a dense
// grid of the table (cell corners, the cut's two sides, the edges of the table included): e^w E1(w)
// and F(w) within 2e-14 of max(1, |value|); and near the cut far out, where the power series
// needs 120 terms.
TEST(ExponentialIntegral, TabulatedKernelEqualsTheSeriesAndContinuedFraction) {
  double worst_scaled = 0.0, worst_antiderivative = 0.0;
  for (double re = -39.99; re <= 0.0; re += 0.37) {
    for (double im = -39.99; im < 40.0; im += 0.41) {
      for (double edge : {0.0, 1.0}) {  // also exactly on a cell corner
        const complex w(edge > 0.0 ? std::round(re) : re, edge > 0.0 ? std::round(im) : im);
        if (std::abs(w) < 0.5 || std::abs(w) >= 40.0 || w.real() > 0.0) continue;
        const auto kernel = seastrip::bem2d::scaled_exponential_integral_and_antiderivative(w, std::exp(w), true);
        const complex scaled = seastrip::bem2d::scaled_exponential_integral_direct(w);
        const complex antiderivative = scaled + std::log(w);
        const double direct_scale = std::max(1.0, std::abs(scaled));
        worst_scaled = std::max(worst_scaled, std::abs(scaled_exponential_integral(w) - scaled) / direct_scale);
        worst_scaled = std::max(worst_scaled, std::abs(kernel.scaled_e1 - scaled) / std::max(1.0, std::abs(scaled)));
        worst_antiderivative =
            std::max(worst_antiderivative, std::abs(kernel.antiderivative - antiderivative) / std::max(1.0, std::abs(antiderivative)));
      }
    }
  }
  std::printf("  tabulated kernel: e^w E1 within %.2g, F within %.2g of max(1, |value|)\n", worst_scaled, worst_antiderivative);
  EXPECT_LT(worst_scaled, 2e-14);  // measured 3.7e-15
  EXPECT_LT(worst_antiderivative, 2e-14);  // 1.3e-15
  for (const complex w : {complex(-35.0, -0.0), complex(-35.0, 0.0), complex(-20.0, 1e-9), complex(-12.5, -0.5)}) {
    const auto kernel = seastrip::bem2d::scaled_exponential_integral_and_antiderivative(w, std::exp(w), true);
    EXPECT_LT(relative_error(kernel.scaled_e1, seastrip::bem2d::scaled_exponential_integral_direct(w)), 1e-13) << w;
    EXPECT_LT(relative_error(scaled_exponential_integral(w), seastrip::bem2d::scaled_exponential_integral_direct(w)), 1e-13) << w;
  }
}

// Near w = 0 the kernel now takes g(w) from the table too (before, the power series): F is
// regular there (F(0) = -gamma) and must equal the series form of the antiderivative, and
// e^w E1(w) its own series, on both sides of the cut and down to |w| = 1e-12.
TEST(ExponentialIntegral, TabulatedKernelNearZeroEqualsThePowerSeries) {
  double worst_scaled = 0.0, worst_antiderivative = 0.0;
  for (double modulus : {1e-12, 1e-6, 1e-3, 0.01, 0.049, 0.051, 0.1, 0.3, 0.4999}) {
    for (int a = 0; a <= 32; ++a) {
      const double angle = pi / 2.0 + pi * a / 32.0;  // the left half-plane, Re w <= 0
      complex w = std::polar(modulus, angle);
      if (a == 32) w = complex(-modulus, -0.0);  // exactly on the cut, from below
      const auto kernel = seastrip::bem2d::scaled_exponential_integral_and_antiderivative(w, std::exp(w), true);
      const complex series_scaled = std::exp(w) * exponential_integral(w);  // power series for |w| < 0.5
      const complex series_antiderivative = scaled_exponential_integral_antiderivative(w);
      worst_scaled = std::max(worst_scaled, std::abs(kernel.scaled_e1 - series_scaled) / std::max(1.0, std::abs(series_scaled)));
      worst_antiderivative = std::max(worst_antiderivative, std::abs(kernel.antiderivative - series_antiderivative));
    }
  }
  std::printf("  kernel near 0: e^w E1 within %.2g of max(1, |value|), F within %.2g\n", worst_scaled, worst_antiderivative);
  EXPECT_LT(worst_scaled, 2e-14);
  EXPECT_LT(worst_antiderivative, 2e-14);  // |F| ~ gamma: relative and absolute alike
}

// The panel integral of e^w from the end values (seastrip::bem2d::linear_exponent_integral)
// against L e^{w1} (e^delta - 1) / delta in long double, on both sides of its switch at
// |delta| = 1/64 and far into each branch. The arguments are multiples of 2^-40, so that
// w1 + delta is exact and the end values carry only the exponential's own rounding; the
// difference form divides that by |delta| (a solver's end values carry more, about |w| ulp).
TEST(ExponentialIntegral, LinearExponentIntegralEqualsTheLongDoubleFormOnBothBranches) {
  using long_complex = std::complex<long double>;
  const auto reference = [](double length, complex w1, complex delta) {
    const long_complex d(delta.real(), delta.imag());
    long_complex relative;
    if (std::abs(d) < 0.5L) {  // (e^d - 1)/d = sum d^n / (n + 1)!, to long double precision
      long_complex term = 1.0L, sum = 1.0L;
      for (int n = 1; n < 30; ++n) {
        term *= d / static_cast<long double>(n + 1);
        sum += term;
      }
      relative = sum;
    } else {
      relative = (std::exp(d) - 1.0L) / d;
    }
    const long_complex value = static_cast<long double>(length) * std::exp(long_complex(w1.real(), w1.imag())) * relative;
    return complex(static_cast<double>(value.real()), static_cast<double>(value.imag()));
  };
  double worst = 0.0;
  for (double modulus : {0.0, 1e-9, 1e-4, 0.01, 0.0155, 0.0157, 0.02, 0.25, 1.0, 5.0, 20.0}) {
    for (int a = 0; a < 16; ++a) {
      const auto dyadic = [](double x) { return std::ldexp(std::round(std::ldexp(x, 40)), -40); };
      const complex polar = std::polar(modulus, 2.0 * pi * a / 16.0);
      const complex delta(dyadic(polar.real()), dyadic(polar.imag()));
      for (const complex w1 : {complex(0.0, 0.0), complex(-0.375, 2.0), complex(-7.0, -11.0)}) {
        const double length = 0.37;
        const complex value = seastrip::bem2d::linear_exponent_integral(length, std::exp(w1), std::exp(w1 + delta), delta);
        const complex expected = reference(length, w1, delta);
        worst = std::max(worst, std::abs(value - expected) / std::abs(expected));
      }
    }
  }
  std::printf("  linear exponent integral within %.2g relative\n", worst);
  EXPECT_LT(worst, 2e-14);  // the difference form: a few 1e-16 / |delta| at the switch
}

}  // namespace
