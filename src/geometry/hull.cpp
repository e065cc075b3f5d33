#include "seastrip/geometry/hull.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/limits.hpp"

namespace seastrip::geometry {

Hull::Hull(HullInput input)
    : stations_(std::move(input.stations)),
      length_(input.length_between_perpendiculars),
      source_(std::move(input.source)),
      title_(std::move(input.title)) {
  IssueList issues;
  if (!(length_ > 0.0) || !std::isfinite(length_)) {
    issues.add({source_, 0, "Lpp", fmt::format("{}", length_), "the length between perpendiculars must be > 0"});
  }
  if (stations_.size() < 3) {
    issues.add({source_, 0, "stations", std::to_string(stations_.size()), "a hull needs at least 3 stations"});
  }
  if (stations_.size() > limits::stations) {
    issues.add({source_, 0, "stations", std::to_string(stations_.size()), fmt::format("at most {} stations", limits::stations)});
    issues.throw_if_any();
  }
  if (length_ > limits::coordinate) {
    issues.add({source_, 0, "Lpp", fmt::format("{}", length_), fmt::format("must be at most {:g} m", limits::coordinate)});
  }
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    auto& s = stations_[i];
    if (s.label.empty()) s.label = fmt::format("station {}", i + 1);
    const auto where = [&](const std::string& field, const std::string& value, const std::string& rule) {
      issues.add({source_, s.source_line, fmt::format("{} {}", s.label, field), value, rule});
    };
    if (!std::isfinite(s.x)) where("x", fmt::format("{}", s.x), "must be a finite number");
    if (std::abs(s.x) > limits::coordinate) where("x", fmt::format("{}", s.x), fmt::format("must lie within +/-{:g} m", limits::coordinate));
    if (s.offsets.size() > limits::contour_points) {
      where("offsets", std::to_string(s.offsets.size()), fmt::format("at most {} points per station", limits::contour_points));
      continue;
    }
    if (i > 0 && !(s.x > stations_[i - 1].x)) {
      where("x", fmt::format("{:g}", s.x),
            fmt::format("stations must be in order aft to forward with increasing x (previous x = {:g})",
                        stations_[i - 1].x));
    }
    if (s.offsets.size() < 2) where("offsets", std::to_string(s.offsets.size()), "a station needs at least 2 points");
    for (std::size_t j = 0; j < s.offsets.size(); ++j) {
      const Point2 p = s.offsets[j];
      const std::string value = fmt::format("(y {:g}, z {:g})", p.y, p.z);
      if (!std::isfinite(p.y) || !std::isfinite(p.z)) {
        where(fmt::format("point {}", j + 1), value, "coordinates must be finite");
        continue;
      }
      if (std::abs(p.y) > limits::coordinate || std::abs(p.z) > limits::coordinate) {
        where(fmt::format("point {}", j + 1), value, fmt::format("coordinates must lie within +/-{:g} m", limits::coordinate));
        continue;
      }
      if (p.y < 0.0) where(fmt::format("point {}", j + 1), value, "half-breadths must be >= 0");
      if (j > 0 && p.z < s.offsets[j - 1].z) {
        where(fmt::format("point {}", j + 1), value,
              fmt::format("heights above base must not decrease from the keel up (previous z = {:g})",
                          s.offsets[j - 1].z));
      }
    }
  }
  issues.throw_if_any();
}

double Hull::deck_height(std::size_t i) const { return stations_.at(i).offsets.back().z; }

double Hull::max_half_breadth_below(double z) const {
  double best = 0.0;
  for (const auto& s : stations_) {
    for (std::size_t j = 0; j < s.offsets.size(); ++j) {
      const Point2 p = s.offsets[j];
      if (p.z <= z) {
        best = std::max(best, p.y);
      } else {
        if (j > 0) {
          const Point2 q = s.offsets[j - 1];
          const double t = (z - q.z) / (p.z - q.z);
          best = std::max(best, q.y + t * (p.y - q.y));
        }
        break;
      }
    }
  }
  return best;
}

std::optional<Section> Hull::immersed_section(std::size_t i, double waterline_height, double min_depth) const {
  const auto& station = stations_.at(i);
  const auto& o = station.offsets;
  if (o.front().z >= waterline_height - min_depth) return std::nullopt;
  std::vector<Point2> below;  // keel -> waterline, section coordinates
  for (std::size_t j = 0; j < o.size(); ++j) {
    if (o[j].z < waterline_height) {
      below.push_back({o[j].y, o[j].z - waterline_height});
      continue;
    }
    const Point2 q = o[j - 1];
    const double t = (waterline_height - q.z) / (o[j].z - q.z);
    below.push_back({q.y + t * (o[j].y - q.y), 0.0});
    break;
  }
  if (below.back().z != 0.0) below.push_back({below.back().y, 0.0});  // offsets end below the waterline
  if (below.front().y > 0.0) below.insert(below.begin(), Point2{0.0, below.front().z});
  const double waterline_half_breadth = below.back().y;
  const double depth = -below.front().z;
  if (!(waterline_half_breadth > 1e-3 * depth) || waterline_half_breadth < 1e-6) return std::nullopt;
  // Waterline -> keel, without repeated points.
  std::vector<Point2> points;
  const double tolerance = 1e-7 * std::max(depth, waterline_half_breadth);
  for (auto it = below.rbegin(); it != below.rend(); ++it) {
    if (!points.empty() && norm(*it - points.back()) <= tolerance) continue;
    points.push_back(*it);
  }
  if (points.size() < 2) return std::nullopt;
  SectionInput input;
  input.points = std::move(points);
  input.source = fmt::format("{} {}", source_, station.label);
  input.symmetric_half = true;
  Section section(input);
  if (!(section.properties().area > 1e-6 * depth * waterline_half_breadth)) return std::nullopt;
  return section;
}

std::vector<Point2> Hull::closed_contour(std::size_t i) const {
  const auto& o = stations_.at(i).offsets;
  std::vector<Point2> polygon;
  polygon.reserve(2 * o.size());
  for (auto it = o.rbegin(); it != o.rend(); ++it) polygon.push_back({-it->y, it->z});
  for (std::size_t j = (o.front().y == 0.0 ? 1 : 0); j < o.size(); ++j) polygon.push_back(o[j]);
  return polygon;
}

double Hull::deepest_draught(const LoadingCondition& loading) const {
  double deepest = 0.0;
  for (const auto& station : stations_) {
    if (station.offsets.empty()) continue;
    double keel = station.offsets.front().z;
    for (const auto& p : station.offsets) keel = std::min(keel, p.z);
    deepest = std::max(deepest, loading.waterline_height(station.x, length_) - keel);
  }
  return deepest;
}

void Hull::check_loading(const LoadingCondition& loading, const std::string& source) const {
  IssueList issues;
  if (!(loading.draft > 0.0) || !std::isfinite(loading.draft)) {
    issues.add({source, 0, "draft", fmt::format("{}", loading.draft), "the draft must be > 0"});
  }
  if (!std::isfinite(loading.trim)) issues.add({source, 0, "trim", fmt::format("{}", loading.trim), "must be finite"});
  issues.throw_if_any();
  bool any_immersed = false;
  std::vector<std::size_t> flooded;  // one issue for all of them, naming the first
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const double h = loading.waterline_height(stations_[i].x, length_);
    if (h >= deck_height(i)) flooded.push_back(i);
    any_immersed |= h > stations_[i].offsets.front().z;
  }
  if (!flooded.empty()) {
    const std::size_t i = flooded.front();
    const double h = loading.waterline_height(stations_[i].x, length_);
    issues.add({source, 0, "draft", fmt::format("{:g}", loading.draft),
                fmt::format("the waterline ({:.4g} m above base) is at or above the deck of {} ({:.4g} m at x = {:g} m){}; "
                            "reduce the draft or trim, or give offsets up to the deck",
                            h, stations_[i].label, deck_height(i), stations_[i].x,
                            flooded.size() > 1 ? fmt::format(" and of {} more stations", flooded.size() - 1) : "")});
  }
  if (!any_immersed) {
    issues.add({source, 0, "draft", fmt::format("{:g}", loading.draft), "the waterline is below the keel of every station"});
  }
  issues.throw_if_any();
}

ClippedMoments clipped_polygon_moments(const std::vector<Point2>& polygon, double a, double b, double c) {
  ClippedMoments m;
  const std::size_t n = polygon.size();
  if (n < 3) return m;
  bool have_first = false;
  Point2 first{}, previous{};
  const auto emit = [&](Point2 v) {
    if (!have_first) {
      first = previous = v;
      have_first = true;
      return;
    }
    const double cross_term = previous.y * v.z - v.y * previous.z;
    m.area += cross_term;
    m.first_moment_y += (previous.y + v.y) * cross_term;
    m.first_moment_z += (previous.z + v.z) * cross_term;
    previous = v;
  };
  // Sutherland-Hodgman against one half-plane, streaming the output vertices.
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 p = polygon[k];
    const Point2 q = polygon[(k + 1) % n];
    const double fp = a * p.y + b * p.z + c;
    const double fq = a * q.y + b * q.z + c;
    const bool p_in = fp < 0.0;
    const bool q_in = fq < 0.0;
    if (p_in != q_in) {
      const double t = fp / (fp - fq);
      emit({p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)});
    }
    if (q_in) emit(q);
  }
  if (!have_first) return m;
  emit(first);
  m.area *= 0.5;
  m.first_moment_y /= 6.0;
  m.first_moment_z /= 6.0;
  return m;
}

Hull Hull::wigley(double length, double beam, double draft, double alpha, double depth, int stations, int points) {
  IssueList issues;
  const auto positive = [&](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) issues.add({"Wigley hull", 0, field, fmt::format("{}", v), "must be > 0"});
  };
  positive("length", length);
  positive("beam", beam);
  positive("draft", draft);
  if (!(depth > draft)) issues.add({"Wigley hull", 0, "depth", fmt::format("{}", depth), "must exceed the draft"});
  if (!(alpha >= 0.0 && alpha <= 1.0)) issues.add({"Wigley hull", 0, "alpha", fmt::format("{}", alpha), "must be in [0, 1]"});
  if (stations < 5 || static_cast<std::size_t>(stations) > limits::stations) {
    issues.add({"Wigley hull", 0, "stations", std::to_string(stations), fmt::format("must be in [5, {}]", limits::stations)});
  }
  if (points < 5 || static_cast<std::size_t>(points) > limits::contour_points) {
    issues.add({"Wigley hull", 0, "points", std::to_string(points), fmt::format("must be in [5, {}]", limits::contour_points)});
  }
  if (length > limits::coordinate || beam > limits::coordinate || depth > limits::coordinate) {
    issues.add({"Wigley hull", 0, "length", fmt::format("{}", length), fmt::format("dimensions must be at most {:g} m", limits::coordinate)});
  }
  issues.throw_if_any();
  HullInput input;
  input.source = fmt::format("Wigley hull L {:g} B {:g} d {:g} alpha {:g}", length, beam, draft, alpha);
  input.title = input.source;
  input.length_between_perpendiculars = length;
  for (int i = 0; i < stations; ++i) {
    HullStation station;
    const double xi = -std::cos(pi * i / (stations - 1));  // 2 x / L from midship, cosine-spaced
    station.x = 0.5 * length * (1.0 + xi);
    station.label = fmt::format("station {}", i);
    const double longitudinal = 1.0 - xi * xi;
    for (int j = 0; j < points; ++j) {
      const double zeta = -std::cos(0.5 * pi * j / (points - 1));  // -1 keel ... 0 waterline
      const double z2 = zeta * zeta;
      const double eta = (1.0 - z2) * longitudinal * (1.0 + 0.2 * xi * xi) +
                         alpha * z2 * (1.0 - std::pow(z2, 4)) * std::pow(longitudinal, 4);
      station.offsets.push_back({std::max(0.0, 0.5 * beam * eta), draft * (1.0 + zeta)});
    }
    station.offsets.back().z = draft;
    station.offsets.push_back({station.offsets.back().y, depth});
    input.stations.push_back(std::move(station));
  }
  return Hull(std::move(input));
}

Hull Hull::wigley_model(const std::string& model, int stations, int points) {
  // Journee (1992) Report 909: L = 3 m, d = 0.1875 m; B = 0.3 (I, III) or 0.6 (II, IV).
  double beam = 0.0;
  double alpha = 0.0;
  if (model == "I") { beam = 0.3; alpha = 1.0; }
  else if (model == "II") { beam = 0.6; alpha = 1.0; }
  else if (model == "III") { beam = 0.3; alpha = 0.0; }
  else if (model == "IV") { beam = 0.6; alpha = 0.0; }
  else throw InputError({{"Wigley hull", 0, "model", model, "must be one of I, II, III, IV (Journee 1992)"}});
  constexpr double draft = 0.1875;
  Hull hull = wigley(3.0, beam, draft, alpha, 1.5 * draft, stations, points);
  hull.source_ = hull.title_ = fmt::format("Wigley {} (Journee 1992)", model);
  return hull;
}

Hull Hull::box_barge(double length, double beam, double depth, double bilge_radius, int stations) {
  IssueList issues;
  if (!(length > 0.0)) issues.add({"box barge", 0, "length", fmt::format("{}", length), "must be > 0"});
  if (!(beam > 0.0)) issues.add({"box barge", 0, "beam", fmt::format("{}", beam), "must be > 0"});
  if (!(depth > 0.0)) issues.add({"box barge", 0, "depth", fmt::format("{}", depth), "must be > 0"});
  if (!(bilge_radius >= 0.0 && bilge_radius < 0.5 * beam && bilge_radius < depth)) {
    issues.add({"box barge", 0, "bilge_radius", fmt::format("{}", bilge_radius), "must be >= 0 and below B/2 and the depth"});
  }
  if (stations < 3 || static_cast<std::size_t>(stations) > limits::stations) {
    issues.add({"box barge", 0, "stations", std::to_string(stations), fmt::format("must be in [3, {}]", limits::stations)});
  }
  if (length > limits::coordinate || beam > limits::coordinate || depth > limits::coordinate) {
    issues.add({"box barge", 0, "length", fmt::format("{}", length), fmt::format("dimensions must be at most {:g} m", limits::coordinate)});
  }
  issues.throw_if_any();
  HullInput input;
  input.source = input.title = fmt::format("box barge L {:g} B {:g} D {:g} R {:g}", length, beam, depth, bilge_radius);
  input.length_between_perpendiculars = length;
  std::vector<Point2> offsets{{0.0, 0.0}};
  const double half = 0.5 * beam;
  if (bilge_radius > 0.0) {
    constexpr int arc = 16;
    for (int k = 0; k <= arc; ++k) {
      const double angle = 0.5 * pi * k / arc;  // 0 at the bottom, pi/2 at the side
      offsets.push_back({half - bilge_radius + bilge_radius * std::sin(angle), bilge_radius * (1.0 - std::cos(angle))});
    }
  } else {
    offsets.push_back({half, 0.0});
  }
  offsets.push_back({half, depth});
  for (int i = 0; i < stations; ++i) {
    HullStation station;
    station.x = length * i / (stations - 1);
    station.label = fmt::format("station {}", i);
    station.offsets = offsets;
    input.stations.push_back(std::move(station));
  }
  return Hull(std::move(input));
}

void extend_to_deck(HullInput& hull, double deck_height) {
  for (auto& station : hull.stations) {
    if (station.offsets.empty() || !(station.offsets.back().z < deck_height)) continue;
    station.offsets.push_back({station.offsets.back().y, deck_height});
  }
}

}  // namespace seastrip::geometry
