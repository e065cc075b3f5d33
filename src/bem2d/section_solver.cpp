#include "seastrip/bem2d/section_solver.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cassert>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include "seastrip/bem2d/exponential_integral.hpp"
#include "seastrip/bem2d/finite_depth_green_function.hpp"
#include "seastrip/bem2d/green_function.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/limits.hpp"
#include "seastrip/waves/deep_water.hpp"
#include "hull_pressure.hpp"
#include "influence_lu.hpp"
#include "../core/vector_lanes.hpp"
#include "wave_kernel.hpp"

namespace seastrip::bem2d {
namespace {

using complex = std::complex<double>;
using geometry::Panel;
constexpr complex imaginary_unit{0.0, 1.0};

Point2 mirror(Point2 p) { return {-p.y, p.z}; }

// Generalised normals (n_y, n_z, y n_z - z n_y) at the panel midpoint, roll about the origin.
Eigen::Vector3d generalised_normal(const Panel& panel) {
  const Point2 m = panel.midpoint;
  const Point2 n = panel.normal;
  return {n.y, n.z, m.y * n.z - m.z * n.y};
}

// Integral over the panel of e^{K zeta - i side K eta} ds (far-field Kochin integrand).
complex far_field_panel_integral(const Panel& panel, double wave_number, double side) {
  const Point2 chord = panel.end - panel.start;
  const complex start = wave_number * complex(panel.start.z, -side * panel.start.y);
  const complex slope = wave_number * complex(chord.z, -side * chord.y) / panel.length;
  return panel.length * std::exp(start) * complex_exprel(panel.length * slope);
}

// Finite depth: the far-field integrand of a source at depth zeta, Z0(0) Z0(zeta) / (2 k0 N0)
// e^{-i side k0 eta} (G_h's wave term, finite_depth_green_function.hpp, written as deep water's
// -2 pi i e^{k0 z} e^{i k0 |y|} times it), = [e^{k0 zeta} + E e^{-k0 zeta}] / norm with
// E = e^{-2 k0 h}, norm = 1 - E + 4 k0 h E / (1 + E); -> e^{k0 zeta} in deep water.
complex far_field_panel_integral(const Panel& panel, double wave_number, double side, double depth) {
  if (!(depth < waves::deep_water)) return far_field_panel_integral(panel, wave_number, side);
  const double e = std::exp(-2.0 * wave_number * depth);
  const double norm = 1.0 - e + 4.0 * wave_number * depth * e / (1.0 + e);
  return (far_field_panel_integral(panel, wave_number, side) + e * far_field_panel_integral(panel, -wave_number, -side)) / norm;
}

// 3-point Gauss-Legendre on [0, 1]: nodes 1/2 -+ gauss_offset / 2 and 1/2.
constexpr double gauss_offset = 0.7745966692414834;  // sqrt(3/5)
constexpr double gauss_weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// Modes solved in each block: all three without symmetry, heave in the symmetric block, sway
// and roll in the antisymmetric one.
std::span<const int> modes_of_block(int parity) {
  static constexpr int symmetric[] = {heave};
  static constexpr int antisymmetric[] = {sway, roll};
  static constexpr int all[] = {sway, heave, roll};
  if (parity == 1) return symmetric;
  if (parity == -1) return antisymmetric;
  return all;
}

// Integral over the full contour of phi_j n_k ds for the three modes (k row, j column), from the
// modes' potentials on the contour's panels (a column per mode).
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> contour_integrals(const std::vector<Panel>& panels,
                                                                 const Eigen::MatrixBase<Derived>& potential) {
  Eigen::Matrix<typename Derived::Scalar, 3, 3> integral = Eigen::Matrix<typename Derived::Scalar, 3, 3>::Zero();
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto normal = generalised_normal(panels[k]);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        integral(row, col) += potential(static_cast<Eigen::Index>(k), col) * normal(row) * panels[k].length;
      }
    }
  }
  return integral;
}

// Sway-heave and heave-roll couplings vanish by symmetry about the origin; remove round-off.
template <typename Matrix>
void zero_symmetry_couplings(Matrix& matrix) {
  for (const auto& [i, j] : {std::pair{sway, heave}, std::pair{heave, roll}}) {
    matrix(i, j) = 0.0;
    matrix(j, i) = 0.0;
  }
}


// d(phi)/ds at the panel midpoints along the contour (arc length between midpoints), by the
// three-point formula of unequal steps within each smooth run of panels (one-sided at its ends):
// second order in the panel size. A corner (normals turning by more than 30 degrees) ends a run,
// so that no stencil differences across it, where the velocity is singular.
void tangential_derivative(const std::vector<Panel>& contour, Eigen::Ref<const Eigen::VectorXcd> phi, Eigen::Ref<Eigen::VectorXcd> d) {
  const auto n = static_cast<Eigen::Index>(contour.size());
  const auto corner_after = [&](Eigen::Index k) {
    return !detail::smooth_between(contour[static_cast<std::size_t>(k)], contour[static_cast<std::size_t>(k + 1)]);
  };
  const auto gap = [&](Eigen::Index k) { return 0.5 * (contour[k].length + contour[k + 1].length); };  // midpoint k to k+1
  Eigen::Index run_start = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k > 0 && corner_after(k - 1)) run_start = k;
    Eigen::Index run_end = k;
    while (run_end + 1 < n && !corner_after(run_end)) ++run_end;
    if (run_end - run_start < 2) {  // fewer than three panels between corners: the whole contour's stencil
      run_start = 0;
      run_end = n - 1;
    }
    const Eigen::Index c = std::clamp<Eigen::Index>(k, run_start + 1, run_end - 1);  // the centre of the three points used
    const double h1 = gap(c - 1), h2 = gap(c);
    const complex a = phi(c - 1), b = phi(c), e = phi(c + 1);
    // Quadratic through (-h1, a), (0, b), (h2, e): its slope at x = 0, -h1 or h2.
    const complex slope = (h1 * h1 * (e - b) + h2 * h2 * (b - a)) / (h1 * h2 * (h1 + h2));
    const complex curvature = 2.0 * (h1 * (e - b) - h2 * (b - a)) / (h1 * h2 * (h1 + h2));
    const double x = k < c ? -h1 : (k > c ? h2 : 0.0);
    d(k) = slope + curvature * x;
  }
}

// The exponent nu = pi / alpha of the corner between panels k and k + 1 (alpha the fluid's angle
// there, phi ~ r^nu), or 0 when the contour turns by less than 30 degrees or the corner is
// concave (alpha < pi: no singularity).
double corner_exponent(const std::vector<Panel>& contour, std::size_t k) {
  const auto& a = contour[k].normal;
  const auto& b = contour[k + 1].normal;
  const double turn = std::acos(std::clamp(a.y * b.y + a.z * b.z, -1.0, 1.0));
  // Normals into the fluid: at a convex corner they turn the way the contour runs.
  const Point2 t = contour[k].end - contour[k].start;
  const bool convex = (t.y * b.y + t.z * b.z) > 0.0;
  if (turn < pi / 6.0 || !convex) return 0.0;
  return pi / (pi + turn);
}

// int |phi_s|^2 ds over [s0, s1] of a face leaving a convex corner (at s = 0) of exponent nu,
// with phi = c0 + c1 s^nu + c2 s + c3 s^(2 nu) fitted to the midpoints `s` of the face's first
// four panels (the corner expansion: the midpoint rule misses the singular velocity
// nu c1 s^(nu - 1)); every product of the powers integrated exactly.
double corner_face_velocity_integral(const std::array<double, 3>& s, const std::array<complex, 3>& phi, double nu, double s0, double s1) {
  const std::array<double, 2> power{nu, 1.0};
  Eigen::Matrix3cd m;
  Eigen::Vector3cd rhs;
  for (int i = 0; i < 3; ++i) {
    m(i, 0) = 1.0;
    for (int j = 0; j < 2; ++j) m(i, j + 1) = std::pow(s[i], power[j]);
    rhs(i) = phi[i];
  }
  const Eigen::Vector3cd c = m.partialPivLu().solve(rhs);
  double integral = 0.0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double p = power[i] + power[j] - 1.0;  // > 0 for nu > 1/2
      integral += std::real(c(i + 1) * std::conj(c(j + 1))) * power[i] * power[j] * (std::pow(s1, p) - std::pow(s0, p)) / p;
    }
  }
  return integral;
}

// The corner exponents of a contour (corner_exponent) between panels k and k + 1, 0 after the
// last panel: geometry alone, formed once per solver.
std::vector<double> corner_exponents(const std::vector<Panel>& contour) {
  std::vector<double> exponent_after(contour.size(), 0.0);
  for (std::size_t k = 0; k + 1 < contour.size(); ++k) exponent_after[k] = corner_exponent(contour, k);
  return exponent_after;
}

// Mean second-order force on the fixed section per unit length and squared incident amplitude
// (Pinkster 1980, near field, body at rest): p2 = -rho <|grad Phi|^2> / 2 = -rho |grad phi|^2 / 4
// on the mean wetted contour (phi_n = 0 there: |grad phi| = |phi_s|), and the relative elevation
// zeta = (i omega / g) phi at the two waterline points wetting a strip between z = 0 and zeta:
// F = (rho / 4) int |phi_s|^2 n ds - (rho g / 4) sum |zeta|^2 n / |n_y| (n into the fluid; the
// strip's length is dz / |n_y|). Returns (F_y, F_z) [N/m per m^2].
// `exponent_after` is corner_exponents(contour); `slope` is scratch of the contour's size.
Eigen::Vector2d fixed_section_mean_force(const std::vector<Panel>& contour, const std::vector<double>& exponent_after,
                                         Eigen::Ref<const Eigen::VectorXcd> phi, Eigen::Ref<Eigen::VectorXcd> slope, double omega, double rho,
                                         double g) {
  tangential_derivative(contour, phi, slope);
  const std::size_t count = contour.size();
  // Panels 0 and 1 of a face leaving a corner (at panel k's start, step +1 along the contour, or
  // at its end, step -1), by the corner expansion; -1 when k is not one or the face is too short.
  const auto corner_panel = [&](std::size_t k, int step) {
    for (int offset = 0; offset < 2; ++offset) {
      const long first = static_cast<long>(k) - step * offset;  // the face's corner panel
      if (first < 0 || first >= static_cast<long>(count)) continue;
      const long before = step > 0 ? first - 1 : first;  // exponent_after index of the corner
      if (before < 0 || before + 1 >= static_cast<long>(count)) continue;
      const double nu = exponent_after[static_cast<std::size_t>(before)];
      if (nu == 0.0) continue;
      std::array<long, 3> index{};
      std::array<double, 3> mid{};
      double arc = 0.0;
      bool ok = true;
      for (int j = 0; j < 3 && ok; ++j) {
        index[j] = first + step * j;
        if (index[j] < 0 || index[j] >= static_cast<long>(count)) { ok = false; break; }
        const long after = step > 0 ? index[j] : index[j] - 1;  // the next joint along the face
        if (j < 2 && (after < 0 || after >= static_cast<long>(count) - 1 || exponent_after[static_cast<std::size_t>(after)] != 0.0)) ok = false;
        mid[j] = arc + 0.5 * contour[static_cast<std::size_t>(index[j])].length;
        arc += contour[static_cast<std::size_t>(index[j])].length;
      }
      if (!ok) continue;
      std::array<complex, 3> values{};
      for (int j = 0; j < 3; ++j) values[j] = phi(index[j]);
      const double s0 = offset == 0 ? 0.0 : contour[static_cast<std::size_t>(first)].length;
      const double s1 = s0 + contour[k].length;
      return corner_face_velocity_integral(mid, values, nu, s0, s1);
    }
    return -1.0;
  };
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    double integral = corner_panel(k, +1);
    if (integral < 0.0) integral = corner_panel(k, -1);
    if (integral < 0.0) integral = std::norm(slope(static_cast<Eigen::Index>(k))) * contour[k].length;
    force += 0.25 * rho * integral * Eigen::Vector2d(contour[k].normal.y, contour[k].normal.z);
  }
  // phi at the waterline ends, extrapolated from the two panels next to them (quadratic).
  const auto n = static_cast<Eigen::Index>(contour.size());
  const auto at_end = [&](Eigen::Index first, Eigen::Index step, const Panel& end_panel) {
    const double h0 = 0.5 * end_panel.length;
    const complex a = phi(first), b = phi(first + step), c = phi(first + 2 * step);
    const double h1 = 0.5 * (contour[first].length + contour[first + step].length);
    const double h2 = 0.5 * (contour[first + step].length + contour[first + 2 * step].length);
    // Lagrange through (0, a), (h1, b), (h1 + h2, c) at x = -h0.
    const double x = -h0, x1 = h1, x2 = h1 + h2;
    return a * (x - x1) * (x - x2) / (x1 * x2) + b * x * (x - x2) / (x1 * (x1 - x2)) + c * x * (x - x1) / (x2 * (x2 - x1));
  };
  for (const auto& [value, panel] : {std::pair{at_end(0, 1, contour.front()), contour.front()}, std::pair{at_end(n - 1, -1, contour.back()), contour.back()}}) {
    const double zeta2 = omega * omega / (g * g) * std::norm(value);
    const double ny = std::max(std::abs(panel.normal.y), 1e-3);
    force -= 0.25 * rho * g * zeta2 * Eigen::Vector2d(panel.normal.y, panel.normal.z) / ny;
  }
  return force;
}
}  // namespace

void SolverOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(water_density > 0.0) || !std::isfinite(water_density)) {
    issues.add({source, 0, "rho", fmt::format("{}", water_density), "water density must be > 0"});
  }
  if (!(gravity > 0.0) || !std::isfinite(gravity)) {
    issues.add({source, 0, "g", fmt::format("{}", gravity), "gravity must be > 0"});
  }
  const int minimum_panels = richardson_extrapolation ? 8 : 4;  // the N/2 mesh needs 4
  if (panelling.panel_count < 0 || (panelling.panel_count > 0 && panelling.panel_count < minimum_panels)) {
    issues.add({source, 0, "panels", fmt::format("{}", panelling.panel_count),
                fmt::format("panel count must be >= {} (or 0 for the default){}", minimum_panels,
                            richardson_extrapolation ? " with Richardson extrapolation" : "")});
  }
  if (panelling.panel_count > limits::panels) {
    issues.add({source, 0, "panels", fmt::format("{}", panelling.panel_count),
                fmt::format("panel count must be <= {} (dense O(N^3) solver)", limits::panels)});
  }
  if (lid_panel_count < 0 || lid_panel_count > limits::lid_panels) {
    issues.add({source, 0, "lid_panels", fmt::format("{}", lid_panel_count),
                fmt::format("lid panel count must be in [0, {}] (0 = automatic)", limits::lid_panels)});
  }
  if (!(water_depth > 0.0)) {
    issues.add({source, 0, "water_depth", fmt::format("{}", water_depth), "water depth must be > 0 (infinite for deep water)"});
  }
  if (!std::isfinite(reference_point.y) || !std::isfinite(reference_point.z)) {
    issues.add({source, 0, "reference_point", "", "reference point must be finite"});
  }
  issues.throw_if_any();
}

SectionSolver::SectionSolver(const geometry::Section& section, const SolverOptions& options)
    : options_(options), properties_(section.properties()), symmetric_(section.symmetric()) {
  static std::atomic<std::uint64_t> constructed{0};
  identity_ = ++constructed;
  options_.validate();
  if (finite_depth() && !(options_.water_depth > properties_.draft)) {
    throw InputError({{"solver options", 0, "water_depth", fmt::format("{:g}", options_.water_depth),
                       fmt::format("the water depth must exceed the section's draught T = {:g} m (its keel)", properties_.draft)}});
  }
  if (options_.richardson_extrapolation) {
    int count = options_.panelling.panel_count > 0
                    ? options_.panelling.panel_count
                    : (symmetric_ ? geometry::default_half_section_panels : geometry::default_full_contour_panels);
    count += count % 2;
    SolverOptions coarse_options = options_;
    coarse_options.richardson_extrapolation = false;
    coarse_options.panelling.panel_count = count / 2;
    coarse_options.panelling.allocation_multiple = 1;
    if (options_.lid_panel_count > 0) coarse_options.lid_panel_count = std::max(1, (options_.lid_panel_count + 1) / 2);
    coarse_ = std::make_shared<const SectionSolver>(section, coarse_options);
    options_.panelling.panel_count = count;
    options_.panelling.allocation_multiple = 2;
    if (options_.remove_irregular_frequencies) {
      options_.lid_panel_count = 2 * static_cast<int>(coarse_->lid_panels().size());
    }
  }
  build(section);
  if (coarse_) {
    pressure_extrapolation_ = std::make_shared<const detail::HullPressureExtrapolation>(full_hull_, coarse_->full_hull_);
  }
}

void SectionSolver::build(const geometry::Section& section) {
  hull_ = section.panels(options_.panelling);
  double mean_length = 0.0;
  for (const auto& p : hull_) {
    mean_length += p.length;
    max_panel_length_ = std::max(max_panel_length_, p.length);
  }
  mean_length /= static_cast<double>(hull_.size());

  if (options_.remove_irregular_frequencies) {
    const double y_start = properties_.starboard_waterline_y;
    const double y_end = symmetric_ ? 0.0 : properties_.port_waterline_y;
    int count = options_.lid_panel_count;
    // The lid only has to suppress the interior resonances: panels twice the mean hull panel
    // are enough (the exterior solution does not depend on the lid; see docs/theory/bem2d.md).
    if (count == 0) count = std::max(2, static_cast<int>(std::lround((y_end - y_start) / (2.0 * mean_length))));
    for (int k = 0; k < count; ++k) {
      const Point2 a{y_start + (y_end - y_start) * k / count, 0.0};
      const Point2 b{y_start + (y_end - y_start) * (k + 1) / count, 0.0};
      lid_.push_back(geometry::make_panel(a, b));
    }
  }

  // Node table: hull nodes, then lid nodes; each unknown's panel refers to two of them.
  for (const auto& p : hull_) {
    if (nodes_.empty()) nodes_.push_back(p.start);
    nodes_.push_back(p.end);
    const int end = static_cast<int>(nodes_.size()) - 1;
    panel_nodes_.push_back({end - 1, end});
  }
  for (const auto& p : lid_) {
    if (&p == &lid_.front()) nodes_.push_back(p.start);
    nodes_.push_back(p.end);
    const int end = static_cast<int>(nodes_.size()) - 1;
    panel_nodes_.push_back({end - 1, end});
  }

  // Full contour: starboard half then its mirror image in reverse order (contour order).
  const int n_hull = static_cast<int>(hull_.size());
  const int n_lid = static_cast<int>(lid_.size());
  for (int i = 0; i < n_hull; ++i) {
    full_hull_.push_back(hull_[i]);
    full_hull_index_.push_back({i, false});
  }
  for (int i = 0; i < n_lid; ++i) {
    full_lid_.push_back(lid_[i]);
    full_lid_index_.push_back({n_hull + i, false});
  }
  if (symmetric_) {
    for (const auto& p : hull_) mirrored_hull_.push_back(geometry::make_panel(mirror(p.end), mirror(p.start)));
    for (int i = n_hull - 1; i >= 0; --i) {
      full_hull_.push_back(mirrored_hull_[i]);
      full_hull_index_.push_back({i, true});
    }
    for (int i = n_lid - 1; i >= 0; --i) {
      full_lid_.push_back(geometry::make_panel(mirror(lid_[i].end), mirror(lid_[i].start)));
      full_lid_index_.push_back({n_hull + i, true});
    }
  }
  precompute_rankine();
  precompute_node_logs();
  precompute_force_weights();
  precompute_finite_depth_geometry();
  full_hull_corner_exponents_ = corner_exponents(full_hull_);
}

void SectionSolver::precompute_finite_depth_geometry() {
  depth_fields_.clear(), depth_normals_.clear(), depth_sources_.clear(), depth_point_sources_.clear();
  if (!finite_depth()) return;
  for (const auto* list : {&hull_, &lid_}) {
    for (const auto& p : *list) {
      depth_fields_.push_back(p.midpoint);
      depth_normals_.push_back(p.normal);
      depth_sources_.push_back({p.start, p.end});
    }
  }
  if (symmetric_) {
    for (const auto* list : {&hull_, &lid_}) {
      for (const auto& p : *list) depth_sources_.push_back({mirror(p.start), mirror(p.end)});
    }
  }
  for (const auto* list : {&full_hull_, &full_lid_}) {
    for (const auto& p : *list) depth_point_sources_.push_back({p.start, p.end});
  }
}

void SectionSolver::precompute_force_weights() {
  // The Froude-Krylov force's weights at each full-contour hull panel's Gauss points: the
  // point's Gauss weight times the panel's length times (n_y, n_z, y n_z - z n_y) there.
  froude_krylov_weights_.resize(full_hull_.size());
  for (std::size_t k = 0; k < full_hull_.size(); ++k) {
    const Panel& p = full_hull_[k];
    for (std::size_t q = 0; q < 3; ++q) {
      const double s_q = 0.5 * (1.0 + (static_cast<double>(q) - 1.0) * gauss_offset);
      const Point2 point{p.start.y + s_q * (p.end.y - p.start.y), p.start.z + s_q * (p.end.z - p.start.z)};
      const double weight = gauss_weights[q] * p.length;
      froude_krylov_weights_[k][q] = {p.normal.y * weight, p.normal.z * weight, (point.y * p.normal.z - point.z * p.normal.y) * weight};
    }
  }
  for (auto& block : blocks_) {
    const double mode_parity = block.parity == 0 ? 1.0 : block.parity;
    block.force_weights = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(hull_.size()), 3);
    for (std::size_t k = 0; k < full_hull_.size(); ++k) {
      const auto& index = full_hull_index_[k];
      block.force_weights.row(index.half_index) +=
          (index.mirrored ? mode_parity : 1.0) * full_hull_[k].length * generalised_normal(full_hull_[k]).transpose();
    }
  }
}

void SectionSolver::precompute_node_logs() {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const auto nodes = static_cast<Eigen::Index>(nodes_.size());
  node_logs_.resize(n, nodes);
  mirror_node_logs_.resize(symmetric_ ? n : 0, nodes);
  for (int i = 0; i < n; ++i) {
    const Point2 field = i < n_hull ? hull_[i].midpoint : lid_[i - n_hull].midpoint;
    for (Eigen::Index m = 0; m < nodes; ++m) {
      node_logs_(i, m) = node_log_geometry(field, nodes_[m]);
      if (symmetric_) mirror_node_logs_(i, m) = node_log_geometry(field, mirror(nodes_[m]));
    }
  }
}

void SectionSolver::precompute_rankine() {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const auto panel = [&](int j) -> const Panel& { return j < n_hull ? hull_[j] : lid_[j - n_hull]; };
  // Direct panels, and for symmetric sections their images in y = 0, each computed once; the
  // symmetric and antisymmetric blocks are direct +- image.
  Eigen::MatrixXd direct_potential(n, n), direct_derivative(n_hull, n);
  Eigen::MatrixXd image_potential, image_derivative;
  if (symmetric_) {
    image_potential.resize(n, n);
    image_derivative.resize(n_hull, n);
  }
  for (int i = 0; i < n; ++i) {
    const Panel& target = panel(i);
    for (int j = 0; j < n; ++j) {
      const Panel& source = panel(j);
      const auto direct = rankine_panel_integrals(target.midpoint, target.normal, source.start, source.end, i == j);
      direct_potential(i, j) = direct.potential;
      if (i < n_hull) direct_derivative(i, j) = direct.normal_derivative;
      if (symmetric_) {
        const auto image = rankine_panel_integrals(target.midpoint, target.normal, mirror(source.start),
                                                   mirror(source.end), false);
        image_potential(i, j) = image.potential;
        if (i < n_hull) image_derivative(i, j) = image.normal_derivative;
      }
    }
  }
  if (!symmetric_) {
    blocks_.push_back({0, std::move(direct_potential), std::move(direct_derivative), {}});
    return;
  }
  for (int parity : {1, -1}) {
    blocks_.push_back({parity, direct_potential + parity * image_potential,
                       direct_derivative + parity * image_derivative, {}});
  }
}

Eigen::Matrix3d SectionSolver::reference_transform() const {
  // n4' = (y - y_r) n_z - (z - z_r) n_y = n4 - y_r n3 + z_r n2
  Eigen::Matrix3d transform = Eigen::Matrix3d::Identity();
  transform(roll, sway) = options_.reference_point.z;
  transform(roll, heave) = -options_.reference_point.y;
  return transform;
}

Matrix3 SectionSolver::infinite_frequency_added_mass() const {
  const Matrix3 fine = infinite_frequency_added_mass_single_mesh();
  if (!coarse_) return fine;
  return 2.0 * fine - coarse_->infinite_frequency_added_mass_single_mesh();
}

namespace {
// Richardson extrapolation 2 fine - coarse of every linear result, into `fine`.
void extrapolate(FrequencyResult& fine, const FrequencyResult& coarse) {
  fine.added_mass = 2.0 * fine.added_mass - coarse.added_mass;
  fine.damping = 2.0 * fine.damping - coarse.damping;
  fine.far_field_port = 2.0 * fine.far_field_port - coarse.far_field_port;
  fine.far_field_starboard = 2.0 * fine.far_field_starboard - coarse.far_field_starboard;
  fine.radiated_elevation = 2.0 * fine.radiated_elevation - coarse.radiated_elevation;
  for (std::size_t h = 0; h < fine.excitation.size(); ++h) {
    auto& f = fine.excitation[h];
    const auto& c = coarse.excitation[h];
    f.froude_krylov = 2.0 * f.froude_krylov - c.froude_krylov;
    f.diffraction = 2.0 * f.diffraction - c.diffraction;
    f.diffraction_haskind = 2.0 * f.diffraction_haskind - c.diffraction_haskind;
    f.total = f.froude_krylov + f.diffraction;
    f.total_haskind = f.froude_krylov + f.diffraction_haskind;
    f.scattered_far_field_port = 2.0 * f.scattered_far_field_port - c.scattered_far_field_port;
    f.scattered_far_field_starboard = 2.0 * f.scattered_far_field_starboard - c.scattered_far_field_starboard;
    f.mean_drift_fixed = 2.0 * f.mean_drift_fixed - c.mean_drift_fixed;
    for (std::size_t q = 0; q < f.diffracted_elevation.size(); ++q) {
      f.diffracted_elevation[q] = 2.0 * f.diffracted_elevation[q] - c.diffracted_elevation[q];
    }
  }
}
}  // namespace

Matrix3 SectionSolver::infinite_frequency_added_mass_single_mesh() const {
  const int n_hull = static_cast<int>(hull_.size());
  // Potentials of the three unit-velocity modes on the full contour.
  Eigen::MatrixX3d mode_potential = Eigen::MatrixX3d::Zero(static_cast<Eigen::Index>(full_hull_.size()), 3);
  // Finite depth: the bottom's terms of the infinite-frequency Green function (phi = 0 on z = 0).
  Eigen::MatrixXcd depth_potential, depth_derivative, depth_mirror_potential, depth_mirror_derivative;
  if (finite_depth()) {
    const auto n = static_cast<Eigen::Index>(hull_.size() + lid_.size());
    depth_potential = Eigen::MatrixXcd::Zero(n, n);
    depth_derivative = Eigen::MatrixXcd::Zero(n_hull, n);
    depth_mirror_potential = depth_potential;
    depth_mirror_derivative = depth_derivative;
    FiniteDepthScratch scratch;
    add_finite_depth_influence(std::numeric_limits<double>::infinity(), depth_potential, depth_derivative,
                               depth_mirror_potential, depth_mirror_derivative, scratch);
  }
  for (const auto& block : blocks_) {
    Eigen::MatrixXd system = block.rankine_derivative.leftCols(n_hull);
    Eigen::MatrixXd rankine_potential = block.rankine_potential.topLeftCorner(n_hull, n_hull);
    if (finite_depth()) {
      const double parity = block.parity;
      system += (depth_derivative + parity * depth_mirror_derivative).real().leftCols(n_hull);
      rankine_potential += (depth_potential + parity * depth_mirror_potential).real().topLeftCorner(n_hull, n_hull);
    }
    system.diagonal().array() += pi;
    const auto modes = modes_of_block(block.parity);
    Eigen::MatrixXd rhs(n_hull, static_cast<Eigen::Index>(modes.size()));
    for (int i = 0; i < n_hull; ++i) {
      const auto normal = generalised_normal(hull_[i]);
      for (std::size_t c = 0; c < modes.size(); ++c) rhs(i, static_cast<Eigen::Index>(c)) = normal(modes[c]);
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
    const Eigen::MatrixXd sigma = lu.solve(rhs);
    const Eigen::MatrixXd potential = rankine_potential * sigma;
    for (std::size_t c = 0; c < modes.size(); ++c) {
      const int parity = block.parity == 0 ? 1 : block.parity;
      for (std::size_t k = 0; k < full_hull_.size(); ++k) {
        const auto& index = full_hull_index_[k];
        mode_potential(static_cast<Eigen::Index>(k), modes[c]) =
            potential(index.half_index, static_cast<Eigen::Index>(c)) * (index.mirrored ? parity : 1);
      }
    }
  }
  Matrix3 added_mass = -options_.water_density * contour_integrals(full_hull_, mode_potential);
  if (symmetric_) zero_symmetry_couplings(added_mass);
  const auto transform = reference_transform();
  return transform * added_mass * transform.transpose();
}

namespace {

// Scratch of one solve. A sweep solves thousands of section-frequencies on each thread; with
// matrices allocated per solve, glibc gave the heap top back to the system at each free (it trims
// above 128 kB) and the next solve page-faulted it in again: about 30 % of a 60-panel solve.
// These buffers only grow, so after a thread's first solves nothing large is allocated; they
// hold about 6 (n_hull + n_lid)^2 complex numbers, 0.6 MB for the 60-panel half-section.
class GrowingMatrix {
 public:
  /// `Rows` fixes the row count at compile time (3 for a matrix of the three modes' values), so
  /// that products with the view take the paths those of such a matrix take.
  template <int Rows = Eigen::Dynamic>
  Eigen::Map<Eigen::Matrix<std::complex<double>, Rows, Eigen::Dynamic>> view(Eigen::Index rows, Eigen::Index cols) {
    // At least one entry, so that a view of no columns (a solve without headings) has a data
    // pointer that its blocks may offset (UBSan: an offset from null is undefined).
    const auto size = std::max<std::size_t>(static_cast<std::size_t>(rows * cols), 1);
    if (storage_.size() < size) storage_.resize(size);
    return {storage_.data(), rows, cols};
  }
  /// What a view of this shape wrote earlier (the storage is at least that large).
  template <int Rows = Eigen::Dynamic>
  [[nodiscard]] Eigen::Map<const Eigen::Matrix<std::complex<double>, Rows, Eigen::Dynamic>> view(Eigen::Index rows, Eigen::Index cols) const {
    assert(storage_.size() >= static_cast<std::size_t>(rows * cols));
    return {storage_.data(), rows, cols};
  }

 private:
  std::vector<std::complex<double>> storage_;
};

}  // namespace

// The frequency-free part of the influence at free-surface points.
struct SectionSolver::PointGeometry {
  std::uint64_t solver = 0;  ///< SectionSolver::identity_
  std::vector<double> points_y;
  Eigen::MatrixXd rankine;             ///< Rankine potential [point, full-contour source panel]
  Eigen::MatrixXcd logs, mirror_logs;  ///< node_log_geometry [point, node] (and mirrored node)
};

// An incident wave's samples depend on its wave number, its heading and the mesh only, not on
// the frequency the section is solved at: a strip station's conditions each interpolate between
// two frequency nodes, and the speeds of a ship's conditions meet the same waves at other nodes.
// A solver keeps the samples of the waves it saw on the thread, and a solve reads a kept wave's
// samples where they are.
struct SectionSolver::IncidentWaveKey {
  double wave_number = 0.0;
  double sin_heading = 0.0;
  bool operator==(const IncidentWaveKey&) const = default;
};
struct SectionSolver::KeptIncidentWaves {
  /// At most this many waves per solver (the S-175 RAO set's stations see 357 each): about
  /// 2.3 kB a wave on a 24-panel section.
  static constexpr std::size_t limit = 512;
  /// Open addressing with linear probes, twice the limit in size, so that a solver's new waves
  /// allocate nothing once a thread's first solver filled its slots.
  static constexpr std::size_t table_size = 2 * limit;
  std::uint64_t solver = 0;  ///< SectionSolver::identity_
  struct Entry {
    IncidentWaveKey key;
    std::size_t slot = table_size;  ///< into samples; table_size: empty
  };
  std::vector<Entry> table = std::vector<Entry>(table_size);
  std::size_t count = 0;  ///< waves kept: samples[0, count)
  /// The kept waves' samples; entries past `count` keep their capacity for the next solver.
  /// Reserved to the limit, so that a solve's pointers to them stay valid while it adds waves.
  std::vector<IncidentSamples> samples;

  KeptIncidentWaves() { samples.reserve(limit); }

  static std::size_t home(const IncidentWaveKey& key) noexcept {
    const std::size_t a = std::hash<double>()(key.wave_number);
    const std::size_t b = std::hash<double>()(key.sin_heading);
    return (a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6U) + (a >> 2U))) & (table_size - 1);
  }
  /// The table entry of `key`: its own, or the empty one where it would go.
  Entry& find(const IncidentWaveKey& key) noexcept {
    for (std::size_t i = home(key);; i = (i + 1) & (table_size - 1)) {
      if (table[i].slot == table_size || table[i].key == key) return table[i];
    }
  }
  void clear() noexcept {
    for (auto& entry : table) entry.slot = table_size;
    count = 0;
  }
};

struct SectionSolver::Workspace {
  GrowingMatrix wave_potential, wave_derivative, mirror_potential, mirror_derivative;
  GrowingMatrix system, potential_map, solution, diffraction_sigma;
  /// Linear functionals of the full-contour diffraction source strengths, a row each: the far
  /// fields' panel integrals towards port and starboard, then each free-surface point's influence.
  GrowingMatrix output_functionals;
  /// Their values per heading (a column each); and, on the adjoint path, the block's
  /// diffraction data, its adjoint functionals A^-T c and their values.
  GrowingMatrix diffraction_outputs, diffraction_data, adjoint, adjoint_values;
  detail::InfluenceLu lu;
  std::vector<NodeWaveTerms> terms, mirror_terms;
  std::vector<std::complex<double>> node_factor;
  /// The unknowns' source panels (and their mirror images) at this frequency; the full contour's
  /// source panels for the free-surface points.
  std::vector<detail::PanelChord> chords, mirror_chords, full_source_chords;
  /// The free-surface points' geometry for the last few solvers and point lists this thread
  /// saw: solve_all asks the same points at every frequency, and a Richardson pair alternates
  /// between its two meshes.
  std::vector<PointGeometry> point_geometries;
  std::vector<IncidentSamples> incident;  ///< per heading (at least as many as the solve's)
  /// Per heading of the solve: its samples, in `incident` or a kept wave's (not copied: the
  /// copies were a fortieth of the S-175 RAO set).
  std::vector<const IncidentSamples*> heading_incident;
  /// The waves kept by (at most) two solvers on this thread: a Richardson pair's meshes alternate
  /// (replaced in turn when a third solver comes).
  std::array<KeptIncidentWaves, 2> kept_incident;
  std::size_t next_kept = 0;
  std::vector<double> incident_omega;  ///< per heading of the solve: its wave's frequency omega_0
  /// MeshSolution's storage: the modes' hull potentials, those times the panels' lengths, and
  /// their source strengths (a column per mode); per heading (a column each) the hull potentials
  /// and the direct diffraction integral.
  GrowingMatrix mode_potential, mode_potential_length, mode_sigma, diffraction_potential, diffraction_integral;
  /// A parity block's products (solve_parity_block): its modes' and headings' hull potentials,
  /// its force weights' map of the source strengths and the headings' integrals by it.
  GrowingMatrix block_potential, heading_potential, weighted_map, block_integrals;
  std::vector<std::complex<double>> point_influence;  ///< one free-surface point's influence row
  FiniteDepthScratch finite_depth;                     ///< the bottom's terms (finite depth)
  GrowingMatrix drift_potential, drift_slope;          ///< the near-field drift's total potential and its slope along the hull
  std::vector<Point2> depth_point_fields, depth_point_normals;  ///< free-surface points as the bottom's terms take them
  /// The coarse mesh's result of a Richardson pair (the fine mesh's is the caller's).
  FrequencyResult coarse_result;

  // Lends the calling thread a workspace for the duration of one solve. The Richardson pair
  // solves its meshes one after the other and shares one; a nested solve would take a second.
  class Lease {
   public:
    Lease() {
      auto& pool = free_workspaces();
      if (pool.empty()) {
        workspace_ = std::make_unique<Workspace>();
      } else {
        workspace_ = std::move(pool.back());
        pool.pop_back();
      }
    }
    ~Lease() {
      try {
        free_workspaces().push_back(std::move(workspace_));
      } catch (...) {  // out of memory: the workspace is simply freed
      }
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Workspace& operator*() const { return *workspace_; }

   private:
    static std::vector<std::unique_ptr<Workspace>>& free_workspaces() {
      thread_local std::vector<std::unique_ptr<Workspace>> pool;
      return pool;
    }
    std::unique_ptr<Workspace> workspace_;
  };
};

void SectionSolver::check_request(const FrequencyRequest& request) const {
  const double omega = request.omega;
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw InputError({{"frequency", 0, "omega", fmt::format("{}", omega), "omega must be > 0"}});
  }
  IssueList issues;
  if (!request.incident_wave_numbers.empty() &&
      request.incident_wave_numbers.size() != request.headings_deg.size()) {
    issues.add({"frequency request", 0, "incident_wave_numbers", fmt::format("{}", request.incident_wave_numbers.size()),
                fmt::format("give one incident wave number per heading ({}) or none", request.headings_deg.size())});
  }
  for (double k : request.incident_wave_numbers) {
    if (!(k > 0.0) || !std::isfinite(k)) {
      issues.add({"frequency request", 0, "incident_wave_numbers", fmt::format("{}", k), "must be > 0"});
    }
  }
  for (double y : request.elevation_points_y) {
    if (!std::isfinite(y) || (y > properties_.starboard_waterline_y && y < properties_.port_waterline_y)) {
      issues.add({"elevation points", 0, "y", fmt::format("{}", y),
                  fmt::format("free-surface points must lie outside the body (y <= {:g} or y >= "
                              "{:g})",
                              properties_.starboard_waterline_y, properties_.port_waterline_y)});
    }
  }
  issues.throw_if_any();
}

void SectionSolver::assemble_wave_influence(double wave_number, Workspace& workspace) const {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  // The views' storage grown once here; each row takes views of the same shape.
  (void)workspace.wave_potential.view(n, n), (void)workspace.wave_derivative.view(n_hull, n);
  (void)workspace.mirror_potential.view(symmetric_ ? n : 0, n), (void)workspace.mirror_derivative.view(symmetric_ ? n_hull : 0, n);
  workspace.terms.resize(nodes_.size());
  workspace.mirror_terms.resize(symmetric_ ? nodes_.size() : 0);
  // e^{w_hat} = (e^{K z} e^{-i K y}) (e^{K zeta} e^{i K eta}): the nodes' factors once per
  // frequency; the mirrored node (-eta, zeta) has the conjugate factor.
  auto& node_factor = workspace.node_factor;
  node_factor.resize(nodes_.size());
  for (std::size_t m = 0; m < nodes_.size(); ++m) {
    node_factor[m] = std::polar(std::exp(wave_number * nodes_[m].z), wave_number * nodes_[m].y);
  }
  workspace.chords.resize(static_cast<std::size_t>(n));
  workspace.mirror_chords.resize(symmetric_ ? static_cast<std::size_t>(n) : 0);
  for (int j = 0; j < n; ++j) {
    const auto [a, b] = panel_nodes_[j];
    workspace.chords[j] = detail::panel_chord(nodes_[a], nodes_[b], wave_number);
    if (symmetric_) workspace.mirror_chords[j] = detail::panel_chord(mirror(nodes_[a]), mirror(nodes_[b]), wave_number);
  }
  for (int i = 0; i < n; ++i) {
    row_node_terms(i, wave_number, workspace);
    row_wave_influence(i, wave_number, workspace);
  }
  if (finite_depth()) {
    add_finite_depth_influence(wave_number, workspace.wave_potential.view(n, n), workspace.wave_derivative.view(n_hull, n),
                               workspace.mirror_potential.view(symmetric_ ? n : 0, n),
                               workspace.mirror_derivative.view(symmetric_ ? n_hull : 0, n), workspace.finite_depth);
  }
}

const Panel& SectionSolver::unknown_panel(int j) const {
  const int n_hull = static_cast<int>(hull_.size());
  return j < n_hull ? hull_[j] : lid_[j - n_hull];
}

void SectionSolver::row_node_terms(int i, double wave_number, Workspace& workspace) const {
  if (core::detail::four_lane_kernels()) {
    row_node_terms_in_four_lanes(i, wave_number, workspace);
  } else {
    row_node_terms_in_lanes<2>(i, wave_number, workspace);
  }
}

// The four-lane build: the body below with everything it calls inlined (flatten), so that the
// table's polynomials run in AVX2's four-lane vectors. Without FMA: a fused product would round
// differently from the two-lane build's.
#if SEASTRIP_FOUR_LANE_BUILD
__attribute__((target("avx2"), flatten))
#endif
void SectionSolver::row_node_terms_in_four_lanes(int i, double wave_number, Workspace& workspace) const {
  row_node_terms_in_lanes<4>(i, wave_number, workspace);
}

// The node terms seen from unknown i's collocation point, four at a time: on a symmetric section
// two nodes and their mirror images, else consecutive nodes. In the four-lane build they are in
// four lanes throughout (node_terms_in_four_lanes); in the two-lane build the table's
// polynomials run in two two-lane vectors (node_wave_terms_group). (Eight at a time, in two
// four-lane vectors, was slower: their Horner chains need more than AVX2's sixteen registers.)
template <int Width>
void SectionSolver::row_node_terms_in_lanes(int i, double wave_number, Workspace& workspace) const {
  const Panel& target = unknown_panel(i);
  const bool hull_row = i < static_cast<int>(hull_.size());
  auto& terms = workspace.terms;
  auto& mirror_terms = workspace.mirror_terms;
  const auto& node_factor = workspace.node_factor;
  const complex field_factor = std::polar(std::exp(wave_number * target.midpoint.z), -wave_number * target.midpoint.y);
  // Log(w_hat) = ln K + Log(w_hat / K), the second part kept from the construction.
  const double log_wave_number = std::log(wave_number);
  const auto log_w_hat = [&](const Eigen::MatrixXcd& logs, std::size_t m) {
    const complex geometric = logs(i, static_cast<Eigen::Index>(m));
    return complex(log_wave_number + geometric.real(), geometric.imag());
  };
  const Point2 field = target.midpoint;
  // Group of Count nodes from node m: m.. (and their mirror images on a symmetric section). The
  // arrays are built from their elements' initialisers (array_of): default-constructed, they were
  // zeroed first, by string stores that took a fifth of the node terms in a trial with groups of
  // eight.
  const auto group = [&]<int Count, bool Symmetric>(std::size_t m) {
    const auto image = [&](int k) { return Symmetric && k % 2 == 1; };
    const auto node = [&](int k) { return m + static_cast<std::size_t>(Symmetric ? k / 2 : k); };
    detail::node_wave_terms_group<Count>(
        field, detail::array_of<Count>([&](int k) { return image(k) ? mirror(nodes_[node(k)]) : nodes_[node(k)]; }), wave_number,
        detail::array_of<Count>([&](int k) { return field_factor * (image(k) ? std::conj(node_factor[node(k)]) : node_factor[node(k)]); }),
        detail::array_of<Count>([&](int k) { return log_w_hat(image(k) ? mirror_node_logs_ : node_logs_, node(k)); }), hull_row,
        detail::array_of<Count>([&](int k) { return image(k) ? &mirror_terms[node(k)] : &terms[node(k)]; }));
  };
  std::size_t m = 0;
  if (symmetric_) {
    for (; m + 1 < nodes_.size(); m += 2) {
      if constexpr (Width == 4) {
        detail::node_terms_in_four_lanes<true>(
            field, &nodes_[m], &node_factor[m], wave_number, field_factor,
            {log_w_hat(node_logs_, m), log_w_hat(node_logs_, m + 1), log_w_hat(mirror_node_logs_, m), log_w_hat(mirror_node_logs_, m + 1)},
            hull_row, {&terms[m], &terms[m + 1], &mirror_terms[m], &mirror_terms[m + 1]});
      } else {
        group.template operator()<4, true>(m);
      }
    }
    if (m < nodes_.size()) group.template operator()<2, true>(m);
    return;
  }
  for (; m + 3 < nodes_.size(); m += 4) {
    if constexpr (Width == 4) {
      detail::node_terms_in_four_lanes<false>(
          field, &nodes_[m], &node_factor[m], wave_number, field_factor,
          {log_w_hat(node_logs_, m), log_w_hat(node_logs_, m + 1), log_w_hat(node_logs_, m + 2), log_w_hat(node_logs_, m + 3)}, hull_row,
          {&terms[m], &terms[m + 1], &terms[m + 2], &terms[m + 3]});
    } else {
      group.template operator()<4, false>(m);
    }
  }
  for (; m < nodes_.size(); ++m) {
    terms[m] = detail::node_wave_terms(field, nodes_[m], wave_number, field_factor * node_factor[m], log_w_hat(node_logs_, m), hull_row);
  }
}

void SectionSolver::row_wave_influence(int i, double wave_number, Workspace& workspace) const {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const Panel& target = unknown_panel(i);
  const Point2 field = target.midpoint;
  const bool hull_row = i < n_hull;
  const auto& terms = workspace.terms;
  const auto& mirror_terms = workspace.mirror_terms;
  const auto& chords = workspace.chords;
  const auto& mirror_chords = workspace.mirror_chords;
  auto wave_potential = workspace.wave_potential.view(n, n);
  auto wave_derivative = workspace.wave_derivative.view(n_hull, n);
  // Two panels at a time: on a symmetric section a panel and its mirror image, else consecutive panels.
  if (symmetric_) {
    auto mirror_potential = workspace.mirror_potential.view(n, n);
    auto mirror_derivative = workspace.mirror_derivative.view(n_hull, n);
    for (int j = 0; j < n; ++j) {
      const auto [a, b] = panel_nodes_[j];
      PanelWaveIntegrals direct, image;
      detail::wave_panel_integrals_pair(field, target.normal, nodes_[a], nodes_[b], chords[j], terms[a], terms[b], mirror(nodes_[a]),
                                        mirror(nodes_[b]), mirror_chords[j], mirror_terms[a], mirror_terms[b], wave_number, direct, image);
      wave_potential(i, j) = direct.potential();
      mirror_potential(i, j) = image.potential();
      if (hull_row) {
        wave_derivative(i, j) = direct.normal_derivative();
        mirror_derivative(i, j) = image.normal_derivative();
      }
    }
    return;
  }
  const auto store = [&](int j, const PanelWaveIntegrals& integrals) {
    wave_potential(i, j) = integrals.potential();
    if (hull_row) wave_derivative(i, j) = integrals.normal_derivative();
  };
  int j = 0;
  for (; j + 1 < n; j += 2) {
    const auto [a, b] = panel_nodes_[j];
    const auto [c, d] = panel_nodes_[j + 1];
    PanelWaveIntegrals first, second;
    detail::wave_panel_integrals_pair(field, target.normal, nodes_[a], nodes_[b], chords[j], terms[a], terms[b], nodes_[c], nodes_[d],
                                      chords[j + 1], terms[c], terms[d], wave_number, first, second);
    store(j, first);
    store(j + 1, second);
  }
  if (j < n) {
    const auto [a, b] = panel_nodes_[j];
    store(j, detail::wave_panel_integrals(field, target.normal, nodes_[a], nodes_[b], chords[j], terms[a], terms[b], wave_number));
  }
}

void SectionSolver::assemble_block_system(const ParityBlock& block, double wave_number, Workspace& workspace) const {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const auto wave_potential = workspace.wave_potential.view(n, n);
  const auto wave_derivative = workspace.wave_derivative.view(n_hull, n);
  const auto mirror_potential = workspace.mirror_potential.view(symmetric_ ? n : 0, n);
  const auto mirror_derivative = workspace.mirror_derivative.view(symmetric_ ? n_hull : 0, n);
  auto system = workspace.system.view(n, n);
  auto potential_map = workspace.potential_map.view(n_hull, n);
  const int parity = block.parity;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      complex potential = block.rankine_potential(i, j) + wave_potential(i, j);
      if (parity != 0) potential += static_cast<double>(parity) * mirror_potential(i, j);
      if (i < n_hull) {
        complex derivative = block.rankine_derivative(i, j) + wave_derivative(i, j);
        if (parity != 0) derivative += static_cast<double>(parity) * mirror_derivative(i, j);
        if (i == j) derivative += pi;
        system(i, j) = derivative;
        potential_map(i, j) = potential;
      } else {
        // Lid row: d(phi)/dz = 0 approached from inside the body. For field points on z = 0,
        // G_z = K G for every source below z = 0, and a lid source adds the jump -2 pi sigma
        // (its 2z/(z^2 + r^2) term): phi_z(0-) = K phi - 2 pi sigma. Imposing phi = 0 instead
        // makes the interior Dirichlet data jump at the waterline and the source strengths
        // singular there, which spoils convergence (see docs/theory/bem2d.md).
        system(i, j) = wave_number * potential - (i == j ? 2.0 * pi : 0.0);
      }
    }
  }
}

void SectionSolver::incident_samples(double wave_k, double wave_omega, double sin_heading, IncidentSamples& samples) const {
  const double depth = options_.water_depth;
  const std::size_t count = full_hull_.size();
  const std::size_t stored = hull_.size();  // full_hull_[i] = hull_[i] for i < stored
  samples.midpoint.resize(count);
  samples.midpoint_sinh.resize(count);
  samples.gauss.resize(count);
  // The Froude-Krylov force -rho g sum Z e^{i k y sin(beta)} w over the Gauss points (w their
  // weights, precompute_force_weights), summed from the values while they are in registers: read
  // back from the samples just stored, each 16-byte load waited on two 8-byte stores.
  std::array<double, 3> force_real{}, force_imaginary{};
  const auto add_force = [&](std::size_t k, const std::array<complex, 3>& values) {
    for (std::size_t q = 0; q < 3; ++q) {
      for (std::size_t m = 0; m < 3; ++m) {
        force_real[m] += values[q].real() * froude_krylov_weights_[k][q][m];
        force_imaginary[m] += values[q].imag() * froude_krylov_weights_[k][q][m];
      }
    }
  };
  const auto phase = [&](Point2 p) { return std::polar(1.0, wave_k * p.y * sin_heading); };
  for (std::size_t i = 0; i < stored; ++i) {
    const Panel& p = full_hull_[i];
    std::array<complex, 3> gauss;
    if (finite_depth()) {
      samples.midpoint[i] = waves::depth_profile(wave_k, p.midpoint.z, depth) * phase(p.midpoint);
      samples.midpoint_sinh[i] = waves::depth_profile_sinh(wave_k, p.midpoint.z, depth) * phase(p.midpoint);
      for (std::size_t q = 0; q < 3; ++q) {
        const double s_q = 0.5 * (1.0 + (static_cast<double>(q) - 1.0) * gauss_offset);
        const Point2 point{p.start.y + s_q * (p.end.y - p.start.y), p.start.z + s_q * (p.end.z - p.start.z)};
        gauss[q] = waves::depth_profile(wave_k, point.z, depth) * phase(point);
      }
    } else {
      // Deep water: e^{k z + i k y sin(beta)} is the exponential of a linear function, so at the
      // Gauss points (midpoint -+ (gauss_offset / 2) chord) it is the midpoint's value times
      // e^{-+(gauss_offset / 2) k (chord_z + i chord_y sin(beta))}: two exponentials a panel, not four.
      const complex middle = std::polar(std::exp(wave_k * p.midpoint.z), wave_k * p.midpoint.y * sin_heading);
      const double half_offset = 0.5 * gauss_offset;
      const double growth = std::exp(half_offset * wave_k * (p.end.z - p.start.z));
      const double turn = half_offset * wave_k * sin_heading * (p.end.y - p.start.y);
      const double cos_turn = std::cos(turn), sin_turn = std::sin(turn);
      samples.midpoint[i] = middle;
      samples.midpoint_sinh[i] = middle;
      gauss = {middle * complex(cos_turn / growth, -sin_turn / growth), middle, middle * complex(growth * cos_turn, growth * sin_turn)};
    }
    samples.gauss[i] = gauss;
    add_force(i, gauss);
    // The mirrored panel (symmetric sections), full-contour panel 2 stored - 1 - i: y -> -y
    // conjugates the phase, and the mirror runs the other way, so its Gauss points are the stored
    // panel's in reverse order.
    if (symmetric_) {
      const std::size_t k = 2 * stored - 1 - i;
      samples.midpoint[k] = std::conj(samples.midpoint[i]);
      samples.midpoint_sinh[k] = std::conj(samples.midpoint_sinh[i]);
      const std::array<complex, 3> mirrored{std::conj(gauss[2]), std::conj(gauss[1]), std::conj(gauss[0])};
      samples.gauss[k] = mirrored;
      add_force(k, mirrored);
    }
  }
  const double rho_g = options_.water_density * options_.gravity;  // p_I = i omega rho phi_I = rho g Z e^{i k y sin(beta)}
  for (int m = 0; m < 3; ++m) samples.froude_krylov(m) = -rho_g * complex(force_real[m], force_imaginary[m]);
  // d(phi_I)/dn at each panel's midpoint, for the right-hand sides and Haskind's relation.
  samples.normal_velocity.resize(count);
  const complex factor = -imaginary_unit * (options_.gravity / wave_omega) * wave_k;
  for (std::size_t k = 0; k < count; ++k) {
    const Panel& p = full_hull_[k];
    samples.normal_velocity[k] = factor * (p.normal.z * samples.midpoint_sinh[k] + imaginary_unit * (sin_heading * p.normal.y) * samples.midpoint[k]);
  }
}

void SectionSolver::add_radiation_results(Eigen::Ref<const Eigen::MatrixXcd> mode_potential, Eigen::Ref<const Eigen::MatrixXcd> mode_sigma,
                                          Eigen::Ref<const Eigen::MatrixXcd> far_field_rows, FrequencyResult& result) const {
  const double rho = options_.water_density;
  const double omega = result.omega;
  // Radiation coefficients (e^{-i omega t}): a_kj = -rho Re(int phi_j n_k), b_kj = -rho omega Im.
  Eigen::Matrix3cd pressure_integral = contour_integrals(full_hull_, mode_potential);
  if (symmetric_) zero_symmetry_couplings(pressure_integral);
  const auto transform = reference_transform();
  result.added_mass = transform * (-rho * pressure_integral.real()) * transform.transpose();
  result.damping = transform * (-rho * omega * pressure_integral.imag()) * transform.transpose();

  result.far_field_port.setZero();
  result.far_field_starboard.setZero();
  if (far_field_rows.rows() == 0) return;  // not asked (FrequencyRequest::far_fields)
  // Far field: phi ~ -2 pi i e^{K z} e^{i K |y|} H(+-) (finite depth: k0 and the depth
  // eigenfunction in H, far_field_panel_integral); elevation per unit motion (omega^2/g) phi.
  const complex far_field_factor = (omega * omega / options_.gravity) * complex(0.0, -2.0 * pi);
  ComplexVector3 port = ComplexVector3::Zero();
  ComplexVector3 starboard = ComplexVector3::Zero();
  for (int mode = 0; mode < 3; ++mode) {
    for (Eigen::Index k = 0; k < far_field_rows.cols(); ++k) {
      port(mode) += mode_sigma(k, mode) * far_field_rows(0, k);
      starboard(mode) += mode_sigma(k, mode) * far_field_rows(1, k);
    }
  }
  // Convert to e^{+i omega t} (complex conjugate) and to the reference point.
  result.far_field_port = (transform.cast<complex>() * (far_field_factor * port)).conjugate();
  result.far_field_starboard = (transform.cast<complex>() * (far_field_factor * starboard)).conjugate();
}

const SectionSolver::PointGeometry& SectionSolver::point_geometry(const std::vector<double>& points_y,
                                                                  Workspace& workspace) const {
  auto& cached = workspace.point_geometries;
  for (const auto& entry : cached) {
    if (entry.solver == identity_ && entry.points_y == points_y) return entry;
  }
  constexpr std::size_t kept = 4;
  if (cached.size() >= kept) cached.erase(cached.begin());
  auto& entry = cached.emplace_back();
  entry.solver = identity_;
  entry.points_y = points_y;
  const auto n_points = static_cast<Eigen::Index>(points_y.size());
  const auto nodes = static_cast<Eigen::Index>(nodes_.size());
  const std::size_t hull_count = full_hull_.size();
  entry.rankine.resize(n_points, static_cast<Eigen::Index>(hull_count + full_lid_.size()));
  entry.logs.resize(n_points, nodes);
  entry.mirror_logs.resize(symmetric_ ? n_points : 0, nodes);
  const Point2 vertical{0.0, 1.0};
  for (Eigen::Index q = 0; q < n_points; ++q) {
    const Point2 point{points_y[static_cast<std::size_t>(q)], 0.0};
    for (Eigen::Index m = 0; m < nodes; ++m) {
      entry.logs(q, m) = node_log_geometry(point, nodes_[m]);
      if (symmetric_) entry.mirror_logs(q, m) = node_log_geometry(point, mirror(nodes_[m]));
    }
    for (Eigen::Index k = 0; k < entry.rankine.cols(); ++k) {
      const Panel& source = full_source_panel(static_cast<std::size_t>(k));
      entry.rankine(q, k) = rankine_panel_integrals(point, vertical, source.start, source.end, false).potential;
    }
  }
  return entry;
}

const geometry::Panel& SectionSolver::full_source_panel(std::size_t k) const {
  return k < full_hull_.size() ? full_hull_[k] : full_lid_[k - full_hull_.size()];
}

// The wave part from the nodes' factors e^{K zeta} e^{i K eta} of this frequency
// (assemble_wave_influence left them in the workspace) and the kept logarithms.
void SectionSolver::point_influence(const PointGeometry& geometry, Eigen::Index q, double wave_number,
                                    Workspace& workspace, std::vector<std::complex<double>>& influence) const {
  const Point2 point{geometry.points_y[static_cast<std::size_t>(q)], 0.0};
  auto& terms = workspace.terms;
  auto& mirror_terms = workspace.mirror_terms;
  terms.resize(nodes_.size());
  mirror_terms.resize(symmetric_ ? nodes_.size() : 0);
  const double log_wave_number = std::log(wave_number);
  const complex field_factor = std::polar(1.0, -wave_number * point.y);  // e^{K z} = 1 on z = 0
  const auto log_w_hat = [&](const Eigen::MatrixXcd& logs, std::size_t m) {
    const complex geometric = logs(q, static_cast<Eigen::Index>(m));
    return complex(log_wave_number + geometric.real(), geometric.imag());
  };
  for (std::size_t m = 0; m < nodes_.size(); ++m) {
    const complex node_factor = workspace.node_factor[m];
    terms[m] = detail::node_wave_terms(point, nodes_[m], wave_number, field_factor * node_factor, log_w_hat(geometry.logs, m), false);
    if (symmetric_) {
      mirror_terms[m] = detail::node_wave_terms(point, mirror(nodes_[m]), wave_number, field_factor * std::conj(node_factor),
                                        log_w_hat(geometry.mirror_logs, m), false);
    }
  }
  const std::size_t hull_count = full_hull_.size();
  influence.resize(hull_count + full_lid_.size());
  const Point2 vertical{0.0, 1.0};
  for (std::size_t k = 0; k < influence.size(); ++k) {
    const FullContourIndex& index = k < hull_count ? full_hull_index_[k] : full_lid_index_[k - hull_count];
    const auto [a, b] = panel_nodes_[static_cast<std::size_t>(index.half_index)];
    // A mirrored panel runs from the image of the stored panel's end to that of its start.
    const NodeWaveTerms& t1 = index.mirrored ? mirror_terms[b] : terms[a];
    const NodeWaveTerms& t2 = index.mirrored ? mirror_terms[a] : terms[b];
    const Panel& source = full_source_panel(k);
    influence[k] = geometry.rankine(q, static_cast<Eigen::Index>(k)) +
                   detail::wave_panel_integrals(point, vertical, source.start, source.end, workspace.full_source_chords[k], t1, t2, wave_number)
                       .potential();
  }
}

void SectionSolver::free_surface_point_influence(const std::vector<double>& points_y, double wave_number, Workspace& workspace,
                                                 Eigen::Ref<Eigen::MatrixXcd> rows) const {
  const std::size_t full_source_count = full_hull_.size() + full_lid_.size();
  const std::size_t n_points = points_y.size();
  if (n_points == 0) return;
  const auto& geometry = point_geometry(points_y, workspace);
  workspace.full_source_chords.resize(full_source_count);
  for (std::size_t k = 0; k < full_source_count; ++k) {
    const Panel& source = full_source_panel(k);
    workspace.full_source_chords[k] = detail::panel_chord(source.start, source.end, wave_number);
  }
  auto& influence = workspace.point_influence;
  for (std::size_t q = 0; q < n_points; ++q) {
    point_influence(geometry, static_cast<Eigen::Index>(q), wave_number, workspace, influence);
    rows.row(static_cast<Eigen::Index>(q)) = Eigen::Map<const Eigen::RowVectorXcd>(influence.data(), static_cast<Eigen::Index>(full_source_count));
  }
  if (finite_depth()) add_finite_depth_point_influence(wave_number, points_y, workspace, rows);
}

void SectionSolver::add_free_surface_elevations(Eigen::Ref<const Eigen::MatrixXcd> point_rows, Eigen::Ref<const Eigen::MatrixXcd> mode_sigma,
                                                Eigen::Ref<const Eigen::MatrixXcd> diffracted_point_potentials,
                                                FrequencyResult& result) const {
  const double omega = result.omega;
  const double g = options_.gravity;
  const auto transform = reference_transform();
  const Eigen::Index n_points = point_rows.rows();
  result.radiated_elevation.setZero(n_points, 3);  // the storage kept when the size is the same
  for (auto& excitation : result.excitation) excitation.diffracted_elevation.resize(static_cast<std::size_t>(n_points));
  for (Eigen::Index q = 0; q < n_points; ++q) {
    ComplexVector3 radiated = ComplexVector3::Zero();
    for (int mode = 0; mode < 3; ++mode) {
      radiated(mode) = (omega * omega / g) * point_rows.row(q).transpose().cwiseProduct(mode_sigma.col(mode)).sum();  // per unit motion amplitude
    }
    result.radiated_elevation.row(q) = (transform.cast<complex>() * radiated).conjugate().transpose();
    for (Eigen::Index h = 0; h < diffracted_point_potentials.cols(); ++h) {
      result.excitation[static_cast<std::size_t>(h)].diffracted_elevation[static_cast<std::size_t>(q)] =
          std::conj(imaginary_unit * omega / g * diffracted_point_potentials(q, h));
    }
  }
}

void SectionSolver::check_finite(const FrequencyResult& result) const {
  // Both parts, not the modulus: std::abs is a hypot per value (a seventieth of the RAO set).
  const auto finite = [](complex z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); };
  const double omega = result.omega;
  const double propagating = result.propagating_wave_number;
  const char* bad = nullptr;
  if (!result.added_mass.allFinite()) bad = "added mass";
  else if (!result.damping.allFinite()) bad = "damping";
  else if (!result.far_field_port.allFinite() || !result.far_field_starboard.allFinite()) bad = "far-field wave amplitude";
  else if (!result.radiated_elevation.allFinite()) bad = "radiated elevation";
  else if (!result.hull_pressures.radiation.allFinite()) bad = "hull pressure";
  for (const auto& e : result.excitation) {
    if (bad != nullptr) break;
    if (!e.froude_krylov.allFinite() || !e.diffraction.allFinite() || !e.diffraction_haskind.allFinite()) bad = "exciting force";
    if (!finite(e.scattered_far_field_port) || !finite(e.scattered_far_field_starboard)) bad = "scattered far field";
    if (!e.mean_drift_fixed.allFinite()) bad = "mean drift force";
    for (const auto& z : e.diffracted_elevation) {
      if (!finite(z)) bad = "diffracted elevation";
    }
  }
  for (const auto* p : {&result.hull_pressures.incident, &result.hull_pressures.diffraction}) {
    for (const auto& v : *p) {
      if (bad == nullptr && !v.allFinite()) bad = "hull pressure";
    }
  }
  if (bad != nullptr) {
    throw NumericalError(fmt::format(
        "bem2d: the {} is not finite at omega = {:g} rad/s (wavelength {:.3g} m, longest panel {:.3g} m); check the section for "
        "degenerate panels, and the frequency against the panel size",
        bad, omega, 2.0 * pi / propagating, max_panel_length_));
  }

}

void SectionSolver::add_physics_warnings(FrequencyResult& result) const {
  const double omega = result.omega;
  const double propagating = result.propagating_wave_number;
  const double wavelength = 2.0 * pi / propagating;
  if (max_panel_length_ > wavelength / 8.0) {
    result.warnings.push_back(fmt::format(
        "omega = {:g} rad/s: the longest panel ({:.3g} m) exceeds 1/8 of the wavelength ({:.3g} m); "
        "results are inaccurate, increase the panel count (--panels, numerics.panels)",
        omega, max_panel_length_, wavelength));
  }
  if (!options_.remove_irregular_frequencies) {
    for (double irregular : estimated_irregular_frequencies(3)) {
      if (std::abs(omega - irregular) < 0.03 * irregular) {
        result.warnings.push_back(fmt::format(
            "omega = {:g} rad/s is within 3 % of an estimated irregular frequency ({:.4g} rad/s) "
            "and the lid is off: expect a spurious spike",
            omega, irregular));
      }
    }
  }
}

// One mesh's solutions, expanded to the full contour: the modes' potentials on the hull panels
// and source strengths on all sources; per heading the direct diffraction integral int phi_D n ds
// and, when an output needs them, the hull potentials (the strengths are then the workspace's
// diffraction_sigma). The headings' far fields and point potentials are the workspace's
// diffraction_outputs.
struct SectionSolver::MeshSolution {
  /// A column per mode (sway, heave, roll): the hull panels' potentials and all sources' strengths.
  Eigen::Map<Eigen::MatrixXcd> mode_potential, mode_sigma;
  /// A column per heading: the hull potentials (no columns when no output needs them) and
  /// int phi_D n ds.
  Eigen::Map<Eigen::MatrixXcd> diffraction_potential;
  Eigen::Map<Eigen::Matrix<complex, 3, Eigen::Dynamic>> diffraction_integral;
  bool need_diffraction_potentials = false;
  /// The headings' outputs by the blocks' adjoint functionals, their source strengths never
  /// formed: when no output needs the potentials and there are more headings than functionals.
  bool adjoint_diffraction = false;
  Eigen::Index output_count = 0;  ///< rows of the workspace's output_functionals: the far fields' (far_field_rows) + the points'
  Eigen::Index far_field_rows = 0;  ///< 2 (port, starboard) when the request asks for far fields, else 0
};

SectionSolver::KeptIncidentWaves& SectionSolver::kept_incident_waves(Workspace& workspace) const {
  for (auto& kept : workspace.kept_incident) {
    if (kept.solver == identity_) return kept;
  }
  auto& kept = workspace.kept_incident[workspace.next_kept];
  workspace.next_kept = (workspace.next_kept + 1) % workspace.kept_incident.size();
  kept.solver = identity_;
  kept.clear();
  return kept;
}

void SectionSolver::prepare_incident_waves(const FrequencyRequest& request, double propagating, Workspace& workspace) const {
  // Incident wave (internal e^{-i omega t}): phi_I = -(i g/omega) Z(z) e^{i k y sin(beta)} with
  // Z = e^{kz} in deep water, cosh k(z + h) / cosh(kh) in depth h (waves/finite_depth.hpp).
  // With forward speed (strip theory) the incident wave has its own wave number k and frequency
  // omega0 = sqrt(g k tanh kh), while the potentials oscillate at the encounter frequency `omega`.
  const std::size_t n_headings = request.headings_deg.size();
  auto& incident_omega = workspace.incident_omega;
  incident_omega.resize(n_headings);
  auto& incident = workspace.incident;  // grows to the most headings a solve on this thread had
  if (incident.size() < n_headings) incident.resize(n_headings);
  auto& heading_incident = workspace.heading_incident;
  heading_incident.resize(n_headings);
  // Only waves of their own wave number (a strip station's conditions) are kept: one of the
  // solve's own, k0, comes again only at the same frequency, and keeping each new one cost a
  // single-heading solve 4 %.
  // A solve that keeps nothing leaves the thread's kept waves alone (taking a store for this
  // solver would clear another solver's).
  const bool keep = !request.incident_wave_numbers.empty();
  KeptIncidentWaves* kept = keep ? &kept_incident_waves(workspace) : nullptr;
  for (std::size_t h = 0; h < n_headings; ++h) {
    const double sin_heading = std::sin(request.headings_deg[h] * pi / 180.0);
    const double incident_k = request.incident_wave_numbers.empty() ? propagating : request.incident_wave_numbers[h];
    incident_omega[h] = waves::wave_frequency(incident_k, options_.water_depth, options_.gravity);
    const IncidentWaveKey key{incident_k, sin_heading};
    auto* entry = keep ? &kept->find(key) : nullptr;
    if (entry != nullptr && entry->slot != KeptIncidentWaves::table_size) {
      heading_incident[h] = &kept->samples[entry->slot];
      continue;
    }
    if (entry == nullptr || kept->count == KeptIncidentWaves::limit) {
      incident_samples(incident_k, incident_omega[h], sin_heading, incident[h]);
      heading_incident[h] = &incident[h];
      continue;
    }
    if (kept->samples.size() <= kept->count) kept->samples.emplace_back();  // within the reserved limit
    incident_samples(incident_k, incident_omega[h], sin_heading, kept->samples[kept->count]);
    heading_incident[h] = &kept->samples[kept->count];
    *entry = {key, kept->count++};
  }
}

void SectionSolver::fill_diffraction_data(const ParityBlock& block, std::size_t n_headings, Eigen::Ref<Eigen::MatrixXcd> data,
                                          const Workspace& workspace) const {
  const int n_hull = static_cast<int>(hull_.size());
  const int parity = block.parity;
  const auto& incident = workspace.heading_incident;
  // Through this lambda, not indexed inline: inline, the solve compiled 8 % slower on the S-175
  // RAO set (0.645 -> 0.705 s, alternating runs).
  const auto incident_normal_velocity = [&](std::size_t k, std::size_t h) { return incident[h]->normal_velocity[k]; };
  for (std::size_t h = 0; h < n_headings; ++h) {
    const auto column = static_cast<Eigen::Index>(h);
    // -d(phi_I)/dn on the stored panel and, for symmetric sections, its symmetric or
    // antisymmetric part with the mirror image, full-contour panel 2 n_hull - 1 - i.
    for (int i = 0; i < n_hull; ++i) {
      const complex here = incident_normal_velocity(static_cast<std::size_t>(i), h);
      data(i, column) = parity == 0 ? -here
                                    : -0.5 * (here + static_cast<double>(parity) *
                                                         incident_normal_velocity(static_cast<std::size_t>(2 * n_hull - 1 - i), h));
    }
  }
}

namespace {

// Copies (or adds) column `column` of the half-contour solution `values` onto the full contour
// (the index lists' entries in turn), multiplying the mirrored entries by `mode_parity`.
template <typename IndexList>
void expand_to_full_contour(const Eigen::Ref<const Eigen::MatrixXcd>& values, Eigen::Index column, const IndexList& first,
                            const IndexList& second, double mode_parity, Eigen::Ref<Eigen::VectorXcd> target, bool accumulate) {
  Eigen::Index k = 0;
  for (const auto* list : {&first, &second}) {
    for (const auto& index : *list) {
      const complex value = values(index.half_index, column) * (index.mirrored ? mode_parity : 1.0);
      target(k) = accumulate ? target(k) + value : value;
      ++k;
    }
  }
}

}  // namespace

void SectionSolver::add_adjoint_diffraction_outputs(const ParityBlock& block, Eigen::Ref<const Eigen::MatrixXcd> weighted_map,
                                                    std::size_t n_headings, Workspace& workspace, MeshSolution& solution) const {
  // Every diffraction output is a functional c^T sigma_D of the block's source strengths, and
  // c^T A^-1 b = (A^-T c)^T b: a transposed solve per functional (3 + 2 + points) replaces a
  // solve per heading (a strip station's frequency node serves about 40), and the headings'
  // strengths are never formed. The same discrete quantities, to rounding.
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const double mode_parity = block.parity == 0 ? 1.0 : static_cast<double>(block.parity);
  const std::size_t hull_count = full_hull_.size();
  const auto source_count = static_cast<Eigen::Index>(hull_count + full_lid_.size());
  const Eigen::Index functionals = solution.output_count;
  const auto full = std::as_const(workspace.output_functionals).view(functionals, source_count);
  auto adjoint = workspace.adjoint.view(n, 3 + functionals);
  adjoint.leftCols(3) = weighted_map.transpose();
  adjoint.rightCols(functionals).setZero();
  // The full-contour functionals folded onto the block: sigma(k) = sigma_block(i) (times the
  // parity on the mirror image) is the expansion of expand_to_full_contour, transposed.
  for (Eigen::Index k = 0; k < source_count; ++k) {
    const auto u = static_cast<std::size_t>(k);
    const FullContourIndex& index = u < hull_count ? full_hull_index_[u] : full_lid_index_[u - hull_count];
    const double sign = index.mirrored ? mode_parity : 1.0;
    for (Eigen::Index r = 0; r < functionals; ++r) adjoint(index.half_index, 3 + r) += sign * full(r, k);
  }
  workspace.lu.solve_transposed_in_place(adjoint);
  // The data are zero on the lid rows: only the hull rows of A^-T c enter.
  auto data = workspace.diffraction_data.view(n_hull, static_cast<Eigen::Index>(n_headings));
  fill_diffraction_data(block, n_headings, data, workspace);
  auto values = workspace.adjoint_values.view(3 + functionals, static_cast<Eigen::Index>(n_headings));
  // Coefficient by coefficient: a few rows by a dozen, where the blocked product spent more on
  // packing than on products (perf: 5.8 -> 4.3 % of the 1,428-condition RAO set).
  values.noalias() = adjoint.topRows(n_hull).transpose().lazyProduct(data);
  for (std::size_t h = 0; h < n_headings; ++h) {
    const auto column = static_cast<Eigen::Index>(h);
    solution.diffraction_integral.col(column) += values.col(column).head<3>();
  }
  workspace.diffraction_outputs.view(functionals, static_cast<Eigen::Index>(n_headings)) += values.bottomRows(functionals);
}

void SectionSolver::solve_parity_block(const ParityBlock& block, double omega, double wave_number, std::size_t n_headings,
                                       Workspace& workspace, MeshSolution& solution) const {
  const int n_hull = static_cast<int>(hull_.size());
  const int n = n_hull + static_cast<int>(lid_.size());
  const int parity = block.parity;
  assemble_block_system(block, wave_number, workspace);
  auto system = workspace.system.view(n, n);
  const auto potential_map = workspace.potential_map.view(n_hull, n);
  const auto modes = modes_of_block(parity);
  const auto mode_columns = static_cast<Eigen::Index>(modes.size());
  const bool adjoint = solution.adjoint_diffraction;
  // The right-hand sides, replaced by the source strengths when solved: the modes' and, on the
  // direct path, the headings'.
  const auto heading_columns = adjoint ? Eigen::Index{0} : static_cast<Eigen::Index>(n_headings);
  auto sigma = workspace.solution.view(n, mode_columns + heading_columns);
  sigma.setZero();
  for (int i = 0; i < n_hull; ++i) {
    const auto normal = generalised_normal(hull_[i]);
    for (Eigen::Index c = 0; c < mode_columns; ++c) sigma(i, c) = normal(modes[static_cast<std::size_t>(c)]);
  }
  if (!adjoint) fill_diffraction_data(block, n_headings, sigma.block(0, mode_columns, n_hull, heading_columns), workspace);
  workspace.lu.factorise(system);  // in place: `system` becomes its LU
  workspace.lu.solve_in_place(sigma);
  const double reciprocal_condition = workspace.lu.reciprocal_condition();
  if (!(reciprocal_condition > 1e-14)) {
    throw NumericalError(fmt::format(
        "bem2d: singular influence matrix at omega = {:g} rad/s (reciprocal condition {:.2e}); "
        "check the section for overlapping or degenerate panels, or change --panels",
        omega, reciprocal_condition));
  }
  // The modes' and the headings' potentials as separate products, so that the modes' bits do
  // not depend on the headings' path or count.
  auto potential = workspace.block_potential.view(n_hull, mode_columns);
  potential.noalias() = potential_map * sigma.leftCols(mode_columns);
  // The force functionals of the hull potentials, for the headings alone (none in the
  // radiation-only solves of a ship's memory, whose products below have no columns).
  auto weighted_map = workspace.weighted_map.view<3>(3, n);
  if (n_headings > 0) weighted_map.noalias() = block.force_weights.transpose() * potential_map;
  const double mode_parity = parity == 0 ? 1.0 : static_cast<double>(parity);
  const std::vector<FullContourIndex> none;
  for (Eigen::Index c = 0; c < mode_columns; ++c) {
    const auto mode = static_cast<std::size_t>(modes[static_cast<std::size_t>(c)]);
    expand_to_full_contour(potential, c, full_hull_index_, none, mode_parity, solution.mode_potential.col(mode), false);
    expand_to_full_contour(sigma, c, full_hull_index_, full_lid_index_, mode_parity, solution.mode_sigma.col(mode), false);
  }
  if (adjoint) {
    add_adjoint_diffraction_outputs(block, weighted_map, n_headings, workspace, solution);
    return;
  }
  // Direct: the headings' source strengths, their force integrals and, when wanted, hull potentials.
  const auto heading_sigma = sigma.rightCols(heading_columns);
  const bool need_potentials = solution.need_diffraction_potentials;
  auto heading_potential = workspace.heading_potential.view(n_hull, need_potentials ? heading_columns : 0);
  if (need_potentials) heading_potential.noalias() = potential_map * heading_sigma;
  auto block_integrals = workspace.block_integrals.view<3>(3, heading_columns);
  block_integrals.noalias() = weighted_map * heading_sigma;
  auto diffraction_sigma = workspace.diffraction_sigma.view(static_cast<Eigen::Index>(full_hull_.size() + full_lid_.size()),
                                                            static_cast<Eigen::Index>(n_headings));
  for (std::size_t h = 0; h < n_headings; ++h) {
    const auto column = static_cast<Eigen::Index>(h);
    solution.diffraction_integral.col(column) += block_integrals.col(column);
    if (need_potentials) {
      expand_to_full_contour(heading_potential, column, full_hull_index_, none, mode_parity, solution.diffraction_potential.col(column), true);
    }
    expand_to_full_contour(heading_sigma, column, full_hull_index_, full_lid_index_, mode_parity, diffraction_sigma.col(column), true);
  }
}

Eigen::Index SectionSolver::prepare_output_functionals(const FrequencyRequest& request, double wave_number, double propagating,
                                                       Workspace& workspace) const {
  const auto source_count = static_cast<Eigen::Index>(full_hull_.size() + full_lid_.size());
  const auto n_points = static_cast<Eigen::Index>(request.elevation_points_y.size());
  const Eigen::Index far_field_rows = request.far_fields ? 2 : 0;
  auto functionals = workspace.output_functionals.view(far_field_rows + n_points, source_count);
  // Far-field panel integrals (Kochin functions' parts) of every source panel, towards port and
  // towards starboard, for the radiated and the scattered waves.
  if (request.far_fields) {
    for (Eigen::Index k = 0; k < source_count; ++k) {
      const Panel& source = full_source_panel(static_cast<std::size_t>(k));
      functionals(0, k) = far_field_panel_integral(source, propagating, +1.0, options_.water_depth);
      functionals(1, k) = far_field_panel_integral(source, propagating, -1.0, options_.water_depth);
    }
  }
  free_surface_point_influence(request.elevation_points_y, wave_number, workspace, functionals.bottomRows(n_points));
  return far_field_rows + n_points;
}

namespace {

// sum_k phi_m(k) v(k) for the three modes m, with each mode's real and imaginary sums in their own
// local variables, each product and sum as the complex ones form them (to the bit). Summed into
// an Eigen vector instead, each sum went through the stack in halves and was read back whole, a
// stalled store-to-load forward per panel (perf: the larger part of heading_excitation).
ComplexVector3 haskind_integrals(Eigen::Ref<const Eigen::MatrixXcd> mode_potential_length, const std::vector<std::complex<double>>& normal_velocity) {
  double r0 = 0.0, i0 = 0.0, r1 = 0.0, i1 = 0.0, r2 = 0.0, i2 = 0.0;
  const complex* p0 = mode_potential_length.col(0).data();
  const complex* p1 = mode_potential_length.col(1).data();
  const complex* p2 = mode_potential_length.col(2).data();
  const std::size_t count = normal_velocity.size();
  for (std::size_t k = 0; k < count; ++k) {
    const double vr = normal_velocity[k].real(), vi = normal_velocity[k].imag();
    r0 += p0[k].real() * vr - p0[k].imag() * vi, i0 += p0[k].real() * vi + p0[k].imag() * vr;
    r1 += p1[k].real() * vr - p1[k].imag() * vi, i1 += p1[k].real() * vi + p1[k].imag() * vr;
    r2 += p2[k].real() * vr - p2[k].imag() * vi, i2 += p2[k].real() * vi + p2[k].imag() * vr;
  }
  return {complex(r0, i0), complex(r1, i1), complex(r2, i2)};
}

}  // namespace

void SectionSolver::heading_excitation(const FrequencyRequest& request, std::size_t h, const MeshSolution& solution,
                                       Eigen::Ref<const Eigen::MatrixXcd> mode_potential_length, Workspace& workspace,
                                       WaveExcitation& excitation) const {
  const double omega = request.omega;
  const double rho = options_.water_density;
  const double g = options_.gravity;
  const auto& incident = *workspace.heading_incident[h];
  const std::size_t full_hull_count = full_hull_.size();
  const auto outputs = workspace.diffraction_outputs.view(solution.output_count, static_cast<Eigen::Index>(request.headings_deg.size()));
  const auto transform = reference_transform();
  excitation.heading_deg = request.headings_deg[h];
  const ComplexVector3& froude_krylov = incident.froude_krylov;
  // direct: F_D = -i omega rho int phi_D n_k ds
  const ComplexVector3 diffraction = -imaginary_unit * omega * rho * solution.diffraction_integral.col(static_cast<Eigen::Index>(h));
  // Haskind: F_D = i omega rho int phi_k d(phi_I)/dn ds, the three modes' sums side by side.
  const ComplexVector3 haskind_integral = haskind_integrals(mode_potential_length, incident.normal_velocity);
  const ComplexVector3 haskind = imaginary_unit * omega * rho * haskind_integral;
  // The transform is real: a real-complex product, half the arithmetic of a complex one.
  const auto to_public = [&](const ComplexVector3& v) -> ComplexVector3 { return (transform * v).conjugate(); };
  excitation.froude_krylov = to_public(froude_krylov);
  excitation.diffraction = to_public(diffraction);
  excitation.diffraction_haskind = to_public(haskind);
  excitation.total = excitation.froude_krylov + excitation.diffraction;
  excitation.total_haskind = excitation.froude_krylov + excitation.diffraction_haskind;
  // Scattered far field: phi_D ~ -2 pi i e^{Kz} e^{iK|y|} H_D, elevation (i omega / g) phi_D.
  excitation.scattered_far_field_port = excitation.scattered_far_field_starboard = 0.0;
  if (solution.far_field_rows > 0) {
    const complex scattered_port = outputs(0, static_cast<Eigen::Index>(h));
    const complex scattered_starboard = outputs(1, static_cast<Eigen::Index>(h));
    excitation.scattered_far_field_port = std::conj(2.0 * pi * omega / g * scattered_port);
    excitation.scattered_far_field_starboard = std::conj(2.0 * pi * omega / g * scattered_starboard);
  }
  excitation.mean_drift_fixed.setZero();
  if (request.near_field_drift) {
    const double incident_omega = workspace.incident_omega[h];
    const auto hull_count = static_cast<Eigen::Index>(full_hull_count);
    auto potential_view = workspace.drift_potential.view(hull_count, 1);
    auto total_potential = potential_view.col(0);
    total_potential = solution.diffraction_potential.col(static_cast<Eigen::Index>(h));
    for (std::size_t k = 0; k < full_hull_count; ++k) {
      total_potential(static_cast<Eigen::Index>(k)) += -imaginary_unit * (g / incident_omega) * incident.midpoint[k];
    }
    excitation.mean_drift_fixed = fixed_section_mean_force(full_hull_, full_hull_corner_exponents_, total_potential,
                                                           workspace.drift_slope.view(hull_count, 1).col(0), omega, rho, g);
  }
}

FrequencyResult SectionSolver::solve(const FrequencyRequest& request) const {
  FrequencyResult result;
  solve(request, result);
  return result;
}

void SectionSolver::solve(const FrequencyRequest& request, FrequencyResult& result) const {
  // One workspace for both meshes of the pair, which solve one after the other.
  const Workspace::Lease lease;
  Workspace& workspace = *lease;
  solve_single_mesh(request, workspace, result);
  if (!coarse_) return;
  FrequencyResult& coarse = workspace.coarse_result;
  coarse_->solve_single_mesh(request, workspace, coarse);
  extrapolate(result, coarse);
  if (request.hull_pressures) pressure_extrapolation_->apply(coarse.hull_pressures, result.hull_pressures);
  for (const auto& warning : coarse.warnings) {
    if (warning.find("longest panel") != std::string::npos) {
      result.warnings.push_back(warning + " (coarse mesh of the Richardson pair)");
    }
  }
}

SectionSolver::MeshSolution SectionSolver::start_mesh_solution(const FrequencyRequest& request, Workspace& workspace) const {
  const auto full_hull_count = static_cast<Eigen::Index>(full_hull_.size());
  const auto full_source_count = static_cast<Eigen::Index>(full_hull_.size() + full_lid_.size());
  const auto n_headings = static_cast<Eigen::Index>(request.headings_deg.size());
  // The diffraction potentials on the hull only when an output needs them; the direct
  // diffraction force comes from the blocks' force weights: int phi_D n ds = w^T M sigma_D.
  const bool need_potentials = request.near_field_drift || request.hull_pressures;
  MeshSolution solution{workspace.mode_potential.view(full_hull_count, 3), workspace.mode_sigma.view(full_source_count, 3),
                        workspace.diffraction_potential.view(full_hull_count, need_potentials ? n_headings : 0),
                        workspace.diffraction_integral.view<3>(3, n_headings)};
  solution.mode_potential.setZero();
  solution.mode_sigma.setZero();
  solution.diffraction_potential.setZero();
  solution.diffraction_integral.setZero();
  solution.need_diffraction_potentials = need_potentials;
  return solution;
}

void SectionSolver::solve_single_mesh(const FrequencyRequest& request, Workspace& workspace, FrequencyResult& result) const {
  check_request(request);
  const double omega = request.omega;
  const double wave_number = waves::deep_water_wave_number(omega, options_.gravity);
  const double depth = options_.water_depth;
  const double propagating = waves::propagating_wave_number(wave_number, depth);  // k0
  const std::size_t n_headings = request.headings_deg.size();
  result.omega = omega;
  result.wave_number = wave_number;
  result.propagating_wave_number = propagating;
  result.water_depth = depth;
  result.warnings.clear();

  assemble_wave_influence(wave_number, workspace);
  prepare_incident_waves(request, propagating, workspace);
  const std::size_t full_hull_count = full_hull_.size();
  const std::size_t full_source_count = full_hull_.size() + full_lid_.size();
  MeshSolution solution = start_mesh_solution(request, workspace);
  solution.output_count = prepare_output_functionals(request, wave_number, propagating, workspace);
  solution.far_field_rows = request.far_fields ? 2 : 0;
  // A transposed solve per functional against a solve per heading: about even per column.
  solution.adjoint_diffraction = !solution.need_diffraction_potentials && static_cast<Eigen::Index>(n_headings) > 3 + solution.output_count;
  workspace.diffraction_outputs.view(solution.output_count, static_cast<Eigen::Index>(n_headings)).setZero();
  if (!solution.adjoint_diffraction) {
    // The headings' source strengths on the full contour, a column each, in the thread's workspace
    // (a strip station's 25 headings had allocated a vector each, twice per Richardson pair).
    workspace.diffraction_sigma.view(static_cast<Eigen::Index>(full_source_count), static_cast<Eigen::Index>(n_headings)).setZero();
  }
  for (const auto& block : blocks_) solve_parity_block(block, omega, wave_number, n_headings, workspace, solution);
  const auto functionals = std::as_const(workspace.output_functionals).view(solution.output_count, static_cast<Eigen::Index>(full_source_count));
  if (!solution.adjoint_diffraction) {
    workspace.diffraction_outputs.view(solution.output_count, static_cast<Eigen::Index>(n_headings)).noalias() =
        functionals * std::as_const(workspace.diffraction_sigma).view(static_cast<Eigen::Index>(full_source_count), static_cast<Eigen::Index>(n_headings));
  }

  add_radiation_results(solution.mode_potential, solution.mode_sigma, functionals.topRows(solution.far_field_rows), result);
  auto mode_potential_length = workspace.mode_potential_length.view(static_cast<Eigen::Index>(full_hull_count), 3);  // phi_k L on each hull panel
  for (int mode = 0; mode < 3; ++mode) {
    mode_potential_length.col(mode) = solution.mode_potential.col(mode);
    for (std::size_t k = 0; k < full_hull_count; ++k) mode_potential_length(static_cast<Eigen::Index>(k), mode) *= full_hull_[k].length;
  }
  result.excitation.resize(n_headings);
  for (std::size_t h = 0; h < n_headings; ++h) heading_excitation(request, h, solution, mode_potential_length, workspace, result.excitation[h]);
  if (request.hull_pressures) {
    single_mesh_hull_pressures(solution.mode_potential, solution.diffraction_potential, workspace.heading_incident, omega, result.hull_pressures);
  } else {
    result.hull_pressures = {};
  }
  const Eigen::Index n_points = solution.output_count - solution.far_field_rows;
  add_free_surface_elevations(functionals.bottomRows(n_points), solution.mode_sigma,
                              std::as_const(workspace.diffraction_outputs).view(solution.output_count, static_cast<Eigen::Index>(n_headings)).bottomRows(n_points),
                              result);
  check_finite(result);
  add_physics_warnings(result);
}

void SectionSolver::single_mesh_hull_pressures(Eigen::Ref<const Eigen::MatrixXcd> mode_potential, Eigen::Ref<const Eigen::MatrixXcd> diffraction_potential,
                                               std::span<const IncidentSamples* const> incident_waves, double omega, HullPressures& out) const {
  // Internal e^{-i omega t}: p = i omega rho phi. A mode potential per unit velocity (-i omega per
  // unit displacement) gives rho omega^2 phi_j per unit displacement. Public values as the forces:
  // complex conjugate, modes about the reference point (p_pub,j = sum_m p_m T_jm).
  const double rho = options_.water_density;
  const double rho_g = rho * options_.gravity;
  const auto count = static_cast<Eigen::Index>(full_hull_.size());
  const Eigen::Matrix3cd transform = reference_transform().cast<complex>();
  out.radiation.resize(count, 3);  // Eigen keeps the storage when the size is the same
  for (Eigen::Index k = 0; k < count; ++k) {
    Eigen::Vector3cd internal;
    for (int m = 0; m < 3; ++m) internal(m) = rho * omega * omega * mode_potential(k, m);
    out.radiation.row(k) = (transform * internal).conjugate().transpose();
  }
  out.incident.resize(incident_waves.size());
  out.diffraction.resize(incident_waves.size());
  for (std::size_t h = 0; h < incident_waves.size(); ++h) {
    auto& incident = out.incident[h];
    auto& diffraction = out.diffraction[h];
    incident.resize(count);
    diffraction.resize(count);
    for (Eigen::Index k = 0; k < count; ++k) {
      incident(k) = std::conj(rho_g * incident_waves[h]->midpoint[static_cast<std::size_t>(k)]);
      diffraction(k) = std::conj(imaginary_unit * omega * rho * diffraction_potential(k, static_cast<Eigen::Index>(h)));
    }
  }
}

std::vector<FrequencyResult> SectionSolver::solve_all(
    const std::vector<double>& omegas, const std::vector<double>& headings_deg,
    const std::vector<double>& elevation_points_y,
    const std::function<void(std::size_t, std::size_t)>& progress, bool near_field_drift) const {
  std::vector<FrequencyResult> results(omegas.size());
  std::vector<std::exception_ptr> errors(omegas.size());
  std::size_t done = 0;
  const auto count = static_cast<long>(omegas.size());
#pragma omp parallel
  {
    // One request per thread, its vectors copied once (inside the try: no exception may leave
    // the parallel region).
    std::optional<FrequencyRequest> request;
#pragma omp for schedule(dynamic)
    for (long f = 0; f < count; ++f) {
      const auto index = static_cast<std::size_t>(f);
      try {
        if (!request) request = FrequencyRequest{0.0, headings_deg, elevation_points_y, {}, near_field_drift};
        request->omega = omegas[index];
        solve(*request, results[index]);
      } catch (...) {
        errors[index] = std::current_exception();  // rethrown below, outside the parallel region
      }
#pragma omp critical(seastrip_progress)
      {
        ++done;
        if (progress) progress(done, omegas.size());
      }
    }
  }
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);  // the lowest frequency that failed
  }
  return results;
}

void SectionSolver::add_finite_depth_influence(double wave_number, Eigen::Ref<Eigen::MatrixXcd> potential, Eigen::Ref<Eigen::MatrixXcd> derivative,
                                               Eigen::Ref<Eigen::MatrixXcd> mirror_potential, Eigen::Ref<Eigen::MatrixXcd> mirror_derivative,
                                               FiniteDepthScratch& scratch) const {
  const auto n = static_cast<Eigen::Index>(hull_.size() + lid_.size());
  const auto n_hull = static_cast<Eigen::Index>(hull_.size());
  finite_depth_influence(wave_number, options_.water_depth, depth_fields_, depth_normals_, depth_sources_, scratch);
  const auto influence_potential = scratch.potential();
  const auto influence_derivative = scratch.normal_derivative();
  potential += influence_potential.leftCols(n);
  derivative += influence_derivative.topLeftCorner(n_hull, n);
  if (symmetric_) {
    mirror_potential += influence_potential.rightCols(n);
    mirror_derivative += influence_derivative.topRightCorner(n_hull, n);
  }
}

void SectionSolver::add_finite_depth_point_influence(double wave_number, const std::vector<double>& points_y, Workspace& workspace,
                                                     Eigen::Ref<Eigen::MatrixXcd> rows) const {
  auto& fields = workspace.depth_point_fields;
  auto& normals = workspace.depth_point_normals;
  fields.clear(), normals.clear();
  for (double y : points_y) {
    fields.push_back({y, 0.0});
    normals.push_back({0.0, 1.0});
  }
  finite_depth_influence(wave_number, options_.water_depth, fields, normals, depth_point_sources_, workspace.finite_depth);
  rows += workspace.finite_depth.potential();
}

void SectionSolver::append_identity(std::string& key) const {
  const auto add = [&](double v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const auto& o = options_;
  for (double v : {o.water_density, o.gravity, o.water_depth, o.reference_point.y, o.reference_point.z, o.remove_irregular_frequencies ? 1.0 : 0.0,
                   static_cast<double>(o.lid_panel_count), o.richardson_extrapolation ? 1.0 : 0.0, static_cast<double>(hull_.size())}) {
    add(v);
  }
  for (const auto& p : full_hull_) {
    for (double v : {p.start.y, p.start.z, p.end.y, p.end.z}) add(v);
  }
}

double SectionSolver::highest_resolved_frequency() const {
  const double longest = coarse_ ? coarse_->max_panel_length_ : max_panel_length_;
  // lambda = 2 pi g / omega^2 >= panels_per_wavelength * longest (deep water).
  return std::sqrt(2.0 * pi * options_.gravity / (limits::panels_per_wavelength * longest));
}

std::vector<double> SectionSolver::estimated_irregular_frequencies(int count) const {
  std::vector<double> frequencies;
  const double beam = properties_.waterline_beam;
  const double draft = properties_.draft;
  for (int mode = 1; mode <= count; ++mode) {
    const double k = mode * pi / beam / std::tanh(mode * pi * draft / beam);
    frequencies.push_back(std::sqrt(options_.gravity * k));
  }
  return frequencies;
}

}  // namespace seastrip::bem2d
