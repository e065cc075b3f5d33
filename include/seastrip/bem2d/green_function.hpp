#pragma once
/// \file
/// Deep-water 2D free-surface Green function and its analytic integrals over straight panels.
///
/// Convention of this file only: time factor e^{-i omega t} (the numerics brief's convention);
/// the solver conjugates at its public boundary to seastrip's e^{+i omega t} (docs/conventions.md).
/// Coordinates: y horizontal, z up, fluid in z < 0, wave number K = omega^2 / g.
///
///   G(p, q) = ln r1 - ln r2 - 2 Re[e^w E1(w)] - 2 pi i e^w,   w = K[(z + zeta) + i|y - eta|]
///
/// with r1 = |p - q|, r2 = |p - q_bar|, q_bar the image of q in z = 0 (Wehausen & Laitone 1960;
/// Mackay 2021; numerics brief 1.1). G satisfies G_z = K G on z = 0, is symmetric in p and q, and
/// behaves as -2 pi i e^{K(z+zeta) + i K|y-eta|} far away (outgoing waves).
///
/// Panel integrals (numerics brief 1.2) are split into a frequency-independent Rankine part
/// (ln r1 - ln r2), computed once per section, and a wave part evaluated per frequency from
/// per-node terms so that each E1 evaluation is shared by the two panels meeting at a node.

#include <complex>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/point2.hpp"

namespace seastrip::bem2d {

/// G and its gradient with respect to the field point.
struct GreenValue {
  std::complex<double> value;
  std::complex<double> d_dy;
  std::complex<double> d_dz;
};

/// Point value of G(field, source) and its field-point gradient for wave number K > 0.
/// Requires field != source; both at z <= 0.
[[nodiscard]] GreenValue free_surface_green_function(Point2 field, Point2 source, double wave_number);

/// Terms of the wave part evaluated at one panel node q, for one field point p.
/// Uses w_hat = K(z + zeta) - i K (y - eta), which has the same Re[e^w E1(w)] as w and is
/// analytic along a panel; when eta == y exactly the node is taken on the side eta < y
/// (Im w_hat = -0), a rule every panel sharing the node applies alike, so cached values agree.
struct NodeWaveTerms {
  std::complex<double> antiderivative;  ///< F(w_hat) = e^{w_hat} E1(w_hat) + ln w_hat
  std::complex<double> scaled_e1;       ///< e^{w_hat} E1(w_hat) (unused, +inf, at w_hat = 0)
  std::complex<double> exp_w;           ///< e^{w}, w = K(z + zeta) + i K |y - eta|
  double side = 1.0;                    ///< sgn(y - eta), with 0 counted as +1
};

/// Node terms for field point `field` and node `node` at wave number K.
/// `need_derivative` = false skips e^{w_hat} E1(w_hat) (potential-only rows, e.g. on the lid).
[[nodiscard]] NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number,
                                            bool need_derivative = true);
/// The same with e^{w_hat} given: it separates, e^{w_hat} = (e^{K z} e^{-i K y}) (e^{K zeta} e^{i K eta}),
/// so an influence matrix needs one complex exponential per point and node instead of one per pair.
[[nodiscard]] NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, std::complex<double> exp_w_hat,
                                            bool need_derivative);
/// Log(w_hat / K) = Log((z + zeta) - i (y - eta)), with the node rule above at y == eta: fixed by
/// the geometry, so an assembly keeps it per field point and node and saves a logarithm and an
/// arctangent per pair and frequency.
[[nodiscard]] std::complex<double> node_log_geometry(Point2 field, Point2 node);
/// Node terms with e^{w_hat} and Log(w_hat) = ln K + node_log_geometry(field, node) given (K > 0
/// leaves the argument, and so the branch, alone).
[[nodiscard]] NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, std::complex<double> exp_w_hat,
                                            std::complex<double> log_w_hat, bool need_derivative);

/// Wave-part integrals over the straight panel q1 -> q2 seen from the field point.
struct PanelWaveIntegrals {
  double real_e1 = 0.0;                  ///< integral of Re[e^w E1(w)] ds
  double real_e1_normal_derivative = 0.0;  ///< d/dn_field of real_e1
  std::complex<double> radiating;        ///< integral of e^w ds
  std::complex<double> radiating_normal_derivative;  ///< d/dn_field of `radiating`

  /// Wave part of the integral of G: -2 real_e1 - 2 pi i radiating.
  [[nodiscard]] std::complex<double> potential() const {
    return -2.0 * real_e1 - std::complex<double>(0.0, 2.0 * pi) * radiating;
  }
  /// Wave part of d/dn of the integral of G.
  [[nodiscard]] std::complex<double> normal_derivative() const {
    return -2.0 * real_e1_normal_derivative - std::complex<double>(0.0, 2.0 * pi) * radiating_normal_derivative;
  }
};

/// Analytic wave-part integrals (numerics brief 1.2, with the branch cut crossing handled by the
/// jump of F across the negative real axis instead of a split evaluation). `normal` is the unit
/// vector along which the field-point derivative is taken; t1, t2 are the node terms of q1, q2.
[[nodiscard]] PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1,
                                                      Point2 q2, const NodeWaveTerms& t1,
                                                      const NodeWaveTerms& t2, double wave_number);

/// Rankine part: integral of (ln r1 - ln r2) ds over q1 -> q2 and its derivative along `normal`.
struct PanelRankineIntegrals {
  double potential = 0.0;
  double normal_derivative = 0.0;
};

/// Closed-form Rankine integrals (Hess & Smith). When `field_on_panel` is true the field point is
/// the panel's own collocation point: the principal-value derivative (0) is returned and the
/// caller adds the jump pi.
[[nodiscard]] PanelRankineIntegrals rankine_panel_integrals(Point2 field, Point2 normal, Point2 q1,
                                                            Point2 q2, bool field_on_panel);

/// Integral of ln|p - q| ds over the straight panel q1 -> q2 (exact).
[[nodiscard]] double log_distance_panel_integral(Point2 field, Point2 q1, Point2 q2);
/// Its derivative with respect to the field point along `normal` (exact; the principal value,
/// 0, when the field point lies on the panel).
[[nodiscard]] double log_distance_panel_normal_derivative(Point2 field, Point2 normal, Point2 q1, Point2 q2);

/// Full integral of G over the panel (Rankine + wave) and its normal derivative, for tests and
/// for isolated evaluations such as free-surface elevations. Not for assembly loops.
struct PanelIntegrals {
  std::complex<double> potential;
  std::complex<double> normal_derivative;
};
[[nodiscard]] PanelIntegrals panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2,
                                             double wave_number, bool field_on_panel = false);

}  // namespace seastrip::bem2d
