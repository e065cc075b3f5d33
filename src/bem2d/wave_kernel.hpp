#pragma once
// Private to bem2d: the wave part of the panel kernel (green_function.hpp documents it), inline so
// that the section solver's assembly loop runs it without calls. Through calls, each node's and
// panel's complex arguments and results went through the stack in halves and were read back
// whole, stalled store-to-load forwards that were a fifth of the assembly (perf). The public
// functions of green_function.hpp call these.

#include <array>
#include <cmath>
#include <complex>
#include <utility>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/bem2d/green_function.hpp"
#include "seastrip/core/constants.hpp"
#include "entire_part_table.hpp"

namespace seastrip::bem2d::detail {

using complex = std::complex<double>;

// {f(0), ..., f(Count - 1)}, each element built from its initialiser.
template <int Count, typename Function>
inline auto array_of(Function f) {
  return [&]<int... k>(std::integer_sequence<int, k...>) {
    return std::array<decltype(f(0)), Count>{f(k)...};
  }(std::make_integer_sequence<int, Count>{});
}

// w_hat = K(z + zeta) - i K(y - eta), with dy == 0 giving Im w_hat = -0.0 (the side eta < y).
inline complex node_w_hat(Point2 field, Point2 node, double wave_number) {
  const double dy = field.y - node.y;
  return {wave_number * (field.z + node.z), dy == 0.0 ? -0.0 : -wave_number * dy};
}

// The node's terms from its w_hat, e^{w_hat} and E1 values.
inline NodeWaveTerms node_terms_from(Point2 field, Point2 node, complex w_hat, complex exp_w_hat, const ScaledE1AndAntiderivative& e1,
                                     bool need_derivative) {
  NodeWaveTerms terms;
  terms.side = field.y - node.y >= 0.0 ? 1.0 : -1.0;
  terms.antiderivative = e1.antiderivative;
  if (need_derivative && w_hat != 0.0) terms.scaled_e1 = e1.scaled_e1;
  // w = K(z+zeta) + i K|dy| is w_hat itself (side -1) or its conjugate (side +1).
  terms.exp_w = terms.side > 0.0 ? std::conj(exp_w_hat) : exp_w_hat;
  return terms;
}

inline NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, complex exp_w_hat, complex log_w_hat,
                                     bool need_derivative) {
  const complex w_hat = node_w_hat(field, node, wave_number);
  return node_terms_from(field, node, w_hat, exp_w_hat, scaled_e1_and_antiderivative(w_hat, exp_w_hat, log_w_hat, need_derivative),
                         need_derivative);
}

// e^w - 1 as exp_minus_one gives it, for Count (2 or 4) nodes: by expm1_near_zero's Horner
// scheme in two-lane vectors (GCC vector extensions: SSE2 on x86-64), each lane's operations in
// its order, so each value to the bit as alone, where the group has a node near w = 0. That
// series is a chain of eight dependent complex products: at low frequencies, where most of a
// section's nodes lie that close, formed one node at a time it was the larger part of a ship's
// node terms (perf).
template <int Count>
inline void exp_minus_one_group(const std::array<complex, Count>& w, const std::array<complex, Count>& exp_w, std::array<complex, Count>& out) {
  using lanes = double __attribute__((vector_size(16)));
  constexpr int vectors = Count / 2;
  std::array<bool, Count> near;
  bool any_near = false;
  for (int k = 0; k < Count; ++k) {
    near[k] = w[k].real() * w[k].real() + w[k].imag() * w[k].imag() < near_zero_modulus_squared;
    any_near = any_near || near[k];
    out[k] = exp_w[k] - 1.0;
  }
  if (!any_near) return;
  // All the group's pairs at once: their chains are independent, and side by side the
  // processor overlaps them (one chain is latency-bound).
  lanes wr[vectors], wi[vectors], sr[vectors], si[vectors];
  for (int v = 0; v < vectors; ++v) {
    wr[v] = lanes{w[2 * v].real(), w[2 * v + 1].real()}, wi[v] = lanes{w[2 * v].imag(), w[2 * v + 1].imag()};
    sr[v] = lanes{1.0, 1.0}, si[v] = lanes{0.0, 0.0};
  }
  for (int k = 9; k >= 2; --k) {
    const double inverse = 1.0 / k;
    for (int v = 0; v < vectors; ++v) {
      const lanes tr = wr[v] * inverse, ti = wi[v] * inverse;
      const lanes r = 1.0 + (tr * sr[v] - ti * si[v]);
      si[v] = tr * si[v] + ti * sr[v];
      sr[v] = r;
    }
  }
  for (int v = 0; v < vectors; ++v) {
    const lanes er = wr[v] * sr[v] - wi[v] * si[v], ei = wr[v] * si[v] + wi[v] * sr[v];
    for (int l = 0; l < 2; ++l) {
      if (near[2 * v + l]) out[2 * v + l] = {er[l], ei[l]};
    }
  }
}

using FourLanes = DoubleLanes<4>::type;

inline void split_into_lanes(const std::array<complex, 4>& z, FourLanes& re, FourLanes& im) {
  re = FourLanes{z[0].real(), z[1].real(), z[2].real(), z[3].real()}, im = FourLanes{z[0].imag(), z[1].imag(), z[2].imag(), z[3].imag()};
}

// from_entire_part_with for four nodes in four lanes, with the table's g evaluated and left in
// them: F = g - (e^w - 1) ln w and, where asked, e^w E1 = g - e^w ln w (Fortran-rule products,
// as the scalar code forms them), with e^{w_hat} given both in the lanes and as numbers (the
// series of e^w - 1 near w = 0 takes the numbers). With g stored and each node's products formed
// one by one, as the two-lane build does, the half-section's solve took 2 % longer (measured).
inline void entire_part_terms_in_four_lanes(const std::array<complex, 4>& w, const std::array<complex, 4>& exp_w_hat, const FourLanes& exp_re,
                                            const FourLanes& exp_im, const std::array<complex, 4>& log_w_hat, bool need_scaled,
                                            FourLanes& f_re, FourLanes& f_im, FourLanes& s_re, FourLanes& s_im) {
  FourLanes g_re, g_im;
  entire_part_table().evaluate_in_lanes<1, 4>(w.data(), &g_re, &g_im);
  std::array<complex, 4> exp_minus_one_w;
  exp_minus_one_group<4>(w, exp_w_hat, exp_minus_one_w);
  FourLanes log_re, log_im, em1_re, em1_im;
  split_into_lanes(log_w_hat, log_re, log_im);
  split_into_lanes(exp_minus_one_w, em1_re, em1_im);
  f_re = g_re - (em1_re * log_re - em1_im * log_im), f_im = g_im - (em1_re * log_im + em1_im * log_re);
  s_re = FourLanes{}, s_im = FourLanes{};
  if (need_scaled) s_re = g_re - (exp_re * log_re - exp_im * log_im), s_im = g_im - (exp_re * log_im + exp_im * log_re);
}

// node_wave_terms for Count (2 or 4) nodes seen from one field point, the table's polynomials
// evaluated side by side in two-lane vectors; each result to the bit as node_wave_terms gives it
// (one node off the table sends the group one by one). The four-lane build's counterpart is
// node_terms_in_four_lanes.
template <int Count>
inline void node_wave_terms_group(Point2 field, const std::array<Point2, Count>& nodes, double wave_number,
                                  const std::array<complex, Count>& exp_w_hat, const std::array<complex, Count>& log_w_hat,
                                  bool need_derivative, const std::array<NodeWaveTerms*, Count>& out) {
  static_assert(Count == 2 || Count == 4);
  std::array<complex, Count> w, g;
  bool all_in_table = true;
  for (int k = 0; k < Count; ++k) {
    w[k] = node_w_hat(field, nodes[k], wave_number);
    all_in_table = all_in_table && table_covers(w[k]);
  }
  if (!all_in_table) {
    for (int k = 0; k < Count; ++k) *out[k] = node_wave_terms(field, nodes[k], wave_number, exp_w_hat[k], log_w_hat[k], need_derivative);
    return;
  }
  entire_part_table().evaluate<Count / 2>(w.data(), g.data());
  std::array<complex, Count> exp_minus_one_w;
  exp_minus_one_group<Count>(w, exp_w_hat, exp_minus_one_w);
  for (int k = 0; k < Count; ++k) {
    *out[k] = node_terms_from(field, nodes[k], w[k], exp_w_hat[k],
                              from_entire_part_with(g[k], exp_w_hat[k], exp_minus_one_w[k], log_w_hat[k], need_derivative), need_derivative);
  }
}

// node_wave_terms_group for four nodes seen from one field point, in four lanes throughout: w,
// the table's check, e^w from the nodes' factors, F, e^w E1 and the terms' side, so that no
// per-node value goes through memory between the steps (built node by node as arrays, they did).
// Symmetric: nodes a = nodes[0], b = nodes[1] of a symmetric section and their mirror images
// (-eta, zeta), whose factors are the conjugates, in the lanes {a, b, image of a, image of b};
// else the four consecutive nodes nodes[0..3]. `nodes` and `factors` point into the solver's
// arrays and are read in place. Each result to the bit as node_wave_terms gives it; one node off
// the table sends all four through it.
template <bool Symmetric>
inline void node_terms_in_four_lanes(Point2 field, const Point2* nodes, const complex* factors, double wave_number, complex field_factor,
                                     const std::array<complex, 4>& log_w_hat, bool need_derivative, const std::array<NodeWaveTerms*, 4>& out) {
  using lanes = typename DoubleLanes<4>::type;
  // Lane k's node and whether it is a mirror image.
  constexpr std::array<int, 4> node_of = Symmetric ? std::array<int, 4>{0, 1, 0, 1} : std::array<int, 4>{0, 1, 2, 3};
  constexpr std::array<bool, 4> image = {false, false, Symmetric, Symmetric};
  const auto lane_node = [&](int k) { return image[k] ? Point2{-nodes[node_of[k]].y, nodes[node_of[k]].z} : nodes[node_of[k]]; };
  const auto lane_factor = [&](int k) { return image[k] ? std::conj(factors[node_of[k]]) : factors[node_of[k]]; };
  const lanes node_y = {lane_node(0).y, lane_node(1).y, lane_node(2).y, lane_node(3).y};
  const lanes node_z = {lane_node(0).z, lane_node(1).z, lane_node(2).z, lane_node(3).z};
  // node_w_hat: w_hat = K(z + zeta) - i K(y - eta), Im w_hat = -0.0 where y == eta.
  const lanes dy = field.y - node_y;
  const lanes w_re = wave_number * (field.z + node_z);
  const lanes w_im = dy == 0.0 ? lanes{-0.0, -0.0, -0.0, -0.0} : -wave_number * dy;
  // table_covers (and EntirePartTable::covers), lane by lane.
  const lanes modulus_squared = w_re * w_re + w_im * w_im;
  const auto covered = (w_re != 0.0 || w_im != 0.0) && modulus_squared < table_modulus_squared_limit && w_re <= 0.0 &&
                       w_re > -static_cast<double>(EntirePartTable::re_cells) && (w_im < 0.5 * EntirePartTable::im_cells) &&
                       (w_im > -0.5 * EntirePartTable::im_cells);
  // e^{w_hat} = field factor x node factor (x its conjugate for an image), as a complex product.
  const lanes factor_re = {lane_factor(0).real(), lane_factor(1).real(), lane_factor(2).real(), lane_factor(3).real()};
  const lanes factor_im = {lane_factor(0).imag(), lane_factor(1).imag(), lane_factor(2).imag(), lane_factor(3).imag()};
  const lanes exp_re = field_factor.real() * factor_re - field_factor.imag() * factor_im;
  const lanes exp_im = field_factor.real() * factor_im + field_factor.imag() * factor_re;
  const std::array<complex, 4> w = {complex(w_re[0], w_im[0]), complex(w_re[1], w_im[1]), complex(w_re[2], w_im[2]), complex(w_re[3], w_im[3])};
  const std::array<complex, 4> exp_w_hat = {complex(exp_re[0], exp_im[0]), complex(exp_re[1], exp_im[1]), complex(exp_re[2], exp_im[2]),
                                            complex(exp_re[3], exp_im[3])};
  if (!(covered[0] && covered[1] && covered[2] && covered[3])) {
    for (int k = 0; k < 4; ++k) *out[k] = node_wave_terms(field, lane_node(k), wave_number, exp_w_hat[k], log_w_hat[k], need_derivative);
    return;
  }
  lanes f_re, f_im, s_re, s_im;
  entire_part_terms_in_four_lanes(w, exp_w_hat, exp_re, exp_im, log_w_hat, need_derivative, f_re, f_im, s_re, s_im);
  // node_terms_from: the side sgn(y - eta) (0 counted +1), and e^w = conj(e^{w_hat}) on side +1.
  const auto positive = dy >= 0.0;
  const lanes side = positive ? lanes{1.0, 1.0, 1.0, 1.0} : lanes{-1.0, -1.0, -1.0, -1.0};
  const lanes exp_w_im = positive ? -exp_im : exp_im;
  for (int k = 0; k < 4; ++k) {
    NodeWaveTerms& terms = *out[k];
    terms.side = side[k];
    terms.antiderivative = {f_re[k], f_im[k]};
    terms.scaled_e1 = need_derivative ? complex(s_re[k], s_im[k]) : complex(0.0);
    terms.exp_w = {exp_re[k], exp_w_im[k]};
  }
}

// What the wave integrals need of a source panel alone at wave number K, formed once per panel
// and frequency: per field point it had cost a square root and five divisions.
struct PanelChord {
  double length = 0.0;
  complex direction;           // e^{i alpha} = (q2 - q1) / L
  complex delta;               // L K (sin alpha - i cos alpha): w2 - w1 on side s = +1; s = -1 has its conjugate
  double scale = 0.0;          // L / |delta|^2, the same on either side
  bool closed_form = false;    // |delta| >= 1/64 (linear_exponent_integral's choice)
  complex series_factor;       // (e^delta - 1) / delta on side s = +1 where !closed_form; s = -1 has its conjugate
  complex integration_factor;  // -i e^{i alpha} / K
};

inline PanelChord panel_chord(Point2 q1, Point2 q2, double wave_number) {
  const Point2 chord = q2 - q1;
  PanelChord out;
  out.length = norm(chord);
  out.direction = complex(chord.y / out.length, chord.z / out.length);
  out.delta = out.length * (wave_number * complex(out.direction.imag(), -out.direction.real()));
  const double modulus_squared = out.delta.real() * out.delta.real() + out.delta.imag() * out.delta.imag();
  out.scale = out.length / modulus_squared;
  out.closed_form = modulus_squared >= closed_form_modulus_squared;
  // The series depends on the panel alone: formed per field point, its chain of seven dependent
  // complex products was the panel integrals' largest cost (perf).
  if (!out.closed_form) out.series_factor = linear_exponent_series_factor(out.delta);
  out.integration_factor = complex(0.0, -1.0) * out.direction / wave_number;
  return out;
}

// The chord's delta on side s: d w / ds = K (sin alpha - i s cos alpha) times L.
inline complex chord_delta(const PanelChord& chord, double side) { return side > 0.0 ? chord.delta : std::conj(chord.delta); }
// The chord's series factor on side s, the conjugate's being the conjugate to the bit (real coefficients).
inline complex chord_series_factor(const PanelChord& chord, double side) {
  return side > 0.0 ? chord.series_factor : std::conj(chord.series_factor);
}

inline PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2, const PanelChord& chord,
                                               const NodeWaveTerms& t1, const NodeWaveTerms& t2, double wave_number) {
  const double length = chord.length;
  const complex direction = chord.direction;
  const complex field_normal(normal.y, normal.z);  // N = n_y + i n_z
  const double sin_alpha = direction.imag();
  const double cos_alpha = direction.real();

  complex jump_antiderivative = 0.0;
  complex jump_scaled_e1 = 0.0;
  PanelWaveIntegrals result;

  // d w / ds along the panel for a given side s = sgn(y - eta)
  const auto slope = [&](double side) {
    return wave_number * complex(sin_alpha, -side * cos_alpha);
  };
  const auto radiating_normal_factor = [&](double side) {
    return wave_number * complex(normal.z, side * normal.y);
  };

  if (t1.side == t2.side) {
    const complex delta = chord_delta(chord, t1.side);
    const complex integral = chord.closed_form ? linear_exponent_closed_form(chord.scale, t1.exp_w, t2.exp_w, delta)
                                               : linear_exponent_series_with_factor(length, t1.exp_w, chord_series_factor(chord, t1.side));
    result.radiating = integral;
    result.radiating_normal_derivative = radiating_normal_factor(t1.side) * integral;
  } else {
    // The panel passes below/above the field point: w_hat crosses the negative real axis at
    // eta = y. F and e^w E1 jump there (numerics brief 1.2); so does the sign s in e^w.
    const double fraction = (field.y - q1.y) / (q2.y - q1.y);
    const double crossing_depth = wave_number * (field.z + q1.z + fraction * (q2.z - q1.z));  // = -u
    const double exp_crossing = std::exp(crossing_depth);
    const double s1 = t1.side;
    jump_antiderivative = complex(0.0, -s1 * 2.0 * pi) * (-std::expm1(crossing_depth));
    jump_scaled_e1 = complex(0.0, s1 * 2.0 * pi * exp_crossing);
    const double first_length = fraction * length;
    const double second_length = length - first_length;
    // e^w is real, exp_crossing, where the panel passes the field point's vertical.
    const complex first = linear_exponent_integral(first_length, t1.exp_w, exp_crossing, first_length * slope(t1.side));
    const complex second = linear_exponent_integral(second_length, exp_crossing, t2.exp_w, second_length * slope(t2.side));
    result.radiating = first + second;
    result.radiating_normal_derivative =
        radiating_normal_factor(t1.side) * first + radiating_normal_factor(t2.side) * second;
  }

  // integral Re[e^w E1] ds = Re{ (-i e^{i alpha} / K) [F] },  d/dn = Re{ -N e^{i alpha} [e^w E1] }
  result.real_e1 = (chord.integration_factor * (t2.antiderivative - t1.antiderivative + jump_antiderivative)).real();
  result.real_e1_normal_derivative =
      (-field_normal * direction * (t2.scaled_e1 - t1.scaled_e1 + jump_scaled_e1)).real();
  return result;
}

inline PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2, const NodeWaveTerms& t1,
                                               const NodeWaveTerms& t2, double wave_number) {
  return wave_panel_integrals(field, normal, q1, q2, panel_chord(q1, q2, wave_number), t1, t2, wave_number);
}

// Two-lane vectors (GCC vector extensions: SSE2 on x86-64) for two panels at once, each lane's
// operations in the order of the scalar functions above, so each lane to the bit as alone.
using lanes = double __attribute__((vector_size(16)));
struct ComplexLanes {
  lanes re, im;
};
// The product of complex numbers as the scalar code forms it (bem2d builds with Fortran rules for
// complex arithmetic: a c - b d, a d + b c, no inf/NaN recovery).
inline ComplexLanes times(const ComplexLanes& x, const ComplexLanes& y) {
  return {x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
}

inline ComplexLanes complex_lanes(complex a, complex b) { return {lanes{a.real(), b.real()}, lanes{a.imag(), b.imag()}}; }

// linear_exponent_integral for two panels seen from one side each, both in closed form or both
// by the series (the chords' factors).
inline ComplexLanes linear_exponent_integral_lanes(const PanelChord& chord_a, const PanelChord& chord_b, lanes side, const ComplexLanes& exp_start,
                                                   const ComplexLanes& exp_end) {
  if (chord_a.closed_form) {
    const ComplexLanes delta = complex_lanes(chord_delta(chord_a, side[0]), chord_delta(chord_b, side[1]));
    const lanes dr = delta.re, di = delta.im, scale = {chord_a.scale, chord_b.scale};
    const lanes difference_re = exp_end.re - exp_start.re, difference_im = exp_end.im - exp_start.im;
    return {scale * (difference_re * dr + difference_im * di), scale * (difference_im * dr - difference_re * di)};
  }
  const lanes length = {chord_a.length, chord_b.length};
  return times({length * exp_start.re, length * exp_start.im},
               complex_lanes(chord_series_factor(chord_a, side[0]), chord_series_factor(chord_b, side[1])));
}

// wave_panel_integrals for two panels seen from one field point (on a symmetric section a panel
// and its mirror image), side by side where both lie on one side of the field point's vertical
// and both take the same form of linear_exponent_integral; else one by one. Each result to the
// bit as wave_panel_integrals gives it.
inline void wave_panel_integrals_pair(Point2 field, Point2 normal, Point2 q1a, Point2 q2a, const PanelChord& chord_a, const NodeWaveTerms& t1a,
                                      const NodeWaveTerms& t2a, Point2 q1b, Point2 q2b, const PanelChord& chord_b, const NodeWaveTerms& t1b,
                                      const NodeWaveTerms& t2b, double wave_number, PanelWaveIntegrals& a, PanelWaveIntegrals& b) {
  if (t1a.side != t2a.side || t1b.side != t2b.side || chord_a.closed_form != chord_b.closed_form) {
    a = detail::wave_panel_integrals(field, normal, q1a, q2a, chord_a, t1a, t2a, wave_number);
    b = detail::wave_panel_integrals(field, normal, q1b, q2b, chord_b, t1b, t2b, wave_number);
    return;
  }
  const ComplexLanes direction = complex_lanes(chord_a.direction, chord_b.direction);
  const lanes side = {t1a.side, t1b.side};
  const ComplexLanes integral =
      linear_exponent_integral_lanes(chord_a, chord_b, side, complex_lanes(t1a.exp_w, t1b.exp_w), complex_lanes(t2a.exp_w, t2b.exp_w));
  const ComplexLanes normal_factor = {wave_number * lanes{normal.z, normal.z}, wave_number * (side * normal.y)};
  const ComplexLanes radiating_normal_derivative = times(normal_factor, integral);
  // integral Re[e^w E1] ds = Re{ (-i e^{i alpha} / K) [F] },  d/dn = Re{ -N e^{i alpha} [e^w E1] }
  const ComplexLanes integration_factor = complex_lanes(chord_a.integration_factor, chord_b.integration_factor);
  const ComplexLanes jump_f = {lanes{t2a.antiderivative.real() - t1a.antiderivative.real(), t2b.antiderivative.real() - t1b.antiderivative.real()} + 0.0,
                               lanes{t2a.antiderivative.imag() - t1a.antiderivative.imag(), t2b.antiderivative.imag() - t1b.antiderivative.imag()} + 0.0};
  const ComplexLanes jump_e = {lanes{t2a.scaled_e1.real() - t1a.scaled_e1.real(), t2b.scaled_e1.real() - t1b.scaled_e1.real()} + 0.0,
                               lanes{t2a.scaled_e1.imag() - t1a.scaled_e1.imag(), t2b.scaled_e1.imag() - t1b.scaled_e1.imag()} + 0.0};
  const lanes real_e1 = times(integration_factor, jump_f).re;
  const ComplexLanes minus_normal = {lanes{-normal.y, -normal.y}, lanes{-normal.z, -normal.z}};
  const lanes real_e1_normal_derivative = times(times(minus_normal, direction), jump_e).re;
  a.real_e1 = real_e1[0], b.real_e1 = real_e1[1];
  a.real_e1_normal_derivative = real_e1_normal_derivative[0], b.real_e1_normal_derivative = real_e1_normal_derivative[1];
  a.radiating = {integral.re[0], integral.im[0]}, b.radiating = {integral.re[1], integral.im[1]};
  a.radiating_normal_derivative = {radiating_normal_derivative.re[0], radiating_normal_derivative.im[0]};
  b.radiating_normal_derivative = {radiating_normal_derivative.re[1], radiating_normal_derivative.im[1]};
}

}  // namespace seastrip::bem2d::detail
