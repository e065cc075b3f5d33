#include "seastrip/timedomain/ship_wetted_hull.hpp"

#include <cmath>

#include "seastrip/core/quadrature.hpp"

namespace seastrip::timedomain {

ShipWettedHull::ShipWettedHull(const strip::ShipModel& ship, int panels_per_station)
    : weight_force_(ship.mass().mass * ship.options().gravity),
      centre_of_gravity_(ship.mass().centre_of_gravity),
      water_density_(ship.options().water_density),
      gravity_(ship.options().gravity) {
  const auto& hull = ship.hull();
  std::vector<double> x;
  for (const auto& s : hull.stations()) x.push_back(s.x);
  const auto weights = longitudinal_weights(x);
  hull_station_count_ = x.size();
  for (std::size_t i = 0; i < hull.stations().size(); ++i) {
    const double height = ship.loading().waterline_height(x[i], hull.length());
    std::vector<Point2> outline = hull.closed_contour(i);
    double half_width = 0.0;
    for (auto& p : outline) {
      p.z -= height;  // section coordinates: z = 0 on the still water surface at this station
      half_width = std::max(half_width, std::abs(p.y));
    }
    if (!(half_width > 0.0)) continue;  // a station on the centreline only (a stem) holds no water
    // Rotation centre: the ship's x axis through O, at the midship waterline height.
    const Point2 axis{0.0, ship.loading().draft - height};
    stations_.push_back({i, x[i] - hull.midship_x(), weights[i], half_width, height - ship.loading().draft,
                         WettedSection(outline, axis, panels_per_station)});
  }
}

WettedHullForces ShipWettedHull::forces(const strip::Vector6& eta, const std::vector<IncidentComponent>& components,
                                        bool froude_krylov, std::vector<double>* station_vertical_force) const {
  WettedHullForces out;
  if (station_vertical_force) station_vertical_force->assign(hull_station_count_, 0.0);
  // Per-thread buffer: the hot loop allocates nothing once it has grown to the component count.
  thread_local std::vector<PressureComponent> pressure;
  pressure.resize(components.size());
  static const std::vector<PressureComponent> still_water;
  const double roll = eta(3), pitch = eta(4), yaw = eta(5);
  const double sin_pitch = std::sin(pitch), sin_yaw = std::sin(yaw);
  for (const auto& st : stations_) {
    const double x = st.x + eta(0);
    const Eigen::Vector3d motion{eta(1) + st.x * sin_yaw, eta(2) - st.x * sin_pitch, roll};
    // Free surface across the station through the incident elevations just outside its sides.
    const double y0 = -1.2 * st.half_width, y1 = 1.2 * st.half_width;
    double z0 = 0.0, z1 = 0.0;
    for (std::size_t c = 0; c < components.size(); ++c) {
      const auto& w = components[c];
      const double phase = w.phase_at_origin - w.wave_number * x * w.cos_heading;
      if (w.sin_heading == 0.0) {  // long-crested head or following waves: level across the station
        const double level = w.amplitude * std::cos(phase);
        z0 += level;
        z1 += level;
      } else {
        z0 += w.amplitude * std::cos(phase - w.wave_number * y0 * w.sin_heading);
        z1 += w.amplitude * std::cos(phase - w.wave_number * y1 * w.sin_heading);
      }
      pressure[c] = {w.amplitude, w.wave_number, phase, w.sin_heading};
    }
    const FreeSurfaceLine surface{y0, z0, y1, z1};
    const auto f = st.section.forces(motion, surface, water_density_, gravity_, froude_krylov ? pressure : still_water);
    out.deck_wet |= f.deck_wet;
    if (station_vertical_force) {
      (*station_vertical_force)[st.hull_index] = f.hydrostatic(1) + (froude_krylov ? f.froude_krylov(1) : 0.0);
    }
    const auto add = [&](strip::Vector6& target, const Eigen::Vector3d& section) {
      target(1) += st.weight * section(0);
      target(2) += st.weight * section(1);
      target(3) += st.weight * section(2);
      target(4) -= st.weight * st.x * section(1);
      target(5) += st.weight * st.x * section(0);
    };
    add(out.hydrostatic, f.hydrostatic);
    // A pitched hull's buoyancy moves aft (bow down) by its height times sin(pitch).
    out.hydrostatic(4) -= st.weight * f.hydrostatic(1) * (f.wetted_centroid.z + st.height_above_origin - eta(2)) * sin_pitch;
    if (froude_krylov) add(out.froude_krylov, f.froude_krylov);
  }
  // Weight at G (rolled, then pitched, about O): F3 = -m g, F4 = m g z_G sin(roll) (lateral shift of
  // G), F5 = m g (x_G cos(pitch) + z_G sin(pitch)) (bow-down moment of a weight forward of O).
  const auto& g = centre_of_gravity_;
  out.hydrostatic(2) -= weight_force_;
  out.hydrostatic(3) += weight_force_ * (g.z() * std::sin(roll) - g.y() * std::cos(roll));
  out.hydrostatic(4) += weight_force_ * (g.x() * std::cos(pitch) + g.z() * std::sin(pitch));
  return out;
}

}  // namespace seastrip::timedomain
