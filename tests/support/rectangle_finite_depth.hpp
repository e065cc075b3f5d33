#pragma once
// An independent reference for a heaving rectangle in water of finite depth: the matched
// eigenfunction expansion of Black, Mei & Bray (1971) and Porter (2008, "Calculation of the
// hydrodynamic coefficients for cylinders of rectangular cross-section oscillating in the free
// surface", Univ. of Bristol report), written here from the method (no code or values taken).
// The section has half-beam b and draught T in depth h; the gap under it is d = h - T.
//   Under the body (0 < y < b, symmetric in y): phi = ((z + h)^2 - y^2) / (2d)
//       + sum_m a_m chi_m(z) cosh(m pi y / d) / cosh(m pi b / d),  chi_m orthonormal on the gap;
//   outside (y > b): phi = sum_n c_n psi_n(z) E_n(y), psi_n the orthonormal depth modes
//       (cosh k0(z + h), cos kn(z + h)), E_0 = e^{i k0 (y - b)}, E_n = e^{-kn (y - b)} (e^{-i omega t}).
// Continuity of phi on the gap (projected on chi_m) and of phi_y on the whole depth (projected on
// psi_n, with phi_y = 0 on the body's side) give a linear system for a_m; then
//   a33 - (i / omega) b33 = 2 rho int_0^b phi(y, -T) dy   (the solver's convention, per unit velocity).
#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "finite_depth_series.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::testing {

struct HeaveCoefficients {
  double added_mass = 0.0;  // [kg/m]
  double damping = 0.0;     // [kg/(m s)]
};

inline HeaveCoefficients rectangle_heave_finite_depth(double half_beam, double draft, double depth, double omega,
                                                       double rho, double g, int gap_modes = 200) {
  using complex = std::complex<double>;
  const double pi = 3.14159265358979323846;
  const double b = half_beam, d = depth - draft, h = depth;
  const double big_k = omega * omega / g;
  const int m_count = gap_modes + 1;
  const int n_count = static_cast<int>(std::ceil(gap_modes * h / d)) + 1;
  // Depth modes: wave numbers and norms; mode 0 propagates.
  std::vector<double> k(n_count), norm(n_count);
  k[0] = waves::propagating_wave_number(big_k, h);
  norm[0] = std::sqrt(0.5 * h * (1.0 + std::sinh(2.0 * k[0] * h) / (2.0 * k[0] * h)));
  for (int n = 1; n < n_count; ++n) {
    k[n] = evanescent_root(n, big_k * h) / h;
    norm[n] = std::sqrt(0.5 * h * (1.0 + std::sin(2.0 * k[n] * h) / (2.0 * k[n] * h)));
  }
  // int_0^d cos(alpha u) Z_n(u) du, Z_0 = cosh(k0 u), Z_n = cos(kn u) (u = z + h).
  const auto overlap = [&](double alpha, int n) {
    if (n == 0) {
      const double beta = k[0];
      return (alpha * std::sin(alpha * d) * std::cosh(beta * d) + beta * std::cos(alpha * d) * std::sinh(beta * d)) /
             (alpha * alpha + beta * beta);
    }
    const double beta = k[n];
    if (std::abs(alpha - beta) < 1e-12 * beta) return 0.5 * d + std::sin(2.0 * beta * d) / (4.0 * beta);
    return 0.5 * (std::sin((alpha - beta) * d) / (alpha - beta) + std::sin((alpha + beta) * d) / (alpha + beta));
  };
  Eigen::MatrixXd coupling(m_count, n_count);  // L_mn = <chi_m, psi_n> over the gap
  Eigen::VectorXd gap_integral(n_count);       // P_n = int_gap psi_n
  for (int n = 0; n < n_count; ++n) {
    gap_integral(n) = (n == 0 ? std::sinh(k[0] * d) / k[0] : std::sin(k[n] * d) / k[n]) / norm[n];
    for (int m = 0; m < m_count; ++m) {
      const double chi_scale = m == 0 ? 1.0 / std::sqrt(d) : std::sqrt(2.0 / d);
      coupling(m, n) = chi_scale * overlap(m * pi / d, n) / norm[n];
    }
  }
  Eigen::VectorXcd lambda(n_count);  // d/dy of E_n at y = b
  lambda(0) = complex(0.0, k[0]);
  for (int n = 1; n < n_count; ++n) lambda(n) = -k[n];
  Eigen::VectorXd mu(m_count), particular(m_count);  // mu_m = (m pi / d) tanh(m pi b / d), Q_m
  for (int m = 0; m < m_count; ++m) {
    mu(m) = m == 0 ? 0.0 : (m * pi / d) * std::tanh(m * pi * b / d);
    particular(m) = m == 0 ? (d * d * d / 3.0 - b * b * d) / (2.0 * d) / std::sqrt(d)
                           : std::sqrt(2.0 / d) * (2.0 * d * d * d * std::pow(-1.0, m) / std::pow(m * pi, 2)) / (2.0 * d);
  }
  Eigen::MatrixXcd system(m_count, m_count);
  Eigen::VectorXcd rhs(m_count);
  for (int m = 0; m < m_count; ++m) {
    complex forcing = particular(m);
    for (int n = 0; n < n_count; ++n) forcing += (b / d) * coupling(m, n) * gap_integral(n) / lambda(n);
    rhs(m) = forcing;
    for (int mp = 0; mp < m_count; ++mp) {
      complex sum = 0.0;
      for (int n = 0; n < n_count; ++n) sum += coupling(m, n) * coupling(mp, n) / lambda(n);
      system(m, mp) = sum * mu(mp) - (m == mp ? 1.0 : 0.0);
    }
  }
  const Eigen::VectorXcd a = system.partialPivLu().solve(rhs);
  complex bottom = (d * d * b - b * b * b / 3.0) / (2.0 * d);  // int_0^b phi_p(y, -T) dy
  bottom += a(0) * b / std::sqrt(d);
  for (int m = 1; m < m_count; ++m) {
    bottom += a(m) * std::sqrt(2.0 / d) * std::pow(-1.0, m) * (d / (m * pi)) * std::tanh(m * pi * b / d);
  }
  return {2.0 * rho * bottom.real(), 2.0 * rho * omega * bottom.imag()};
}

}  // namespace seastrip::testing
