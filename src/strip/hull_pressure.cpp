#include "seastrip/strip/hull_pressure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "seastrip/core/error.hpp"

namespace seastrip::strip {
namespace {

using complex = std::complex<double>;
constexpr complex imaginary_unit{0.0, 1.0};

// Arc length [m] along a station's full hull panels (starboard waterline -> keel -> port
// waterline): at each panel's start, and the total at the end.
std::vector<double> panel_start_arcs(const std::vector<geometry::Panel>& panels) {
  std::vector<double> arcs{0.0};
  for (const auto& panel : panels) arcs.push_back(arcs.back() + panel.length);
  return arcs;
}

// Arc length at the keel: where the contour crosses the centreline y = 0 from starboard to port
// (the lowest panel midpoint if it never does).
double keel_arc(const std::vector<geometry::Panel>& panels, const std::vector<double>& arcs) {
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto& p = panels[k];
    if (p.start.y <= 0.0 && p.end.y >= 0.0 && p.end.y > p.start.y) return arcs[k] + p.length * (-p.start.y) / (p.end.y - p.start.y);
  }
  std::size_t lowest = 0;
  for (std::size_t k = 1; k < panels.size(); ++k) {
    if (panels[k].midpoint.z < panels[lowest].midpoint.z) lowest = k;
  }
  return arcs[lowest] + 0.5 * panels[lowest].length;
}

// The point of the panel polyline at arc length `arc` (section frame).
Point2 point_at_arc(const std::vector<geometry::Panel>& panels, const std::vector<double>& arcs, double arc) {
  const auto k = static_cast<std::size_t>(std::clamp<long>(std::upper_bound(arcs.begin(), arcs.end(), arc) - arcs.begin() - 1, 0,
                                                           static_cast<long>(panels.size()) - 1));
  const double t = std::clamp((arc - arcs[k]) / panels[k].length, 0.0, 1.0);
  return {panels[k].start.y + t * (panels[k].end.y - panels[k].start.y), panels[k].start.z + t * (panels[k].end.z - panels[k].start.z)};
}

// The nearest point of the panel polyline to q: (arc, distance).
std::pair<double, double> nearest_arc(const std::vector<geometry::Panel>& panels, const std::vector<double>& arcs, Point2 q) {
  double best_arc = 0.0, best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Point2 d = panels[k].end - panels[k].start;
    const Point2 r = q - panels[k].start;
    const double t = std::clamp((r.y * d.y + r.z * d.z) / (d.y * d.y + d.z * d.z), 0.0, 1.0);
    const double distance = std::hypot(r.y - t * d.y, r.z - t * d.z);
    if (distance < best) {
      best = distance;
      best_arc = arcs[k] + t * panels[k].length;
    }
  }
  return {best_arc, best};
}

std::size_t nearest_station(const ShipModel& ship, double x) {
  const auto& stations = ship.stations();
  std::size_t best = 0;
  for (std::size_t s = 1; s < stations.size(); ++s) {
    if (std::abs(stations[s].x - x) < std::abs(stations[best].x - x)) best = s;
  }
  return best;
}

// Places one point on its station, or adds the reason it cannot be placed to `issues`.
std::optional<PressurePointLocation> locate(const ShipModel& ship, const PressurePoint& point, const std::string& source,
                                            const std::string& key, IssueList& issues) {
  const bool by_girth = point.girth.has_value();
  const bool by_position = point.y.has_value() && point.z.has_value();
  const bool any_position = point.y.has_value() || point.z.has_value();
  if (by_girth == any_position || (any_position && !by_position)) {
    issues.add({source, 0, key, point.name, "give either girth, or y and z"});
    return std::nullopt;
  }
  if (!std::isfinite(point.x)) {
    issues.add({source, 0, key + ".x", fmt::format("{}", point.x), "must be finite"});
    return std::nullopt;
  }
  PressurePointLocation location;
  location.station = nearest_station(ship, point.x);
  const auto& station = ship.stations()[location.station];
  location.station_x = station.x;
  const auto& panels = station.solver->full_hull_panels();
  const auto arcs = panel_start_arcs(panels);
  if (by_girth) {
    const double keel = keel_arc(panels, arcs);
    location.arc = keel + *point.girth;
    if (!std::isfinite(*point.girth) || location.arc < 0.0 || location.arc > arcs.back()) {
      issues.add({source, 0, key + ".girth", fmt::format("{:g}", *point.girth),
                  fmt::format("the immersed girth of the station at x = {:.4g} m runs from {:.4g} m (starboard waterline) to "
                              "{:.4g} m (port waterline) about the keel; the linear pressure holds below the waterline only",
                              station.x, -keel, arcs.back() - keel)});
      return std::nullopt;
    }
  } else {
    const auto [arc, distance] = nearest_arc(panels, arcs, {*point.y, *point.z - station.waterline_z});
    const double tolerance = pressure_point_tolerance * arcs.back();
    if (!(distance <= tolerance)) {
      issues.add({source, 0, key + ".y, z", fmt::format("({:g}, {:g})", *point.y, *point.z),
                  fmt::format("is {:.3g} m from the immersed hull of the station at x = {:.4g} m (tolerance {:.3g} m, {:g} of its "
                              "girth); give a point on the hull below the waterline",
                              distance, station.x, tolerance, pressure_point_tolerance)});
      return std::nullopt;
    }
    location.arc = arc;
    location.distance = distance;
  }
  const Point2 on_hull = point_at_arc(panels, arcs, location.arc);
  location.y = on_hull.y;
  location.z = on_hull.z + station.waterline_z;
  return location;
}

// The hydrostatic pressure change -rho g (eta3 + y eta4 - x eta5) of a hull point at (x, y) that
// moves up by its vertical displacement with the motions of O (strip/hull_pressure.hpp).
complex hydrostatic_change(const ShipModel& ship, const Vector6c& motions, double x, double y) {
  return -ship.options().water_density * ship.options().gravity * (motions(2) + y * motions(3) - x * motions(4));
}

// Arc length [m] of each panel's midpoint along the panel polyline.
std::vector<double> midpoint_arcs(const std::vector<geometry::Panel>& panels) {
  std::vector<double> mid(panels.size());
  double arc = 0.0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    mid[k] = arc + 0.5 * panels[k].length;
    arc += panels[k].length;
  }
  return mid;
}

// The station's pressures of one condition in the ship's terms (strip/hull_pressure.hpp): the
// incident phase at the station, the overtaking waves' conjugation (as the forces,
// strip/seakeeping.cpp), the radiation by the section motions s = (P - U/(i omega_e) P') eta and
// the hydrostatic change -rho g (eta3 + y eta4 - x eta5).
std::vector<PressureComponents> ship_frame_pressures(const ShipModel& ship, const StripStation& station, const ConditionResult& r,
                                                     const SectionPressures& sums) {
  const double omega_e = r.encounter_frequency;
  const bool overtaking = omega_e < 0.0;
  const double beta = r.condition.heading_deg * pi / 180.0;
  const complex phase = std::polar(1.0, -r.wave_number * station.x * std::cos(beta));
  const Eigen::Vector3cd section_motion = (section_motion_map(station.x).cast<complex>() -
                                           (r.condition.speed / (imaginary_unit * omega_e)) * section_motion_slope().cast<complex>()) *
                                          r.motions;
  const auto& panels = station.solver->full_hull_panels();
  std::vector<PressureComponents> out(panels.size());
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    auto& p = out[k];
    p.incident = phase * (overtaking ? std::conj(sums.incident(i)) : sums.incident(i));
    p.diffraction = phase * (overtaking ? -std::conj(sums.diffraction(i)) : sums.diffraction(i));
    const Eigen::RowVector3cd radiation = overtaking ? Eigen::RowVector3cd(sums.radiation.row(i).conjugate()) : Eigen::RowVector3cd(sums.radiation.row(i));
    p.radiation = radiation * section_motion;
    p.hydrostatic = hydrostatic_change(ship, r.motions, station.x, panels[k].midpoint.y);
  }
  return out;
}

// Linear interpolation in arc length between the panel midpoints either side of `at.arc` (the
// pressure, -rho d(phi)/dt, is continuous along the hull); the hydrostatic part exactly at y.
PressureComponents pressure_at(const ShipModel& ship, const std::vector<double>& mid, const std::vector<PressureComponents>& values,
                               const PressurePointLocation& at, const ConditionResult& r) {
  const auto upper = static_cast<std::size_t>(std::upper_bound(mid.begin(), mid.end(), at.arc) - mid.begin());
  const std::size_t k0 = upper == 0 ? 0 : std::min(upper - 1, mid.size() - 1);
  const std::size_t k1 = std::min(k0 + 1, mid.size() - 1);
  const double t = k1 == k0 ? 0.0 : std::clamp((at.arc - mid[k0]) / (mid[k1] - mid[k0]), 0.0, 1.0);
  PressureComponents p;
  p.incident = (1.0 - t) * values[k0].incident + t * values[k1].incident;
  p.diffraction = (1.0 - t) * values[k0].diffraction + t * values[k1].diffraction;
  p.radiation = (1.0 - t) * values[k0].radiation + t * values[k1].radiation;
  p.hydrostatic = hydrostatic_change(ship, r.motions, at.station_x, at.y);
  return p;
}

}  // namespace

std::vector<PressurePointLocation> locate_pressure_points(const ShipModel& ship, const std::vector<PressurePoint>& points,
                                                          const std::string& source) {
  IssueList issues;
  std::vector<PressurePointLocation> out;
  if (!points.empty() && ship.stations().empty()) issues.add({source, 0, "pressure_points", "", "the ship has no immersed station"});
  for (std::size_t i = 0; i < points.size() && !ship.stations().empty(); ++i) {
    const auto located = locate(ship, points[i], source, fmt::format("pressure_points[{}]", i + 1), issues);
    if (located) out.push_back(*located);
  }
  issues.throw_if_any();
  return out;
}

std::vector<ConditionPressures> hull_pressure_transfer(const ShipModel& ship, const std::vector<ConditionResult>& results,
                                                       const std::vector<PressurePointLocation>& points, bool all_panels) {
  const auto& stations = ship.stations();
  std::vector<ConditionPressures> out(results.size());
  for (std::size_t c = 0; c < results.size(); ++c) {
    const auto& r = results[c];
    if (!r.valid) continue;
    if (r.section_hull_pressures.size() != stations.size()) {
      throw std::invalid_argument("hull_pressure_transfer: the results have no section hull pressures of this ship "
                                  "(solve them with SectionOutputs::hull_pressures)");
    }
    out[c].points.resize(points.size());
    if (all_panels) out[c].panels.resize(stations.size());
    for (std::size_t s = 0; s < stations.size(); ++s) {
      auto values = ship_frame_pressures(ship, stations[s], r, r.section_hull_pressures[s]);
      const auto mid = midpoint_arcs(stations[s].solver->full_hull_panels());
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].station == s) out[c].points[i] = pressure_at(ship, mid, values, points[i], r);
      }
      if (all_panels) out[c].panels[s] = std::move(values);
    }
  }
  return out;
}

}  // namespace seastrip::strip
