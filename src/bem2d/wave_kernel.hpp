#pragma once
// Private to bem2d: the wave part of the panel kernel (green_function.hpp documents it), inline so
// that the section solver's assembly loop runs it without calls. Through calls, each node's and
// panel's complex arguments and results went through the stack in halves and were read back
// whole, stalled store-to-load forwards that were a fifth of the assembly (perf). The public
// functions of green_function.hpp call these.

#include <cmath>
#include <complex>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/bem2d/green_function.hpp"
#include "seastrip/core/constants.hpp"
#include "entire_part_table.hpp"

namespace seastrip::bem2d::detail {

using complex = std::complex<double>;

inline NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, complex exp_w_hat, complex log_w_hat,
                                     bool need_derivative) {
  const double dy = field.y - node.y;
  NodeWaveTerms terms;
  terms.side = dy >= 0.0 ? 1.0 : -1.0;
  const double real_part = wave_number * (field.z + node.z);
  // Im(w_hat) = -K dy, with dy == 0 giving -0.0 (the side eta < y).
  const double imag_part = dy == 0.0 ? -0.0 : -wave_number * dy;
  const complex w_hat(real_part, imag_part);
  const auto e1 = scaled_e1_and_antiderivative(w_hat, exp_w_hat, log_w_hat, need_derivative);
  terms.antiderivative = e1.antiderivative;
  if (need_derivative && w_hat != 0.0) terms.scaled_e1 = e1.scaled_e1;
  // w = K(z+zeta) + i K|dy| is w_hat itself (side -1) or its conjugate (side +1).
  terms.exp_w = terms.side > 0.0 ? std::conj(exp_w_hat) : exp_w_hat;
  return terms;
}

inline PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2, const NodeWaveTerms& t1,
                                               const NodeWaveTerms& t2, double wave_number) {
  const Point2 chord = q2 - q1;
  const double length = norm(chord);
  const complex direction(chord.y / length, chord.z / length);  // e^{i alpha}
  const complex field_normal(normal.y, normal.z);                // N = n_y + i n_z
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
    const complex integral = linear_exponent_integral(length, t1.exp_w, t2.exp_w, length * slope(t1.side));
    result.radiating = integral;
    result.radiating_normal_derivative = radiating_normal_factor(t1.side) * integral;
  } else {
    // The panel passes below/above the field point: w_hat crosses the negative real axis at
    // eta = y. F and e^w E1 jump there (numerics brief 1.2); so does the sign s in e^w.
    const double fraction = (field.y - q1.y) / (q2.y - q1.y);
    const double crossing_depth = wave_number * (field.z + q1.z + fraction * chord.z);  // = -u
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
  const complex integration_factor = complex(0.0, -1.0) * direction / wave_number;
  result.real_e1 =
      (integration_factor * (t2.antiderivative - t1.antiderivative + jump_antiderivative)).real();
  result.real_e1_normal_derivative =
      (-field_normal * direction * (t2.scaled_e1 - t1.scaled_e1 + jump_scaled_e1)).real();
  return result;
}

}  // namespace seastrip::bem2d::detail
