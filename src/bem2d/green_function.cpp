#include "seastrip/bem2d/green_function.hpp"

#include <cmath>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/core/constants.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;
constexpr complex two_pi_i{0.0, 2.0 * pi};


}  // namespace

GreenValue free_surface_green_function(Point2 field, Point2 source, double wave_number) {
  const double dy = field.y - source.y;
  const double horizontal = std::abs(dy);
  const double depth_sum = field.z + source.z;  // z + zeta <= 0
  const double r1_squared = dy * dy + (field.z - source.z) * (field.z - source.z);
  const double r2_squared = dy * dy + depth_sum * depth_sum;
  const complex w = wave_number * complex(depth_sum, horizontal);
  const complex e2 = scaled_exponential_integral(w);
  const complex e3 = e2 - 1.0 / w;
  const complex exp_w = std::exp(w);
  const double sign_dy = dy >= 0.0 ? 1.0 : -1.0;
  GreenValue result;
  result.value = 0.5 * std::log(r1_squared / r2_squared) - 2.0 * e2.real() - two_pi_i * exp_w;
  // numerics brief 1.1, derivatives (d/dw[e^w E1(w)] = e^w E1(w) - 1/w)
  result.d_dy = sign_dy * (horizontal / r1_squared - horizontal / r2_squared +
                           2.0 * wave_number * e3.imag() + 2.0 * pi * wave_number * exp_w);
  result.d_dz = (field.z - source.z) / r1_squared - depth_sum / r2_squared -
                2.0 * wave_number * e3.real() - complex(0.0, 2.0 * pi * wave_number) * exp_w;
  return result;
}

NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, bool need_derivative) {
  const double dy = field.y - node.y;
  return node_wave_terms(field, node, wave_number, std::polar(std::exp(wave_number * (field.z + node.z)), dy == 0.0 ? -0.0 : -wave_number * dy),
                         need_derivative);
}

NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, complex exp_w_hat, bool need_derivative) {
  const complex log_geometry = node_log_geometry(field, node);
  // Log(w_hat) = ln K + Log(w_hat / K): K > 0 leaves the argument, and so the branch, alone.
  return node_wave_terms(field, node, wave_number, exp_w_hat, {std::log(wave_number) + log_geometry.real(), log_geometry.imag()},
                         need_derivative);
}

complex node_log_geometry(Point2 field, Point2 node) {
  const double dy = field.y - node.y;
  const double real_part = field.z + node.z;
  const double imag_part = dy == 0.0 ? -0.0 : -dy;
  return {0.5 * std::log(real_part * real_part + imag_part * imag_part), std::atan2(imag_part, real_part)};
}

NodeWaveTerms node_wave_terms(Point2 field, Point2 node, double wave_number, complex exp_w_hat, complex log_w_hat,
                              bool need_derivative) {
  const double dy = field.y - node.y;
  NodeWaveTerms terms;
  terms.side = dy >= 0.0 ? 1.0 : -1.0;
  const double real_part = wave_number * (field.z + node.z);
  // Im(w_hat) = -K dy, with dy == 0 giving -0.0 (the side eta < y).
  const double imag_part = dy == 0.0 ? -0.0 : -wave_number * dy;
  const complex w_hat(real_part, imag_part);
  const auto e1 = scaled_exponential_integral_and_antiderivative(w_hat, exp_w_hat, log_w_hat, need_derivative);
  terms.antiderivative = e1.antiderivative;
  if (need_derivative && w_hat != 0.0) terms.scaled_e1 = e1.scaled_e1;
  // w = K(z+zeta) + i K|dy| is w_hat itself (side -1) or its conjugate (side +1).
  terms.exp_w = terms.side > 0.0 ? std::conj(exp_w_hat) : exp_w_hat;
  return terms;
}

complex PanelWaveIntegrals::potential() const { return -2.0 * real_e1 - two_pi_i * radiating; }

complex PanelWaveIntegrals::normal_derivative() const {
  return -2.0 * real_e1_normal_derivative - two_pi_i * radiating_normal_derivative;
}

PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2,
                                        const NodeWaveTerms& t1, const NodeWaveTerms& t2,
                                        double wave_number) {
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

double log_distance_panel_integral(Point2 field, Point2 q1, Point2 q2) {
  const Point2 chord = q2 - q1;
  const double length = norm(chord);
  const Point2 tangent = (1.0 / length) * chord;
  const Point2 panel_normal{-tangent.z, tangent.y};
  const Point2 relative = field - q1;
  const double along = dot(relative, tangent);
  const double across = dot(relative, panel_normal);
  const double r1 = norm(relative);
  const double r2 = norm(field - q2);
  const auto x_log = [](double x, double r) { return r > 0.0 ? x * std::log(r) : 0.0; };
  double value = x_log(along, r1) + x_log(length - along, r2) - length;
  if (across != 0.0) {
    value += across * (std::atan(along / across) + std::atan((length - along) / across));
  }
  return value;
}

// d/dn of the integral of ln|p - q| ds: Re[N e^{-i alpha} Log((p - q1)/(p - q2))]
double log_distance_panel_normal_derivative(Point2 field, Point2 normal, Point2 q1, Point2 q2) {
  const Point2 chord = q2 - q1;
  const double length = norm(chord);
  const complex conj_direction(chord.y / length, -chord.z / length);
  const complex factor = complex(normal.y, normal.z) * conj_direction;
  const Point2 d1 = field - q1;
  const Point2 d2 = field - q2;
  const double log_ratio = 0.5 * std::log(dot(d1, d1) / dot(d2, d2));
  const double subtended = std::atan2(cross(d2, d1), dot(d2, d1));
  return factor.real() * log_ratio - factor.imag() * subtended;
}

PanelRankineIntegrals rankine_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2,
                                              bool field_on_panel) {
  const Point2 image1{q1.y, -q1.z};
  const Point2 image2{q2.y, -q2.z};
  PanelRankineIntegrals result;
  result.potential = log_distance_panel_integral(field, q1, q2) -
                     log_distance_panel_integral(field, image1, image2);
  const double direct =
      field_on_panel ? 0.0 : log_distance_panel_normal_derivative(field, normal, q1, q2);
  const bool on_image = field.z == 0.0 && q1.z == 0.0 && q2.z == 0.0;
  const double image =
      on_image ? 0.0 : log_distance_panel_normal_derivative(field, normal, image1, image2);
  result.normal_derivative = direct - image;
  return result;
}

PanelIntegrals panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2,
                               double wave_number, bool field_on_panel) {
  const auto rankine = rankine_panel_integrals(field, normal, q1, q2, field_on_panel);
  const auto t1 = node_wave_terms(field, q1, wave_number);
  const auto t2 = node_wave_terms(field, q2, wave_number);
  const auto wave = wave_panel_integrals(field, normal, q1, q2, t1, t2, wave_number);
  return {rankine.potential + wave.potential(), rankine.normal_derivative + wave.normal_derivative()};
}

}  // namespace seastrip::bem2d
