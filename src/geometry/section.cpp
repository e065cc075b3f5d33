#include "seastrip/geometry/section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/limits.hpp"

namespace seastrip::geometry {
namespace {

std::string format_point(Point2 p) { return fmt::format("({:g}, {:g})", p.y, p.z); }

// Do the closed segments a1-a2 and b1-b2 intersect (including touching)?
bool segments_intersect(Point2 a1, Point2 a2, Point2 b1, Point2 b2) {
  const auto orientation = [](Point2 p, Point2 q, Point2 r) { return cross(q - p, r - p); };
  const double d1 = orientation(b1, b2, a1);
  const double d2 = orientation(b1, b2, a2);
  const double d3 = orientation(a1, a2, b1);
  const double d4 = orientation(a1, a2, b2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto on_segment = [](Point2 p, Point2 q, Point2 r) {  // r on segment pq, given collinear
    return std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y) && std::min(p.z, q.z) <= r.z &&
           r.z <= std::max(p.z, q.z);
  };
  if (d1 == 0 && on_segment(b1, b2, a1)) return true;
  if (d2 == 0 && on_segment(b1, b2, a2)) return true;
  if (d3 == 0 && on_segment(a1, a2, b1)) return true;
  if (d4 == 0 && on_segment(a1, a2, b2)) return true;
  return false;
}

// Turning angle [rad] at vertex b between segments a->b and b->c, in [0, pi].
double turning_angle(Point2 a, Point2 b, Point2 c) {
  const Point2 u = b - a;
  const Point2 v = c - b;
  return std::abs(std::atan2(cross(u, v), dot(u, v)));
}

}  // namespace

Panel make_panel(Point2 start, Point2 end) {
  Panel panel;
  panel.start = start;
  panel.end = end;
  panel.midpoint = 0.5 * (start + end);
  panel.length = norm(end - start);
  const Point2 tangent = (1.0 / panel.length) * (end - start);
  // Contour order runs starboard WL -> keel -> port WL (anticlockwise with the waterline closing
  // it); the fluid lies to the right of the direction of travel: n = (t_z, -t_y).
  panel.normal = {tangent.z, -tangent.y};
  return panel;
}

Section::Section(const SectionInput& input) : symmetric_(input.symmetric_half), source_(input.source) {
  IssueList issues;
  const auto& raw = input.points;
  const auto line_of = [&](std::size_t i) {
    return i < input.source_lines.size() ? input.source_lines[i] : 0;
  };
  const auto point_field = [&](std::size_t i) {
    return input.source_lines.empty() ? fmt::format("point {}", i + 1) : std::string("y,z");
  };
  const auto add = [&](std::size_t i, Point2 p, std::string rule) {
    issues.add({input.source, line_of(i), point_field(i), format_point(p), std::move(rule)});
  };
  const std::size_t minimum = symmetric_ ? 2 : 3;
  if (raw.size() < minimum) {
    issues.add({input.source, 0, "points", std::to_string(raw.size()),
                fmt::format("a {} needs at least {} points", symmetric_ ? "half-section" : "full contour",
                            minimum)});
    issues.throw_if_any();
  }
  if (raw.size() > limits::contour_points) {
    issues.add({input.source, 0, "points", std::to_string(raw.size()), fmt::format("at most {} points", limits::contour_points)});
    issues.throw_if_any();
  }
  bool finite = true;
  double scale = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!std::isfinite(raw[i].y) || !std::isfinite(raw[i].z)) {
      add(i, raw[i], "coordinates must be finite numbers (NaN or infinity found)");
      finite = false;
    } else if (std::abs(raw[i].y) > limits::coordinate || std::abs(raw[i].z) > limits::coordinate) {
      add(i, raw[i], fmt::format("coordinates must lie within +/-{:g} m (metres, not millimetres?)", limits::coordinate));
      finite = false;
    } else {
      scale = std::max({scale, std::abs(raw[i].y), std::abs(raw[i].z)});
    }
  }
  issues.throw_if_any();
  if (!finite || scale == 0.0) {
    issues.add({input.source, 0, "points", "", "all points are at the origin"});
    issues.throw_if_any();
  }
  const double tolerance = 1e-9 * scale;

  std::vector<Point2> points = raw;
  if (symmetric_) {
    // Half-breadths may be given with y >= 0 (port side): mirror them to starboard.
    bool any_positive = false;
    bool any_negative = false;
    for (const auto& p : points) {
      any_positive |= p.y > tolerance;
      any_negative |= p.y < -tolerance;
    }
    if (any_positive && any_negative) {
      issues.add({input.source, 0, "y", "", "a half-section must lie on one side of the "
                                            "centreline (all y >= 0 or all y <= 0); give a full "
                                            "contour (no --symmetric) for an asymmetric section"});
      issues.throw_if_any();
    }
    if (any_positive) {
      for (auto& p : points) p.y = -p.y;
    }
  }
  // Snap values within round-off of the waterline / centreline.
  for (auto& p : points) {
    if (std::abs(p.z) <= tolerance) p.z = 0.0;
    if (symmetric_ && std::abs(p.y) <= tolerance) p.y = 0.0;
  }

  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].z > 0.0) {
      add(i, raw[i], "points must lie on or below the waterline (z <= 0); cut the section at "
                     "the waterline");
    }
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (norm(points[i] - points[i - 1]) <= tolerance) {
      add(i, raw[i], fmt::format("duplicate of the previous point {}; remove it", format_point(raw[i - 1])));
    }
  }

  const Point2 first = points.front();
  const Point2 last = points.back();
  if (symmetric_) {
    const bool starts_on_waterline = first.z == 0.0;
    const bool ends_on_centreline = last.y == 0.0;
    if (!starts_on_waterline && first.y == 0.0 && last.z == 0.0) {
      add(0, raw.front(), "wrong ordering: a half-section runs from the waterline point down to "
                          "the keel on the centreline; reverse the order of the points");
    } else {
      if (!starts_on_waterline) {
        add(0, raw.front(), "the half-section must start on the waterline (z = 0)");
      }
      if (!ends_on_centreline) {
        add(points.size() - 1, raw.back(), "the half-section must end on the centreline (y = 0)");
      }
    }
    if (first.y == 0.0 && starts_on_waterline) {
      add(0, raw.front(), "the waterline point lies on the centreline: the section has zero "
                          "waterline beam");
    }
    for (std::size_t i = 1; i + 1 < points.size(); ++i) {
      if (points[i].y == 0.0) add(i, raw[i], "only the last (keel) point may lie on the centreline");
    }
  } else {
    if (first.z != 0.0) add(0, raw.front(), "the contour must start on the waterline (z = 0)");
    if (last.z != 0.0) {
      add(points.size() - 1, raw.back(), "the contour must end on the waterline (z = 0)");
    }
    if (first.z == 0.0 && last.z == 0.0 && first.y >= last.y) {
      add(0, raw.front(), "wrong ordering: a full contour runs from the starboard waterline "
                          "(smaller y) through the keel to the port waterline (larger y); reverse "
                          "the order of the points");
    }
  }
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    if (points[i].z == 0.0) {
      add(i, raw[i], "only the end points may lie on the waterline: the section must pierce the "
                     "free surface exactly twice (one hull)");
    }
  }
  issues.throw_if_any();

  // Self-intersection: every pair of non-adjacent segments; for half-sections the mirrored half
  // is implied, which the one-side and centreline rules above already guard.
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    for (std::size_t j = i + 2; j + 1 < points.size(); ++j) {
      if (segments_intersect(points[i], points[i + 1], points[j], points[j + 1])) {
        add(j, raw[j], fmt::format("the contour intersects itself: segment {}-{} crosses segment "
                                   "{}-{}",
                                   i + 1, i + 2, j + 1, j + 2));
      }
    }
  }
  issues.throw_if_any();

  points_ = std::move(points);
  const auto props = properties();
  if (!(props.area > 0.0)) {
    issues.add({input.source, 0, "points", "", "the contour encloses no area below the waterline "
                                               "(check the ordering of the points)"});
    issues.throw_if_any();
  }
}

std::vector<Point2> Section::full_contour() const {
  if (!symmetric_) return points_;
  std::vector<Point2> contour = points_;
  for (auto it = points_.rbegin() + 1; it != points_.rend(); ++it) contour.push_back({-it->y, it->z});
  return contour;
}

SectionProperties Section::properties() const {
  const auto contour = full_contour();
  // Shoelace over the contour closed by the waterline (last -> first along z = 0).
  double twice_area = 0.0;
  double moment_y = 0.0;  // integral of y dA times 6
  double moment_z = 0.0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const Point2 a = contour[i];
    const Point2 b = contour[(i + 1) % contour.size()];
    const double c = cross(a, b);
    twice_area += c;
    moment_y += (a.y + b.y) * c;
    moment_z += (a.z + b.z) * c;
  }
  SectionProperties props;
  props.area = 0.5 * twice_area;
  props.centroid_y = props.area != 0.0 ? moment_y / (3.0 * twice_area) : 0.0;
  props.centroid_z = props.area != 0.0 ? moment_z / (3.0 * twice_area) : 0.0;
  if (symmetric_) props.centroid_y = 0.0;
  props.starboard_waterline_y = contour.front().y;
  props.port_waterline_y = contour.back().y;
  props.waterline_beam = props.port_waterline_y - props.starboard_waterline_y;
  double lowest = 0.0;
  for (const auto& p : contour) lowest = std::min(lowest, p.z);
  props.draft = -lowest;
  props.area_coefficient = props.area / (props.waterline_beam * props.draft);
  return props;
}

std::vector<Panel> Section::panels(const PanellingOptions& options) const {
  const int count = options.panel_count > 0
                        ? options.panel_count
                        : (symmetric_ ? default_half_section_panels : default_full_contour_panels);
  const double corner_angle = options.corner_angle_deg * pi / 180.0;
  const double refinement = std::clamp(options.refinement, 0.0, 0.9);

  // Break the polyline into smooth pieces at corners.
  std::vector<std::size_t> breaks{0};
  for (std::size_t i = 1; i + 1 < points_.size(); ++i) {
    if (turning_angle(points_[i - 1], points_[i], points_[i + 1]) > corner_angle) breaks.push_back(i);
  }
  breaks.push_back(points_.size() - 1);

  std::vector<double> cumulative(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    cumulative[i] = cumulative[i - 1] + norm(points_[i] - points_[i - 1]);
  }
  const double total = cumulative.back();
  const std::size_t pieces = breaks.size() - 1;
  const int multiple = std::max(1, options.allocation_multiple);
  const int panels_total = std::max(count / multiple, static_cast<int>(pieces));

  // Panels per piece in proportion to length (largest remainder), at least one each.
  std::vector<int> per_piece(pieces, 1);
  {
    const int spare = panels_total - static_cast<int>(pieces);
    std::vector<double> share(pieces);
    int assigned = 0;
    for (std::size_t k = 0; k < pieces; ++k) {
      share[k] = spare * (cumulative[breaks[k + 1]] - cumulative[breaks[k]]) / total;
      const int whole = static_cast<int>(std::floor(share[k]));
      per_piece[k] += whole;
      assigned += whole;
      share[k] -= whole;
    }
    std::vector<std::size_t> order(pieces);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return share[a] > share[b]; });
    for (int k = 0; k < spare - assigned; ++k) ++per_piece[order[static_cast<std::size_t>(k)]];
    for (auto& n : per_piece) n *= multiple;
  }

  const auto point_at = [&](double arc) {  // point at arc length `arc` along the polyline
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), arc);
    std::size_t i = static_cast<std::size_t>(std::distance(cumulative.begin(), it));
    i = std::clamp<std::size_t>(i, 1, points_.size() - 1);
    const double segment = cumulative[i] - cumulative[i - 1];
    const double t = segment > 0.0 ? (arc - cumulative[i - 1]) / segment : 0.0;
    return points_[i - 1] + t * (points_[i] - points_[i - 1]);
  };

  // Curvature at each vertex (turning angle over the mean adjacent segment length); panels are
  // spaced uniformly in the weighted arc length  dW = (1 + |kappa| L_piece / pi) ds, so a tight
  // bilge gets proportionally more panels while a circle stays uniform.
  std::vector<double> vertex_curvature(points_.size(), 0.0);
  for (std::size_t i = 1; i + 1 < points_.size(); ++i) {
    const double mean_length = 0.5 * (cumulative[i + 1] - cumulative[i - 1]);
    vertex_curvature[i] = turning_angle(points_[i - 1], points_[i], points_[i + 1]) / mean_length;
  }

  std::vector<Point2> nodes{points_.front()};
  for (std::size_t k = 0; k < pieces; ++k) {
    const std::size_t first = breaks[k];
    const std::size_t last = breaks[k + 1];
    const double piece_length = cumulative[last] - cumulative[first];
    // Weighted length at each vertex of the piece (corner vertices contribute no curvature).
    std::vector<double> weighted{0.0};
    for (std::size_t i = first; i < last; ++i) {
      // Mean curvature of the segment's interior end vertices.
      double curvature_sum = 0.0;
      int interior_ends = 0;
      if (i != first) curvature_sum += vertex_curvature[i], ++interior_ends;
      if (i + 1 != last) curvature_sum += vertex_curvature[i + 1], ++interior_ends;
      const double curvature = interior_ends > 0 ? curvature_sum / interior_ends : 0.0;
      const double weight = 1.0 + curvature * piece_length / pi;
      weighted.push_back(weighted.back() + weight * (cumulative[i + 1] - cumulative[i]));
    }
    const int n = per_piece[k];
    for (int j = 1; j < n; ++j) {
      // Grading u - c sin(2 pi u)/(2 pi): end panels (1 - c) times the mean size.
      const double u = static_cast<double>(j) / n;
      const double graded = u - refinement * std::sin(2.0 * pi * u) / (2.0 * pi);
      const double target = graded * weighted.back();
      const auto it = std::upper_bound(weighted.begin(), weighted.end(), target);
      std::size_t segment = static_cast<std::size_t>(std::distance(weighted.begin(), it));
      segment = std::clamp<std::size_t>(segment, 1, weighted.size() - 1);
      const double fraction = (target - weighted[segment - 1]) / (weighted[segment] - weighted[segment - 1]);
      const std::size_t i = first + segment - 1;
      nodes.push_back(point_at(cumulative[i] + fraction * (cumulative[i + 1] - cumulative[i])));
    }
    nodes.push_back(points_[last]);
  }

  std::vector<Panel> result;
  result.reserve(nodes.size() - 1);
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) result.push_back(make_panel(nodes[i], nodes[i + 1]));
  return result;
}

Section Section::semicircle(double radius, int points) {
  SectionInput input;
  input.symmetric_half = true;
  input.source = fmt::format("semicircle R={:g} m", radius);
  for (int i = 0; i < points; ++i) {
    const double angle = 0.5 * pi * i / (points - 1);  // 0 at the waterline, pi/2 at the keel
    input.points.push_back({-radius * std::cos(angle), -radius * std::sin(angle)});
  }
  input.points.front().z = 0.0;
  input.points.back().y = 0.0;
  return Section(input);
}

Section Section::lewis_coefficients(double beam, double a1, double a3, int points) {
  SectionInput input;
  input.symmetric_half = true;
  input.source = fmt::format("Lewis form B={:g} m a1={:g} a3={:g}", beam, a1, a3);
  const double scale = beam / (2.0 * (1.0 + a1 + a3));
  for (int i = 0; i < points; ++i) {
    const double t = 0.5 * pi * (1.0 - static_cast<double>(i) / (points - 1));  // WL -> keel
    input.points.push_back({-scale * ((1.0 + a1) * std::sin(t) - a3 * std::sin(3.0 * t)),
                            -scale * ((1.0 - a1) * std::cos(t) + a3 * std::cos(3.0 * t))});
  }
  input.points.front().z = 0.0;
  input.points.back().y = 0.0;
  return Section(input);
}

bool lewis_coefficients_from_ratios(double beam_over_twice_draft, double area_coefficient,
                                    double& a1, double& a3) {
  const double h = beam_over_twice_draft;
  const double ratio = (h - 1.0) / (h + 1.0);
  const double c1 = (3.0 + 4.0 * area_coefficient / pi) +
                    (1.0 - 4.0 * area_coefficient / pi) * ratio * ratio;
  const double discriminant = 9.0 - 2.0 * c1;
  if (!(discriminant >= 0.0) || c1 == 0.0) return false;
  a3 = (-c1 + 3.0 + std::sqrt(discriminant)) / c1;
  a1 = (1.0 + a3) * ratio;
  return std::isfinite(a1) && std::isfinite(a3);
}

Section Section::lewis(double beam, double draft, double area_coefficient, int points) {
  double a1 = 0.0;
  double a3 = 0.0;
  if (!lewis_coefficients_from_ratios(beam / (2.0 * draft), area_coefficient, a1, a3)) {
    throw InputError({{"Lewis form", 0, "area_coefficient", fmt::format("{:g}", area_coefficient),
                       fmt::format("no Lewis form exists for B/T = {:g} with this area "
                                   "coefficient",
                                   beam / draft)}});
  }
  return lewis_coefficients(beam, a1, a3, points);
}

Section Section::rectangle(double beam, double draft) {
  SectionInput input;
  input.symmetric_half = true;
  input.source = fmt::format("rectangle B={:g} m T={:g} m", beam, draft);
  input.points = {{-0.5 * beam, 0.0}, {-0.5 * beam, -draft}, {0.0, -draft}};
  return Section(input);
}

Section Section::rounded_rectangle(double beam, double draft, double bilge_radius, int arc_points) {
  if (!(bilge_radius > 0.0)) return rectangle(beam, draft);
  if (!(bilge_radius <= std::min(0.5 * beam, draft)) || arc_points < 2) {
    throw InputError({{"rounded rectangle", 0, "bilge_radius", fmt::format("{:g}", bilge_radius),
                       fmt::format("must be in (0, min(B/2, T)] = (0, {:g}] m with at least 2 arc points",
                                   std::min(0.5 * beam, draft))}});
  }
  SectionInput input;
  input.symmetric_half = true;
  input.source = fmt::format("rectangle B={:g} m T={:g} m with bilge radius {:g} m", beam, draft, bilge_radius);
  const Point2 centre{-0.5 * beam + bilge_radius, -draft + bilge_radius};
  input.points.push_back({-0.5 * beam, 0.0});
  for (int i = 0; i <= arc_points; ++i) {  // quarter circle from the side to the bottom
    const double angle = pi + 0.5 * pi * i / arc_points;
    const Point2 p{centre.y + bilge_radius * std::cos(angle), centre.z + bilge_radius * std::sin(angle)};
    if (i == 0 && std::abs(p.z) < 1e-15) continue;  // the bilge reaches the waterline
    input.points.push_back(p);
  }
  if (input.points.back().y < 0.0) input.points.push_back({0.0, -draft});
  return Section(input);
}

}  // namespace seastrip::geometry
