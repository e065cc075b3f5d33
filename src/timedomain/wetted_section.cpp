#include "seastrip/timedomain/wetted_section.hpp"

#include <fmt/format.h>

#include <cmath>

#include "seastrip/core/error.hpp"

namespace seastrip::timedomain {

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
  // Subdivide the hull (not the deck) into about panel_count pieces by length.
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
}

SectionForces WettedSection::forces(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface, double water_density,
                                    double gravity, const std::vector<PressureComponent>& components) const {
  SectionForces result;
  const double c = std::cos(motion(2));
  const double s = std::sin(motion(2));
  const Point2 g0 = centre_of_gravity_;
  const Point2 g{g0.y + motion(0), g0.z + motion(1)};
  auto to_earth = [&](Point2 p) {
    const double dy = p.y - g0.y;
    const double dz = p.z - g0.z;
    return Point2{g.y + c * dy - s * dz, g.z + s * dy + c * dz};
  };
  const double rho_g = water_density * gravity;
  // Pressure of the incident wave (dynamic part) at an earth point.
  auto wave_pressure = [&](Point2 p) {
    double sum = 0.0;
    for (const auto& w : components) {
      sum += w.amplitude * std::exp(w.wave_number * p.z) * std::cos(w.phase_now - w.wave_number * p.y * w.sin_heading);
    }
    return rho_g * sum;
  };
  // Streaming Sutherland-Hodgman clip of the closed contour by z < surface, for the area.
  bool have_first = false;
  Point2 first{};
  Point2 previous{};
  double twice_area = 0.0, six_moment_y = 0.0, six_moment_z = 0.0;
  auto emit = [&](Point2 p) {
    if (!have_first) {
      first = p;
      have_first = true;
    } else {
      const double cross = previous.y * p.z - p.y * previous.z;
      twice_area += cross;
      six_moment_y += (previous.y + p.y) * cross;
      six_moment_z += (previous.z + p.z) * cross;
    }
    previous = p;
  };
  const std::size_t n = contour_.size();
  Point2 a = to_earth(contour_[0]);
  double depth_a = surface.elevation_at(a.y) - a.z;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 b = to_earth(contour_[(i + 1) % n]);
    const double depth_b = surface.elevation_at(b.y) - b.z;
    const bool wet_a = depth_a > 0.0;
    const bool wet_b = depth_b > 0.0;
    if (wet_a || wet_b) {
      // Wet piece from p to q of the edge a -> b.
      Point2 p = a;
      Point2 q = b;
      if (!wet_a || !wet_b) {
        const double t = depth_a / (depth_a - depth_b);
        const Point2 cut{a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
        if (wet_a) {
          q = cut;
        } else {
          p = cut;
        }
      }
      if (!wet_a) emit(p);
      emit(q);
      const double length = std::hypot(q.y - p.y, q.z - p.z);
      if (length > 0.0) {
        const double edge = std::hypot(b.y - a.y, b.z - a.z);
        const double ny = (b.z - a.z) / edge;  // outward normal of a counter-clockwise contour
        const double nz = -(b.y - a.y) / edge;
        const Point2 m{0.5 * (p.y + q.y), 0.5 * (p.z + q.z)};
        auto arm = [&](Point2 r) { return (r.y - g.y) * nz - (r.z - g.z) * ny; };
        // Hydrostatic: F = rho g int z n ds (z linear: exact); moment integrand quadratic: Simpson.
        const double mean_z = 0.5 * (p.z + q.z);
        result.hydrostatic(0) += rho_g * mean_z * ny * length;
        result.hydrostatic(1) += rho_g * mean_z * nz * length;
        result.hydrostatic(2) += rho_g * length / 6.0 * (p.z * arm(p) + 4.0 * m.z * arm(m) + q.z * arm(q));
        if (!components.empty()) {
          const double pp = wave_pressure(p);
          const double pm = wave_pressure(m);
          const double pq = wave_pressure(q);
          const double mean_p = (pp + 4.0 * pm + pq) / 6.0;
          result.froude_krylov(0) -= mean_p * ny * length;
          result.froude_krylov(1) -= mean_p * nz * length;
          result.froude_krylov(2) -= length / 6.0 * (pp * arm(p) + 4.0 * pm * arm(m) + pq * arm(q));
        }
        if (i >= deck_start_) result.deck_wet = true;
      }
    }
    a = b;
    depth_a = depth_b;
  }
  if (have_first) {
    const double cross = previous.y * first.z - first.y * previous.z;
    twice_area += cross;
    six_moment_y += (previous.y + first.y) * cross;
    six_moment_z += (previous.z + first.z) * cross;
  }
  result.wetted_area = 0.5 * std::abs(twice_area);
  if (twice_area != 0.0) result.wetted_centroid = {six_moment_y / (3.0 * twice_area), six_moment_z / (3.0 * twice_area)};
  return result;
}

}  // namespace seastrip::timedomain
