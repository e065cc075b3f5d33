#pragma once
// An independent reference for the finite-depth 2D Green function: John's (1950) eigenfunction
// expansion (Wehausen & Laitone 1960, eq. 13.19 in 2D), which converges as e^{-n pi |y - eta| / h}
// and so serves only away from the source's vertical (|y - eta| >= 0.2 h here). Derived from the
// jump of G_y across y = eta (2 pi delta(z - zeta), G ~ ln r) with the depth eigenfunctions
//   Z0 = cosh k0(z + h), K = k0 tanh(k0 h);   Zn = cos kn(z + h), K = -kn tan(kn h),
// normalised by Nn = int_{-h}^0 Zn^2 dz:
//   G = -(i pi / (k0 N0)) Z0(z) Z0(zeta) e^{i k0 |dy|} - sum_n (pi / (kn Nn)) Zn(z) Zn(zeta) e^{-kn |dy|}.
#include <cmath>
#include <complex>
#include <vector>

#include "seastrip/bem2d/green_function.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::testing {

// The n-th evanescent root kn h in ((n - 1/2) pi, n pi) of x sin x + K h cos x = 0, by bisection.
inline double evanescent_root(int n, double kh_deep) {
  const double pi = 3.14159265358979323846;
  double lo = (n - 0.5) * pi, hi = n * pi;
  const auto f = [&](double x) { return x * std::sin(x) + kh_deep * std::cos(x); };
  const double f_lo = f(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) > 0.0) == (f_lo > 0.0)) lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

inline bem2d::GreenValue finite_depth_green_series(Point2 field, Point2 source, double big_k, double h, int terms = 400) {
  const double pi = 3.14159265358979323846;
  using complex = std::complex<double>;
  const double dy = field.y - source.y;
  const double distance = std::abs(dy);
  const double sign = dy >= 0.0 ? 1.0 : -1.0;
  const double k0 = waves::propagating_wave_number(big_k, h);
  const double n0 = 0.5 * h * (1.0 + std::sinh(2.0 * k0 * h) / (2.0 * k0 * h));
  const complex wave = complex(0.0, -pi / (k0 * n0)) * std::exp(complex(0.0, k0 * distance));
  bem2d::GreenValue g;
  g.value = wave * std::cosh(k0 * (field.z + h)) * std::cosh(k0 * (source.z + h));
  g.d_dy = complex(0.0, k0 * sign) * g.value;
  g.d_dz = wave * k0 * std::sinh(k0 * (field.z + h)) * std::cosh(k0 * (source.z + h));
  for (int n = 1; n <= terms; ++n) {
    const double kn = evanescent_root(n, big_k * h) / h;
    const double nn = 0.5 * h * (1.0 + std::sin(2.0 * kn * h) / (2.0 * kn * h));
    const double c = -pi / (kn * nn) * std::exp(-kn * distance) * std::cos(kn * (source.z + h));
    g.value += c * std::cos(kn * (field.z + h));
    g.d_dy += -kn * sign * c * std::cos(kn * (field.z + h));
    g.d_dz += -kn * c * std::sin(kn * (field.z + h));
  }
  return g;
}

}  // namespace seastrip::testing
