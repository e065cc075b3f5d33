#pragma once
/// \file
/// The 2D free-surface Green function in water of finite depth h over a flat rigid bottom.
///
/// Conventions as green_function.hpp (e^{-i omega t}, y horizontal, z up, the free surface at
/// z = 0, the bottom at z = -h, K = omega^2 / g). G_h satisfies G_z = K G on z = 0, G_z = 0 on
/// z = -h, behaves as ln r1 at the source and radiates waves of the wave number k0
/// (k0 tanh k0 h = K):
///
///   G_h ~ -(i pi / (k0 N0)) cosh k0(z + h) cosh k0(zeta + h) e^{i k0 |y - eta|},
///   N0 = (h / 2)(1 + sinh(2 k0 h) / (2 k0 h))          (John 1950; Wehausen & Laitone 1960, 13).
///
/// It is split into parts that the solver integrates over panels in the way each allows:
///
///   G_h = G (deep water, green_function.hpp, analytic panel integrals)
///       + ln(r3 / 2h)   (the bottom image of the source, r3 = |p - (eta, -2h - zeta)|, analytic)
///       + R             (smooth in the whole fluid layer: Gauss points on panels).
///
/// R is the Fourier integral (docs/theory/bem2d.md, "Finite depth", eq. FD-3)
///
///   R = PV int_0^inf [rho(s) cos(s (y - eta)) - E] ds / s  +  i pi sum_poles Res,
///   rho(s) = -[alpha e^{s(z+zeta)} + 2 beta cosh s(z-zeta) + gamma e^{-s(z+zeta)}],
///   E = e^{-2sh}, P = s + K, M = s - K, D = M - P E,
///   alpha = E P^2 / (M D), beta = E P / D, gamma = E^2 P / D,
///
/// with simple poles at s = K (M = 0: the deep-water wave taken out) and s = k0 (D = 0: the
/// finite-depth wave). Every term carries E, so the integrand decays as e^{-s (2h - |z - zeta|)}:
/// R varies on the scale of the depth, not of the panels. The principal value is taken by
/// subtracting Res / (s - p) over the range of integration (its principal value is a logarithm)
/// and integrating the smooth rest by composite Gauss-Legendre quadrature. An infinite K
/// (the infinite-frequency limit, G = 0 on z = 0) has no poles: alpha = E / (1 + E),
/// beta = -E / (1 + E), gamma = -E^2 / (1 + E).

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "seastrip/bem2d/green_function.hpp"
#include "seastrip/core/point2.hpp"

namespace seastrip::bem2d {

class FiniteDepthGreenFunction {
 public:
  /// K = omega^2 / g [rad/m] (> 0, or +inf for the infinite-frequency limit), depth h [m] (> 0,
  /// finite), and the largest |y - eta| and |z - zeta| [m] of the pairs to be evaluated, which
  /// set the quadrature (accuracy about 1e-10 of the value within them).
  FiniteDepthGreenFunction(double wave_number, double depth, double horizontal_span, double vertical_span);
  /// Not usable before rebuild(): for storage that is rebuilt at each frequency.
  FiniteDepthGreenFunction() = default;
  /// The same as constructing anew with these arguments, reusing this one's storage (it only
  /// grows): a section solver rebuilds one per thread at every frequency.
  void rebuild(double wave_number, double depth, double horizontal_span, double vertical_span);

  [[nodiscard]] double wave_number() const noexcept { return wave_number_; }
  [[nodiscard]] double depth() const noexcept { return depth_; }
  /// k0 with k0 tanh(k0 h) = K (+inf for an infinite K).
  [[nodiscard]] double propagating_wave_number() const noexcept { return propagating_; }
  [[nodiscard]] std::size_t quadrature_nodes() const noexcept { return nodes_.size(); }

  /// e^{+-s z}, cos(s y) and sin(s y) of a set of points at every quadrature node, so that a pair
  /// costs a few operations per node (the integrand separates in the field and source points).
  class Table {
   public:
    [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }
    [[nodiscard]] Point2 point(std::size_t index) const { return points_[index]; }

   private:
    friend class FiniteDepthGreenFunction;
    std::vector<Point2> points_;
    std::size_t node_count_ = 0;
    std::vector<double> grow_, decay_, cosine_, sine_;  ///< point-major: [point * nodes + node]
  };
  [[nodiscard]] Table tabulate(std::span<const Point2> points) const;

  /// R and its gradient with respect to the field point, between two points of a table.
  [[nodiscard]] GreenValue smooth_part(const Table& table, std::size_t field, std::size_t source) const;
  /// The same for one pair (tabulates the two points: for tests and isolated evaluations).
  [[nodiscard]] GreenValue smooth_part(Point2 field, Point2 source) const;
  /// G_h and its gradient at one pair: deep-water G + ln(r3 / 2h) + R. Requires field != source.
  [[nodiscard]] GreenValue value(Point2 field, Point2 source) const;

  /// One term of R's quadrature, for the separated (matrix) evaluation: R = sum over terms of
  /// weight * [value part], with weight w/s for the potential and w for the gradient; a pole
  /// enters as a term at s = p with the complex weight (i pi - the subtracted sum) and the
  /// residue's coefficients. `constant` is the source-independent -sum w E / s.
  struct Term {
    double s = 0.0;
    std::complex<double> weight;
    double alpha = 0.0, beta = 0.0, gamma = 0.0;
  };
  [[nodiscard]] std::vector<Term> terms() const;
  /// The same into `out` (cleared first; its storage reused).
  void terms(std::vector<Term>& out) const;
  [[nodiscard]] double constant_term() const;

 private:
  struct Node {
    double s = 0.0, weight = 0.0;
    double alpha = 0.0, beta = 0.0, gamma = 0.0, e = 0.0;
  };
  struct Pole {
    double s = 0.0;
    /// The residue of alpha e^{s(z+zeta)} + 2 beta cosh s(z-zeta) + gamma e^{-s(z+zeta)} at the
    /// pole is a e^{p(z+zeta)} + b [e^{p(z-zeta)} + e^{-p(z-zeta)}] e^{-2ph} + c e^{-p(z+zeta)} e^{-4ph}
    /// (the powers of E folded into the exponents, so that nothing overflows).
    double a = 0.0, b = 0.0, c = 0.0;
    /// The rule's sum of weight / (s - p) over [0, s_max] minus its principal value
    /// ln((s_max - p) / p): what the subtracted Res / (s - p) leaves (0 for a pole beyond s_max).
    double window_sum = 0.0;
  };
  void build_nodes(double horizontal_span, double vertical_span);
  /// Takes each pole's Res / (s - p) out of the real parts and adds i pi Res.
  void add_poles(Point2 field, Point2 source, GreenValue& value, double& real_value, double& real_dy,
                 double& real_dz) const;

  double wave_number_ = 0.0, depth_ = 0.0, propagating_ = 0.0;
  bool infinite_frequency_ = false;
  std::vector<Node> nodes_;
  std::vector<Pole> poles_;
  std::vector<double> breaks_;  ///< build_nodes' scratch
};

/// A straight source panel q1 -> q2.
struct SourcePanel {
  Point2 start, end;
};

/// The finite-depth additions ln(r3 / 2h) + R integrated over source panels, seen from field
/// points: potential(i, j) = int_j [ln(r3 / 2h) + R](p_i, q) ds and normal_derivative(i, j) its
/// derivative along normals[i] at p_i. The bottom image is integrated analytically, R by
/// 3-point Gauss-Legendre along each panel (R varies on the scale of the depth). R separates in
/// the field and source points node by node (e^{s z} e^{s zeta}, cos s(y - eta) = ...), so both
/// matrices are products of a field-point and a source-panel feature matrix, 4 features per
/// quadrature node: one matrix product instead of a quadrature per pair.
struct FiniteDepthInfluence {
  Eigen::MatrixXcd potential;
  Eigen::MatrixXcd normal_derivative;
};
[[nodiscard]] FiniteDepthInfluence finite_depth_influence(double wave_number, double depth, std::span<const Point2> fields,
                                                          std::span<const Point2> normals,
                                                          std::span<const SourcePanel> sources);

/// What finite_depth_influence needs at each call, kept for the next: the Green function, its
/// terms, the feature matrices and the products, in buffers that only grow, so that calls of
/// the sizes met before allocate nothing (a section solver keeps one per thread).
class FiniteDepthScratch {
 public:
  /// potential(i, j) and normal_derivative(i, j) of the last call (fields x sources).
  [[nodiscard]] Eigen::Map<const Eigen::MatrixXcd> potential() const { return {potential_.data(), rows_, columns_}; }
  [[nodiscard]] Eigen::Map<const Eigen::MatrixXcd> normal_derivative() const { return {derivative_.data(), rows_, columns_}; }

 private:
  friend void finite_depth_influence(double, double, std::span<const Point2>, std::span<const Point2>, std::span<const SourcePanel>,
                                     FiniteDepthScratch&);
  /// A rows x columns view of `buffer`, grown if needed.
  template <typename Scalar>
  static Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> view(std::vector<Scalar>& buffer, Eigen::Index rows,
                                                                                 Eigen::Index columns) {
    const auto size = static_cast<std::size_t>(std::max<Eigen::Index>(rows * columns, 1));
    if (buffer.size() < size) buffer.resize(size);
    return {buffer.data(), rows, columns};
  }
  FiniteDepthGreenFunction green_;
  std::vector<FiniteDepthGreenFunction::Term> terms_;
  std::vector<double> field_potential_real_, field_potential_imaginary_, field_derivative_real_, field_derivative_imaginary_;
  std::vector<double> source_features_, product_real_, product_imaginary_;
  std::vector<std::complex<double>> potential_, derivative_;
  Eigen::Index rows_ = 0, columns_ = 0;
};

/// finite_depth_influence into `scratch` (its potential() and normal_derivative()), the same to
/// the bit as the returning form.
void finite_depth_influence(double wave_number, double depth, std::span<const Point2> fields, std::span<const Point2> normals,
                            std::span<const SourcePanel> sources, FiniteDepthScratch& scratch);

}  // namespace seastrip::bem2d
