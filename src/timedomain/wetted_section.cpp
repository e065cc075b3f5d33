#include "seastrip/timedomain/wetted_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/core/vector_clones.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::timedomain {
namespace {

// Real parts of int_0^1 E(s) ds and int_0^1 s E(s) ds for E(s) = e_start e^{beta s}, e_end = E(1).
// Closed forms (e_end - e_start)/beta and (e_end (beta - 1) + e_start)/beta^2 lose digits as
// beta -> 0 (relative error ~ 1e-16/|beta|^2), so |beta| <= 0.01 uses the series
// sum beta^n/(n+1)! and sum beta^n/(n! (n+2)) to n = 4 (truncation < 1e-13). Written in real
// arithmetic: std::complex products and quotients carry NaN checks and library calls.
struct Complex {
  double re, im;
};
inline Complex times(Complex a, Complex b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

std::pair<double, double> exponential_piece_integrals(std::complex<double> beta_in, std::complex<double> e_start_in,
                                                      std::complex<double> e_end_in) {
  const Complex beta{beta_in.real(), beta_in.imag()};
  const Complex e_start{e_start_in.real(), e_start_in.imag()};
  const Complex e_end{e_end_in.real(), e_end_in.imag()};
  const double norm = beta.re * beta.re + beta.im * beta.im;
  if (norm > 1e-4) {
    const Complex inverse{beta.re / norm, -beta.im / norm};
    const Complex difference{e_end.re - e_start.re, e_end.im - e_start.im};
    const Complex numerator = times(e_end, {beta.re - 1.0, beta.im});
    return {times(difference, inverse).re,
            times({numerator.re + e_start.re, numerator.im + e_start.im}, times(inverse, inverse)).re};
  }
  // Horner: mean = 1 + b/2 + b^2/6 + b^3/24 + b^4/120; first = 1/2 + b/3 + b^2/8 + b^3/30 + b^4/144.
  constexpr double mean_terms[] = {1.0, 1.0 / 2.0, 1.0 / 6.0, 1.0 / 24.0, 1.0 / 120.0};
  constexpr double first_terms[] = {1.0 / 2.0, 1.0 / 3.0, 1.0 / 8.0, 1.0 / 30.0, 1.0 / 144.0};
  Complex mean{mean_terms[4], 0.0}, first{first_terms[4], 0.0};
  for (int n = 3; n >= 0; --n) {
    mean = times(mean, beta);
    mean.re += mean_terms[n];
    first = times(first, beta);
    first.re += first_terms[n];
  }
  return {times(e_start, mean).re, times(e_start, first).re};
}

// sum_n a_n T_n(u_i) and sum_n b_n T_n(u_i) (terms_a <= terms_b) for many points by Clenshaw's
// recurrence c_n = 2 u c_{n+1} - c_{n+2} + a_n, value u c_1 - c_2 + a_0; blocks of eight points
// keep their recurrences in registers (independent chains, vectorised).
SEASTRIP_VECTOR_CLONES void chebyshev_series_at_points(const double* a, std::size_t terms_a, const double* b, std::size_t terms_b,
                                                       const double* u, std::size_t count, double* out_a, double* out_b) {
  constexpr std::size_t block = 8;
  for (std::size_t start = 0; start < count; start += block) {
    double x[block], two_x[block], a1[block], a2[block], b1[block], b2[block];
    const std::size_t size = std::min(block, count - start);
    for (std::size_t i = 0; i < block; ++i) {
      x[i] = i < size ? u[start + i] : 0.0;
      two_x[i] = 2.0 * x[i];
      a1[i] = a2[i] = b1[i] = b2[i] = 0.0;
    }
    for (std::size_t n = terms_b; n-- > 1;) {
      const double cb = b[n];
      const double ca = n < terms_a ? a[n] : 0.0;
      for (std::size_t i = 0; i < block; ++i) {
        // (c_n - b_{n+2}) does not wait for b_{n+1}: one multiply-add on each recurrence's path.
        const double nb = (cb - b2[i]) + two_x[i] * b1[i];
        b2[i] = b1[i];
        b1[i] = nb;
        const double na = (ca - a2[i]) + two_x[i] * a1[i];
        a2[i] = a1[i];
        a1[i] = na;
      }
    }
    for (std::size_t i = 0; i < size; ++i) {
      out_a[start + i] = x[i] * a1[i] - a2[i] + a[0];
      out_b[start + i] = x[i] * b1[i] - b2[i] + b[0];
    }
  }
}

// A wet piece for the depth-profile Froude-Krylov integration: its end heights and the factors
// of its force (n_y L, n_z L) and roll moment (L arm at p, L arm at q).
struct ProfilePiece {
  double z_start, z_end;
  double force_y, force_z;
  double moment_start, moment_end;
};

// F -= mean p (n L), M -= L (arm_p (mean - first) + arm_q first) for every piece, with the piece
// integrals mean = int_0^1 p ds and first = int_0^1 s p ds exact for the profile: from its first
// and second antiderivatives Q, R, mean = (Q_q - Q_p)/dz, first = (Q_q - (R_q - R_p)/dz)/dz;
// nearly level pieces by 5-point Gauss-Legendre. The differences lose about
// (range/dz)^2 * 1e-16 relatively, so pieces with |dz| < 1e-3 of the profile's range (error
// < 1e-10) take the quadrature, where the pressure varies by (k dz)^10 / 10! over the piece at
// most beyond what 5 points integrate exactly. The series are evaluated for all points together,
// once per distinct height: consecutive wet pieces share their common vertex.
void integrate_profile(const PressureProfile& profile, std::span<const ProfilePiece> pieces, Eigen::Vector3d& froude_krylov) {
  constexpr double gauss_nodes[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
  constexpr double gauss_weights[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                                       0.1184634425280945};
  const double range = profile.z_high - profile.z_low;
  const double half = 0.5 * range;
  const bool exact = profile.second_integral != nullptr;
  const double level_limit = 1e-3 * range;
  // u = (2 z - z_low - z_high) / range, with the division taken once (a division per point or
  // piece costs more than the rest of its arithmetic).
  const double inverse_range = 1.0 / range, z_sum = profile.z_low + profile.z_high;
  thread_local std::vector<double> u_ends, u_gauss, q_ends, r_ends, p_gauss, b1;
  thread_local std::vector<std::size_t> start_point;  // per exact piece: index of its start in u_ends (end: + 1)
  // Written by index into buffers sized for the most points the pieces can have (push_back's
  // capacity checks were a tenth of the clipping loop's time).
  const auto at_least = [](auto& buffer, std::size_t size) {
    if (buffer.size() < size) buffer.resize(size);
  };
  at_least(u_ends, 2 * pieces.size());
  at_least(u_gauss, 5 * pieces.size());
  at_least(start_point, pieces.size());
  std::size_t ends = 0, gauss_points = 0, exact_pieces = 0;
  double last_end = std::numeric_limits<double>::quiet_NaN();
  for (const auto& piece : pieces) {
    const double rise = piece.z_end - piece.z_start;
    if (exact && std::abs(rise) > level_limit) {
      if (!(piece.z_start == last_end)) u_ends[ends++] = (2.0 * piece.z_start - z_sum) * inverse_range;
      start_point[exact_pieces++] = ends - 1;
      u_ends[ends++] = (2.0 * piece.z_end - z_sum) * inverse_range;
      last_end = piece.z_end;
    } else {
      for (double s : gauss_nodes) u_gauss[gauss_points++] = (2.0 * (piece.z_start + s * rise) - z_sum) * inverse_range;
    }
  }
  if (ends > 0) {
    at_least(q_ends, ends);
    at_least(r_ends, ends);
    chebyshev_series_at_points(profile.first_integral, profile.count + 1, profile.second_integral, profile.count + 2, u_ends.data(), ends,
                               q_ends.data(), r_ends.data());
  }
  if (gauss_points > 0) {
    at_least(p_gauss, gauss_points);
    at_least(b1, gauss_points);
    chebyshev_series_at_points(profile.coefficients, profile.count, profile.coefficients, profile.count, u_gauss.data(), gauss_points,
                               p_gauss.data(), b1.data());
  }
  std::size_t exact_index = 0, gauss_index = 0;
  // Sums in locals: through the reference every term went to memory and back (it may alias the
  // buffers' doubles).
  double force_y = froude_krylov(0), force_z = froude_krylov(1), moment = froude_krylov(2);
  for (const auto& piece : pieces) {
    const double rise = piece.z_end - piece.z_start;
    double mean = 0.0, first_moment = 0.0;
    if (exact && std::abs(rise) > level_limit) {
      const std::size_t start = start_point[exact_index++];
      const double q_start = half * q_ends[start], q_end = half * q_ends[start + 1];
      const double r_start = half * half * r_ends[start], r_end = half * half * r_ends[start + 1];
      const double inverse_rise = 1.0 / rise;
      mean = (q_end - q_start) * inverse_rise;
      first_moment = (q_end - (r_end - r_start) * inverse_rise) * inverse_rise;
    } else {
      for (int g = 0; g < 5; ++g) {
        mean += gauss_weights[g] * p_gauss[gauss_index];
        first_moment += gauss_weights[g] * gauss_nodes[g] * p_gauss[gauss_index];
        ++gauss_index;
      }
    }
    force_y -= mean * piece.force_y;
    force_z -= mean * piece.force_z;
    moment -= piece.moment_start * (mean - first_moment) + piece.moment_end * first_moment;
  }
  froude_krylov = {force_y, force_z, moment};
}

}  // namespace

void append_incident_pressure(std::vector<PressureComponent>& out, double amplitude, double wave_number, double phase_now,
                              double sin_heading, double water_depth) {
  if (!(water_depth < waves::deep_water)) {
    out.push_back({amplitude, wave_number, phase_now, sin_heading, wave_number});
    return;
  }
  const double reflected = std::exp(-2.0 * wave_number * water_depth);  // the bottom's image of e^{k z}
  const double upward = 1.0 / (1.0 + reflected);
  out.push_back({amplitude * upward, wave_number, phase_now, sin_heading, wave_number});
  out.push_back({amplitude * reflected * upward, wave_number, phase_now, sin_heading, -wave_number});
}

void chebyshev_antiderivative(const double* c, std::size_t count, double* out) {
  // 1 / (2 n), tabulated: a division per term would cost more than the rest of the loop.
  static const std::array<double, 128> half_reciprocal = [] {
    std::array<double, 128> r{};
    for (std::size_t n = 1; n < r.size(); ++n) r[n] = 1.0 / (2.0 * static_cast<double>(n));
    return r;
  }();
  for (std::size_t k = 0; k <= count; ++k) out[k] = 0.0;
  if (count == 0) return;
  out[1] += c[0];
  if (count > 1) out[2] += 0.25 * c[1];
  for (std::size_t n = 2; n < count; ++n) {
    const double up = n + 1 < half_reciprocal.size() ? half_reciprocal[n + 1] : 1.0 / (2.0 * static_cast<double>(n + 1));
    const double down = n - 1 < half_reciprocal.size() ? half_reciprocal[n - 1] : 1.0 / (2.0 * static_cast<double>(n - 1));
    out[n + 1] += c[n] * up;
    out[n - 1] -= c[n] * down;
  }
}

WettedSection::WettedSection(const geometry::Section& section, Point2 centre_of_gravity, double freeboard,
                             int panel_count)
    : centre_of_gravity_(centre_of_gravity) {
  if (!(freeboard > 0.0) || !std::isfinite(freeboard)) {
    throw InputError({{"wetted section", 0, "freeboard", fmt::format("{}", freeboard), "must be > 0 m"}});
  }
  const std::vector<Point2> offsets = section.full_contour();  // starboard WL -> keel -> port WL
  // Extend each waterline end along its last segment (vertical if that segment does not rise).
  auto extension = [&](Point2 end, Point2 inner) {
    double dy = end.y - inner.y;
    double dz = end.z - inner.z;
    if (dz <= 1e-12 * std::hypot(dy, dz)) {
      dy = 0.0;
      dz = 1.0;
    }
    return Point2{end.y + dy / dz * freeboard, freeboard};
  };
  std::vector<Point2> outline;
  outline.push_back(extension(offsets.front(), offsets[1]));
  outline.insert(outline.end(), offsets.begin(), offsets.end());
  outline.push_back(extension(offsets.back(), offsets[offsets.size() - 2]));
  subdivide(outline, panel_count);
}


WettedSection::WettedSection(const std::vector<Point2>& outline, Point2 centre_of_gravity, int panel_count)
    : centre_of_gravity_(centre_of_gravity) {
  if (outline.size() < 3) {
    throw InputError({{"wetted section", 0, "outline", std::to_string(outline.size()), "needs at least 3 points"}});
  }
  subdivide(outline, panel_count);
}

void WettedSection::subdivide(const std::vector<Point2>& outline, int panel_count) {
  // Subdivide the hull (not the deck) into about panel_count pieces by length (none if <= 0: the
  // pressures are integrated exactly along straight pieces, so the outline itself is enough).
  if (panel_count <= 0) {
    contour_ = outline;
    deck_start_ = contour_.size() - 1;
    build_edges();
    return;
  }
  double perimeter = 0.0;
  for (std::size_t i = 0; i + 1 < outline.size(); ++i) {
    perimeter += std::hypot(outline[i + 1].y - outline[i].y, outline[i + 1].z - outline[i].z);
  }
  const double target = perimeter / std::max(panel_count, 4);
  for (std::size_t i = 0; i + 1 < outline.size(); ++i) {
    const Point2 a = outline[i];
    const Point2 b = outline[i + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::hypot(b.y - a.y, b.z - a.z) / target)));
    for (int p = 0; p < pieces; ++p) {
      const double s = static_cast<double>(p) / pieces;
      contour_.push_back({a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)});
    }
  }
  contour_.push_back(outline.back());
  deck_start_ = contour_.size() - 1;
  build_edges();
}

void WettedSection::build_edges() {
  edges_.clear();
  for (std::size_t i = 0; i < contour_.size(); ++i) {
    const Point2 a = contour_[i];
    const Point2 b = contour_[i + 1 < contour_.size() ? i + 1 : 0];
    const double length = std::hypot(b.y - a.y, b.z - a.z);
    const Point2 normal = length > 0.0 ? Point2{(b.z - a.z) / length, -(b.y - a.y) / length} : Point2{0.0, 0.0};
    edges_.push_back({normal, length});
  }
}

SectionForces WettedSection::forces(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface, double water_density,
                                    double gravity, const std::vector<PressureComponent>& components) const {
  return integrate(motion, surface, water_density, gravity, components, nullptr);
}

SectionForces WettedSection::forces(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface, double water_density,
                                    double gravity, const PressureProfile& profile) const {
  static const std::vector<PressureComponent> none;
  return integrate(motion, surface, water_density, gravity, none, &profile);
}

namespace {

// Froude-Krylov pressure, integrated exactly along each straight wet piece: every component's
// complex pressure rho g a e^{kappa z} e^{i(phase - k y sin(beta))} is the exponential of a function
// linear along the piece, so int_0^1 E ds and int_0^1 s E ds have closed forms in the values E at
// the two ends. Each point's values are computed once (the end of one piece is the start of the
// next), so the cost is one complex exponential per component per wet vertex and the contour
// needs no subdivision for accuracy. The buffers are per thread: nothing is allocated once they
// have grown to the component count.
class ExponentialPressure {
 public:
  ExponentialPressure(const std::vector<PressureComponent>& components, double rho_g) : components_(components) {
    thread_local std::vector<std::complex<double>> start_buffer, end_buffer, phase_buffer;
    start_ = &start_buffer;
    end_ = &end_buffer;
    unit_phase_ = &phase_buffer;
    const std::size_t count = components.size();
    if (count == 0) return;
    start_->resize(count);
    end_->resize(count);
    unit_phase_->resize(count);
    for (std::size_t j = 0; j < count; ++j) (*unit_phase_)[j] = std::polar(rho_g * components[j].amplitude, components[j].phase_now);
  }

  [[nodiscard]] bool empty() const { return components_.empty(); }

  /// The mean pressure over the piece p -> q and the mean of s p (s from 0 at p to 1 at q).
  std::pair<double, double> piece(Point2 p, Point2 q) {
    if (have_point_ && point_.y == p.y && point_.z == p.z) {
      std::swap(start_, end_);
    } else {
      evaluate(p, *start_);
    }
    evaluate(q, *end_);
    have_point_ = true;
    point_ = q;
    double mean = 0.0, first_moment = 0.0;
    for (std::size_t j = 0; j < components_.size(); ++j) {
      const auto& w = components_[j];
      const std::complex<double> exponent{w.vertical_wave_number * (q.z - p.z), -w.wave_number * w.sin_heading * (q.y - p.y)};
      const auto [i0, i1] = exponential_piece_integrals(exponent, (*start_)[j], (*end_)[j]);
      mean += i0;
      first_moment += i1;
    }
    return {mean, first_moment};
  }

 private:
  void evaluate(Point2 r, std::vector<std::complex<double>>& out) const {
    for (std::size_t j = 0; j < components_.size(); ++j) {
      const auto& w = components_[j];
      const double decay = std::exp(w.vertical_wave_number * r.z);
      out[j] = w.sin_heading == 0.0 ? (*unit_phase_)[j] * decay
                                    : (*unit_phase_)[j] * std::polar(decay, -w.wave_number * r.y * w.sin_heading);
    }
  }
  const std::vector<PressureComponent>& components_;
  std::vector<std::complex<double>>*start_, *end_, *unit_phase_;
  bool have_point_ = false;
  Point2 point_{};  // the point whose values are in *end_
};

// Streaming Sutherland-Hodgman clip of the closed contour by z < surface: the wetted area and
// its centroid from the clipped polygon's vertices in order.
class ClippedArea {
 public:
  void emit(Point2 p) {
    if (!have_first_) {
      first_ = p;
      have_first_ = true;
    } else {
      add(previous_, p);
    }
    previous_ = p;
  }
  void close_into(SectionForces& result) {
    if (have_first_) add(previous_, first_);
    result.wetted_area = 0.5 * std::abs(twice_area_);
    if (twice_area_ != 0.0) result.wetted_centroid = {six_moment_y_ / (3.0 * twice_area_), six_moment_z_ / (3.0 * twice_area_)};
  }

 private:
  void add(Point2 a, Point2 b) {
    const double cross = a.y * b.z - b.y * a.z;
    twice_area_ += cross;
    six_moment_y_ += (a.y + b.y) * cross;
    six_moment_z_ += (a.z + b.z) * cross;
  }
  bool have_first_ = false;
  Point2 first_{}, previous_{};
  double twice_area_ = 0.0, six_moment_y_ = 0.0, six_moment_z_ = 0.0;
};

}  // namespace

SectionForces WettedSection::integrate(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface, double water_density,
                                       double gravity, const std::vector<PressureComponent>& components,
                                       const PressureProfile* profile) const {
  SectionForces result;
  // cos and sin of the roll, kept per thread: a ship's stations are evaluated one after another
  // with the same roll.
  thread_local double last_roll = 0.0, cos_roll = 1.0, sin_roll = 0.0;
  if (!(motion(2) == last_roll)) {
    last_roll = motion(2);
    cos_roll = std::cos(last_roll);
    sin_roll = std::sin(last_roll);
  }
  const double c = cos_roll;
  const double s = sin_roll;
  const Point2 g0 = centre_of_gravity_;
  const Point2 g{g0.y + motion(0), g0.z + motion(1)};
  auto to_earth = [&](Point2 p) {
    const double dy = p.y - g0.y;
    const double dz = p.z - g0.z;
    return Point2{g.y + c * dy - s * dz, g.z + s * dy + c * dz};
  };
  const double rho_g = water_density * gravity;
  ExponentialPressure pressure(components, rho_g);
  // One piece per wet edge at most, written by index (see integrate_profile's buffers).
  thread_local std::vector<ProfilePiece> profile_pieces;
  if (profile != nullptr && profile_pieces.size() < contour_.size()) profile_pieces.resize(contour_.size());
  std::size_t piece_count = 0;
  // The sums in locals, not in `result`: the pieces' stores may alias it, which sent every term
  // to memory and back.
  double hydrostatic_y = 0.0, hydrostatic_z = 0.0, hydrostatic_moment = 0.0;
  double froude_krylov_y = 0.0, froude_krylov_z = 0.0, froude_krylov_moment = 0.0;
  ClippedArea area;
  const std::size_t n = contour_.size();
  const double surface_slope = (surface.z1 - surface.z0) / (surface.y1 - surface.y0);
  const auto depth_below_surface = [&](Point2 r) { return surface.z0 + surface_slope * (r.y - surface.y0) - r.z; };
  Point2 a = to_earth(contour_[0]);
  double depth_a = depth_below_surface(a);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 b = to_earth(contour_[i + 1 < n ? i + 1 : 0]);
    const double depth_b = depth_below_surface(b);
    const bool wet_a = depth_a > 0.0;
    const bool wet_b = depth_b > 0.0;
    if (wet_a || wet_b) {
      // Wet piece from p to q of the edge a -> b.
      Point2 p = a;
      Point2 q = b;
      double wet_fraction = 1.0;
      if (!wet_a || !wet_b) {
        const double t = depth_a / (depth_a - depth_b);
        const Point2 cut{a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
        if (wet_a) {
          q = cut;
          wet_fraction = t;
        } else {
          p = cut;
          wet_fraction = 1.0 - t;
        }
      }
      if (!wet_a) area.emit(p);
      area.emit(q);
      const double length = wet_fraction * edges_[i].length;
      if (length > 0.0) {
        // Outward normal of the counter-clockwise contour, rotated with the section.
        const Point2 body_normal = edges_[i].normal;
        const double ny = c * body_normal.y - s * body_normal.z;
        const double nz = s * body_normal.y + c * body_normal.z;
        const Point2 m{0.5 * (p.y + q.y), 0.5 * (p.z + q.z)};
        auto arm = [&](Point2 r) { return (r.y - g.y) * nz - (r.z - g.z) * ny; };
        // Hydrostatic: F = rho g int z n ds (z linear: exact); moment integrand quadratic: Simpson.
        const double mean_z = 0.5 * (p.z + q.z);
        hydrostatic_y += rho_g * mean_z * ny * length;
        hydrostatic_z += rho_g * mean_z * nz * length;
        hydrostatic_moment += rho_g * length * (1.0 / 6.0) * (p.z * arm(p) + 4.0 * m.z * arm(m) + q.z * arm(q));
        if (!pressure.empty()) {
          const auto [mean, first_moment] = pressure.piece(p, q);
          const double arm_p = arm(p), arm_q = arm(q);
          froude_krylov_y -= mean * ny * length;
          froude_krylov_z -= mean * nz * length;
          froude_krylov_moment -= length * (arm_p * (mean - first_moment) + arm_q * first_moment);
        }
        if (profile != nullptr) {
          // Recorded here, integrated after the clip with the series evaluated for all points at
          // once (independent Clenshaw recurrences vectorise; one at a time they are latency-bound).
          if (std::min(p.z, q.z) < profile->z_low || std::max(p.z, q.z) > profile->z_high) result.outside_profile = true;
          profile_pieces[piece_count++] = {p.z, q.z, ny * length, nz * length, length * arm(p), length * arm(q)};
        }
        if (i >= deck_start_) result.deck_wet = true;
      }
    }
    a = b;
    depth_a = depth_b;
  }
  result.hydrostatic = {hydrostatic_y, hydrostatic_z, hydrostatic_moment};
  result.froude_krylov = {froude_krylov_y, froude_krylov_z, froude_krylov_moment};
  if (profile != nullptr && piece_count > 0) integrate_profile(*profile, {profile_pieces.data(), piece_count}, result.froude_krylov);
  area.close_into(result);
  return result;
}

}  // namespace seastrip::timedomain
