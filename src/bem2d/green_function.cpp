#include "seastrip/bem2d/green_function.hpp"

#include <cmath>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/core/constants.hpp"
#include "wave_kernel.hpp"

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
  return detail::node_wave_terms(field, node, wave_number, exp_w_hat, log_w_hat, need_derivative);
}

PanelWaveIntegrals wave_panel_integrals(Point2 field, Point2 normal, Point2 q1, Point2 q2,
                                        const NodeWaveTerms& t1, const NodeWaveTerms& t2,
                                        double wave_number) {
  return detail::wave_panel_integrals(field, normal, q1, q2, t1, t2, wave_number);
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
