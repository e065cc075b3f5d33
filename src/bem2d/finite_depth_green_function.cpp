#include "seastrip/bem2d/finite_depth_green_function.hpp"

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;

// Gauss-Legendre rule of each piece of the s integral. The integrand is analytic in a strip
// about the real axis of half-width k1 > pi / (2h) (k1 the first evanescent root) and its cosine
// turns by s |y - eta|, so pieces 2 pi / max(h, |y - eta|) long with 10 points each reach 1e-11
// of John's series (finite_depth_green_function_test.cpp); half as long gave 1e-13 for 1.6 times
// the nodes.
constexpr int rule_points = 10;

struct Rule {
  std::array<double, rule_points> x{}, w{};  // on [-1, 1]
};
const Rule& interval_rule() {
  static const Rule rule = [] {
    using gauss = boost::math::quadrature::gauss<double, rule_points>;
    Rule r;
    const auto& abscissa = gauss::abscissa();
    const auto& weights = gauss::weights();
    for (std::size_t i = 0; i < abscissa.size(); ++i) {
      r.x[i] = -abscissa[i];
      r.w[i] = weights[i];
      r.x[rule_points - 1 - i] = abscissa[i];
      r.w[rule_points - 1 - i] = weights[i];
    }
    return r;
  }();
  return rule;
}

// The decay exponent that makes the integrand negligible: e^{-36} ~ 2e-16 of its size at s = 0.
constexpr double decay_exponent = 36.0;

}  // namespace

FiniteDepthGreenFunction::FiniteDepthGreenFunction(double wave_number, double depth, double horizontal_span,
                                                   double vertical_span) {
  rebuild(wave_number, depth, horizontal_span, vertical_span);
}

void FiniteDepthGreenFunction::rebuild(double wave_number, double depth, double horizontal_span, double vertical_span) {
  wave_number_ = wave_number;
  depth_ = depth;
  poles_.clear();
  nodes_.clear();
  infinite_frequency_ = !std::isfinite(wave_number);
  propagating_ = infinite_frequency_ ? wave_number : waves::propagating_wave_number(wave_number, depth);
  if (!infinite_frequency_) {
    // s = K: the deep-water wave, alpha's residue E P^2 / (D dM/ds) = -2K exactly (D = -2K E).
    poles_.push_back({wave_number, -2.0 * wave_number, 0.0, 0.0, 0.0});
    // s = k0: D = 0, where M = P E, so alpha's residue is P / D', beta's P E / D' and gamma's
    // P E^2 / D' (the E powers go into the geometric exponents).
    const double k0 = propagating_;
    const double e0 = std::exp(-2.0 * k0 * depth);
    const double p0 = k0 + wave_number;
    const double d_slope = 1.0 - e0 + 2.0 * depth * p0 * e0;  // dD/ds at k0
    const double scale = p0 / d_slope;
    poles_.push_back({k0, scale, scale, scale, 0.0});
  }
  build_nodes(horizontal_span, vertical_span);
}

void FiniteDepthGreenFunction::build_nodes(double horizontal_span, double vertical_span) {
  const double h = depth_;
  const double decay_length = std::max(2.0 * h - vertical_span, h);
  const double s_max = decay_exponent / decay_length;
  const double step = 2.0 * pi / std::max(h, horizontal_span);
  // A break at each pole keeps every node at least ~1 % of a piece away from it (a close pair,
  // K and k0 in deep water, gets one break between them: nodes between two poles a rounding
  // error apart would measure s - p with no correct digit).
  auto& breaks = breaks_;
  breaks.assign({0.0, s_max});
  for (const auto& pole : poles_) {
    if (pole.s < s_max) breaks.push_back(pole.s);
  }
  if (poles_.size() == 2 && poles_[1].s - poles_[0].s < 1e-3 * step && poles_[1].s < s_max) {
    breaks.pop_back();
    breaks.back() = 0.5 * (poles_[0].s + poles_[1].s);
  }
  // At low frequency the integrand also has a pole at s = -k0 (D is odd up to a factor), a
  // distance 2 k0 << step from the real pole: pieces grow geometrically away from the poles.
  for (const auto& pole : poles_) {
    for (double grown = 2.0 * pole.s; grown < std::min(step, s_max); grown *= 2.0) breaks.push_back(grown);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const Rule& rule = interval_rule();
  const double big_k = wave_number_;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double length = breaks[b + 1] - breaks[b];
    if (!(length > 0.0)) continue;
    const int pieces = static_cast<int>(std::ceil(length / step - 1e-9));
    const double piece = length / pieces;
    for (int k = 0; k < pieces; ++k) {
      const double centre = breaks[b] + (k + 0.5) * piece;
      for (int q = 0; q < rule_points; ++q) {
        Node node;
        node.s = centre + 0.5 * piece * rule.x[q];
        node.weight = 0.5 * piece * rule.w[q];
        const double s = node.s;
        node.e = std::exp(-2.0 * s * h);
        if (infinite_frequency_) {
          node.alpha = node.e / (1.0 + node.e);
          node.beta = -node.alpha;
          node.gamma = -node.e * node.alpha;
        } else {
          const double plus = s + big_k;
          const double minus = s - big_k;
          const double d = minus - plus * node.e;
          node.alpha = node.e * plus * plus / (minus * d);
          node.beta = node.e * plus / d;
          node.gamma = node.e * node.beta;
        }
        // Res / (s - p) is subtracted over [0, s_max] and summed by the same rule, so that the
        // rule integrates a smooth function; its exact principal value is added back below.
        for (auto& pole : poles_) {
          if (pole.s < s_max) pole.window_sum += node.weight / (s - pole.s);
        }
        nodes_.push_back(node);
      }
    }
  }
  // What the rule's sum of 1 / (s - p) must be replaced by: PV int_0^{s_max} ds / (s - p).
  for (auto& pole : poles_) {
    if (pole.s < s_max) pole.window_sum -= std::log((s_max - pole.s) / pole.s);
  }
}

FiniteDepthGreenFunction::Table FiniteDepthGreenFunction::tabulate(std::span<const Point2> points) const {
  Table table;
  table.points_.assign(points.begin(), points.end());
  table.node_count_ = nodes_.size();
  const std::size_t size = points.size() * nodes_.size();
  table.grow_.resize(size);
  table.decay_.resize(size);
  table.cosine_.resize(size);
  table.sine_.resize(size);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t q = 0; q < nodes_.size(); ++q) {
      const double s = nodes_[q].s;
      const std::size_t k = i * nodes_.size() + q;
      table.grow_[k] = std::exp(s * points[i].z);
      table.decay_[k] = std::exp(-s * points[i].z);
      table.cosine_[k] = std::cos(s * points[i].y);
      table.sine_[k] = std::sin(s * points[i].y);
    }
  }
  return table;
}

GreenValue FiniteDepthGreenFunction::smooth_part(const Table& table, std::size_t field, std::size_t source) const {
  const std::size_t n = nodes_.size();
  const double* grow_p = &table.grow_[field * n];
  const double* decay_p = &table.decay_[field * n];
  const double* cos_p = &table.cosine_[field * n];
  const double* sin_p = &table.sine_[field * n];
  const double* grow_q = &table.grow_[source * n];
  const double* decay_q = &table.decay_[source * n];
  const double* cos_q = &table.cosine_[source * n];
  const double* sin_q = &table.sine_[source * n];
  double value = 0.0, d_dy = 0.0, d_dz = 0.0;
  for (std::size_t q = 0; q < n; ++q) {
    const Node& node = nodes_[q];
    const double sum_exp = grow_p[q] * grow_q[q];                 // e^{s(z+zeta)}
    const double sum_decay = decay_p[q] * decay_q[q];             // e^{-s(z+zeta)}
    const double up = grow_p[q] * decay_q[q];                     // e^{s(z-zeta)}
    const double down = decay_p[q] * grow_q[q];                   // e^{-s(z-zeta)}
    const double cos_dy = cos_p[q] * cos_q[q] + sin_p[q] * sin_q[q];  // cos s(y-eta)
    const double sin_dy = sin_p[q] * cos_q[q] - cos_p[q] * sin_q[q];  // sin s(y-eta)
    // rho = rho_c - E, with the -E (the bottom image's 2h in ln(r3 / 2h)) not multiplied by the
    // cosine: it does not depend on y - eta.
    const double rho_c = -(node.alpha * sum_exp + node.beta * (up + down) + node.gamma * sum_decay);
    const double rho_z_over_s = -(node.alpha * sum_exp + node.beta * (up - down) - node.gamma * sum_decay);
    value += node.weight * (rho_c * cos_dy - node.e) / node.s;
    d_dy -= node.weight * rho_c * sin_dy;
    d_dz += node.weight * rho_z_over_s * cos_dy;
  }
  GreenValue result;
  add_poles(table.point(field), table.point(source), result, value, d_dy, d_dz);
  result.value += value;
  result.d_dy += d_dy;
  result.d_dz += d_dz;
  return result;
}

void FiniteDepthGreenFunction::add_poles(Point2 field, Point2 source, GreenValue& result, double& real_value,
                                         double& real_dy, double& real_dz) const {
  const double dy = field.y - source.y;
  const double sum = field.z + source.z;
  const double difference = field.z - source.z;
  for (const Pole& pole : poles_) {
    const double s = pole.s;
    const double h = depth_;
    const double up = std::exp(s * difference - 2.0 * s * h);
    const double down = std::exp(-s * difference - 2.0 * s * h);
    const double bottom = pole.c == 0.0 ? 0.0 : pole.c * std::exp(-s * sum - 4.0 * s * h);
    const double surface = pole.a * std::exp(s * sum);
    const double x = surface + pole.b * (up + down) + bottom;
    const double x_z = surface + pole.b * (up - down) - bottom;
    // Residues of rho cos(s dy)/s, -rho sin(s dy) and (rho_z / s) cos(s dy), with Res rho = -x.
    const double residue_value = -x * std::cos(s * dy) / s;
    const double residue_dy = x * std::sin(s * dy);
    const double residue_dz = -x_z * std::cos(s * dy);
    real_value -= residue_value * pole.window_sum;
    real_dy -= residue_dy * pole.window_sum;
    real_dz -= residue_dz * pole.window_sum;
    result.value += complex(0.0, pi * residue_value);
    result.d_dy += complex(0.0, pi * residue_dy);
    result.d_dz += complex(0.0, pi * residue_dz);
  }
}

GreenValue FiniteDepthGreenFunction::smooth_part(Point2 field, Point2 source) const {
  const std::array<Point2, 2> pair{field, source};
  return smooth_part(tabulate(pair), 0, 1);
}

GreenValue FiniteDepthGreenFunction::value(Point2 field, Point2 source) const {
  GreenValue deep;
  const double dy = field.y - source.y;
  if (infinite_frequency_) {
    const double r1 = dy * dy + (field.z - source.z) * (field.z - source.z);
    const double r2 = dy * dy + (field.z + source.z) * (field.z + source.z);
    deep.value = 0.5 * std::log(r1 / r2);
    deep.d_dy = dy / r1 - dy / r2;
    deep.d_dz = (field.z - source.z) / r1 - (field.z + source.z) / r2;
  } else {
    deep = free_surface_green_function(field, source, wave_number_);
  }
  const double image_dz = field.z + 2.0 * depth_ + source.z;  // z - (-2h - zeta)
  const double r3_squared = dy * dy + image_dz * image_dz;
  const GreenValue smooth = smooth_part(field, source);
  GreenValue total;
  total.value = deep.value + 0.5 * std::log(r3_squared / (4.0 * depth_ * depth_)) + smooth.value;
  total.d_dy = deep.d_dy + dy / r3_squared + smooth.d_dy;
  total.d_dz = deep.d_dz + image_dz / r3_squared + smooth.d_dz;
  return total;
}

std::vector<FiniteDepthGreenFunction::Term> FiniteDepthGreenFunction::terms() const {
  std::vector<Term> list;
  terms(list);
  return list;
}

void FiniteDepthGreenFunction::terms(std::vector<Term>& list) const {
  list.clear();
  list.reserve(nodes_.size() + poles_.size());
  for (const auto& node : nodes_) list.push_back({node.s, node.weight, node.alpha, node.beta, node.gamma});
  for (const auto& pole : poles_) {
    // Res rho_c = -(a e^{p(z+zeta)} + b E [..] + c E^2 e^{-p(z+zeta)}); the E powers underflow to
    // 0 for deep poles, which then need no e^{-pz} feature (see finite_depth_influence).
    const double e = std::exp(-2.0 * pole.s * depth_);
    list.push_back({pole.s, complex(-pole.window_sum, pi), pole.a, pole.b * e, pole.c * e * e});
  }
}

double FiniteDepthGreenFunction::constant_term() const {
  double sum = 0.0;
  for (const auto& node : nodes_) sum -= node.weight * node.e / node.s;
  return sum;
}

namespace {

constexpr std::array<double, 3> panel_fractions{0.5 - 0.5 * 0.7745966692414834, 0.5, 0.5 + 0.5 * 0.7745966692414834};
constexpr std::array<double, 3> panel_weights{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

struct Span {
  double horizontal = 0.0, vertical = 0.0;
};
Span span_of(std::span<const Point2> fields, std::span<const SourcePanel> sources) {
  double y_min = fields.front().y, y_max = y_min, z_min = fields.front().z, z_max = z_min;
  const auto extend = [&](Point2 p) {
    y_min = std::min(y_min, p.y);
    y_max = std::max(y_max, p.y);
    z_min = std::min(z_min, p.z);
    z_max = std::max(z_max, p.z);
  };
  for (const auto& p : fields) extend(p);
  for (const auto& q : sources) {
    extend(q.start);
    extend(q.end);
  }
  return {y_max - y_min, z_max - z_min};
}

// e^{s z}, and e^{-s z} where a term needs it (beta or gamma non-zero: no overflow otherwise).
struct Exponentials {
  double grow = 0.0, decay = 0.0;
};
Exponentials exponentials(const FiniteDepthGreenFunction::Term& term, double z) {
  const bool needs_decay = term.beta != 0.0 || term.gamma != 0.0;
  return {std::exp(term.s * z), needs_decay ? std::exp(-term.s * z) : 0.0};
}

// Source features per panel and term: Gauss sums of (e^{s zeta} cos s eta, e^{s zeta} sin s eta,
// e^{-s zeta} cos s eta, e^{-s zeta} sin s eta) times the panel length.
void source_features(const std::vector<FiniteDepthGreenFunction::Term>& terms, std::span<const SourcePanel> sources,
                     Eigen::Map<Eigen::MatrixXd> features) {
  features.setZero();
  for (std::size_t j = 0; j < sources.size(); ++j) {
    const SourcePanel& panel = sources[j];
    const double length = norm(panel.end - panel.start);
    for (std::size_t g = 0; g < panel_fractions.size(); ++g) {
      const double f = panel_fractions[g];
      const Point2 q{panel.start.y + f * (panel.end.y - panel.start.y), panel.start.z + f * (panel.end.z - panel.start.z)};
      const double weight = panel_weights[g] * length;
      for (std::size_t t = 0; t < terms.size(); ++t) {
        const auto e = exponentials(terms[t], q.z);
        const double c = std::cos(terms[t].s * q.y), sn = std::sin(terms[t].s * q.y);
        const auto row = static_cast<Eigen::Index>(j);
        const auto col = 4 * static_cast<Eigen::Index>(t);
        features(row, col) += weight * e.grow * c;
        features(row, col + 1) += weight * e.grow * sn;
        features(row, col + 2) += weight * e.decay * c;
        features(row, col + 3) += weight * e.decay * sn;
      }
    }
  }
}

// Field features of the potential and of the normal derivative for the source features above
// (finite_depth_green_function.hpp: rho_c cos s(y-eta), -rho_c sin s(y-eta), rho_z/s cos s(y-eta)
// written as sums of products). Real and imaginary parts apart: only the poles' weights (the
// last terms) are complex, so `imaginary` holds their columns only.
struct FieldFeatures {
  Eigen::Map<Eigen::MatrixXd> real, imaginary;
};
void field_features(const std::vector<FiniteDepthGreenFunction::Term>& terms, std::size_t pole_count,
                    std::span<const Point2> fields, std::span<const Point2> normals, FieldFeatures& potential,
                    FieldFeatures& derivative) {
  const std::size_t first_pole = terms.size() - pole_count;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Point2 p = fields[i], n = normals[i];
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const auto& term = terms[t];
      const auto e = exponentials(term, p.z);
      const double c = std::cos(term.s * p.y), sn = std::sin(term.s * p.y);
      const double to_grow = term.alpha * e.grow + term.beta * e.decay;    // multiplies e^{s zeta}
      const double to_decay = term.beta * e.grow + term.gamma * e.decay;   // multiplies e^{-s zeta}
      const double to_grow_z = term.alpha * e.grow - term.beta * e.decay;
      const double to_decay_z = term.beta * e.grow - term.gamma * e.decay;
      const std::array<double, 4> value{-to_grow * c, -to_grow * sn, -to_decay * c, -to_decay * sn};
      const std::array<double, 4> slope{n.y * to_grow * sn - n.z * to_grow_z * c, -n.y * to_grow * c - n.z * to_grow_z * sn,
                                        n.y * to_decay * sn - n.z * to_decay_z * c, -n.y * to_decay * c - n.z * to_decay_z * sn};
      const auto row = static_cast<Eigen::Index>(i);
      for (Eigen::Index k = 0; k < 4; ++k) {
        const auto col = 4 * static_cast<Eigen::Index>(t) + k;
        potential.real(row, col) = term.weight.real() / term.s * value[k];
        derivative.real(row, col) = term.weight.real() * slope[k];
        if (t >= first_pole) {
          const auto pole_col = 4 * static_cast<Eigen::Index>(t - first_pole) + k;
          potential.imaginary(row, pole_col) = term.weight.imag() / term.s * value[k];
          derivative.imaginary(row, pole_col) = term.weight.imag() * slope[k];
        }
      }
    }
  }
}

// out = a b^T by Eigen's blocked product in slices of the shared dimension small enough for its
// packing buffers to fit its stack allocation (EIGEN_STACK_ALLOCATION_LIMIT): one product over
// the few hundred quadrature terms took them from the heap at every frequency.
void multiply_by_transpose(Eigen::Ref<const Eigen::MatrixXd> a, Eigen::Ref<const Eigen::MatrixXd> b, Eigen::Map<Eigen::MatrixXd> out) {
  constexpr auto stack_doubles = static_cast<Eigen::Index>(EIGEN_STACK_ALLOCATION_LIMIT / sizeof(double));
  const Eigen::Index slice = std::max<Eigen::Index>(1, stack_doubles / std::max<Eigen::Index>({a.rows(), b.rows(), 1}) / 2);
  out.setZero();
  for (Eigen::Index k = 0; k < a.cols(); k += slice) {
    const Eigen::Index width = std::min(slice, a.cols() - k);
    out.noalias() += a.middleCols(k, width) * b.middleCols(k, width).transpose();
  }
}

}  // namespace

FiniteDepthInfluence finite_depth_influence(double wave_number, double depth, std::span<const Point2> fields,
                                            std::span<const Point2> normals, std::span<const SourcePanel> sources) {
  FiniteDepthScratch scratch;
  finite_depth_influence(wave_number, depth, fields, normals, sources, scratch);
  return {scratch.potential(), scratch.normal_derivative()};
}

void finite_depth_influence(double wave_number, double depth, std::span<const Point2> fields, std::span<const Point2> normals,
                            std::span<const SourcePanel> sources, FiniteDepthScratch& scratch) {
  const Span span = span_of(fields, sources);
  auto& green = scratch.green_;
  green.rebuild(wave_number, depth, span.horizontal, span.vertical);
  auto& terms = scratch.terms_;
  green.terms(terms);
  const std::size_t pole_count = terms.size() - green.quadrature_nodes();
  const auto rows = static_cast<Eigen::Index>(fields.size()), columns = static_cast<Eigen::Index>(sources.size());
  const auto feature_columns = 4 * static_cast<Eigen::Index>(terms.size());
  const auto pole_columns = 4 * static_cast<Eigen::Index>(pole_count);
  using Scratch = FiniteDepthScratch;
  FieldFeatures field_potential{Scratch::view(scratch.field_potential_real_, rows, feature_columns),
                                Scratch::view(scratch.field_potential_imaginary_, rows, pole_columns)};
  FieldFeatures field_derivative{Scratch::view(scratch.field_derivative_real_, rows, feature_columns),
                                 Scratch::view(scratch.field_derivative_imaginary_, rows, pole_columns)};
  field_features(terms, pole_count, fields, normals, field_potential, field_derivative);
  const auto source = Scratch::view(scratch.source_features_, columns, feature_columns);
  source_features(terms, sources, source);
  scratch.rows_ = rows;
  scratch.columns_ = columns;
  auto product_real = Scratch::view(scratch.product_real_, rows, columns);
  auto product_imaginary = Scratch::view(scratch.product_imaginary_, rows, columns);
  const auto product = [&](const FieldFeatures& field, Eigen::Map<Eigen::MatrixXcd> result) {
    multiply_by_transpose(field.real, source, product_real);
    multiply_by_transpose(field.imaginary, source.rightCols(pole_columns), product_imaginary);
    result.real() = product_real;
    result.imag() = product_imaginary;
  };
  auto potential = Scratch::view(scratch.potential_, rows, columns);
  auto derivative = Scratch::view(scratch.derivative_, rows, columns);
  product(field_potential, potential);
  product(field_derivative, derivative);
  // The source-independent constant of R, and the bottom image ln(r3 / 2h) analytically.
  const double constant = green.constant_term();
  for (std::size_t j = 0; j < sources.size(); ++j) {
    const Point2 image1{sources[j].start.y, -2.0 * depth - sources[j].start.z};
    const Point2 image2{sources[j].end.y, -2.0 * depth - sources[j].end.z};
    const double length = norm(sources[j].end - sources[j].start);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i), col = static_cast<Eigen::Index>(j);
      potential(row, col) += length * (constant - std::log(2.0 * depth)) + log_distance_panel_integral(fields[i], image1, image2);
      derivative(row, col) += log_distance_panel_normal_derivative(fields[i], normals[i], image1, image2);
    }
  }
}

}  // namespace seastrip::bem2d
