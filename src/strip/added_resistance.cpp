// Gerritsma & Beukelman's (1972) radiated-energy added resistance (strip/added_resistance.hpp).
#include "seastrip/strip/added_resistance.hpp"

#include <boost/math/special_functions/bessel.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace seastrip::strip {

using complex = std::complex<double>;

double added_resistance_gerritsma_beukelman(const ShipModel& ship, const ConditionResult& r) {
  const auto& stations = ship.stations();
  if (!r.valid || stations.size() < 2 || r.section_damping.size() != stations.size()) return 0.0;
  const double omega_e = std::abs(r.encounter_frequency);
  const double k = r.wave_number, u = r.condition.speed;
  const double cos_beta = std::cos(r.condition.heading_deg * pi / 180.0);
  const double omega = r.condition.omega;
  // Stations by x (aft to fore) for d a33 / dx.
  std::vector<std::size_t> order(stations.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return stations[a].x < stations[b].x; });
  const auto a33 = [&](std::size_t i) { return r.section_added_mass[order[i]](bem2d::heave, bem2d::heave); };
  const auto x_of = [&](std::size_t i) { return stations[order[i]].x; };
  const std::size_t n = order.size();
  double radiated = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = stations[order[i]];
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    const double slope = (a33(hi) - a33(lo)) / (x_of(hi) - x_of(lo));
    const double b_star = r.section_damping[order[i]](bem2d::heave, bem2d::heave) - u * slope;
    const auto props = st.section.properties();
    const double mean_draught = props.waterline_beam > 0.0 ? st.froude_krylov_area_scale / props.waterline_beam : 0.0;
    const complex zeta = std::exp(-k * mean_draught) * std::polar(1.0, -k * st.x * cos_beta);
    const complex heave = r.motions(2) - st.x * r.motions(4);
    const complex velocity = complex(0.0, omega_e) * heave + u * r.motions(4) - complex(0.0, omega) * zeta;
    radiated += st.weight * b_star * std::norm(velocity);
  }
  return -k * cos_beta / (2.0 * omega_e) * radiated;
}

namespace {

// The waterline of one side, aft to fore: the hull's aft end on the centreline, the stations'
// half-breadths, the forward end on the centreline.
struct WaterlinePoint {
  double x = 0.0;             ///< from midship [m]
  double half_breadth = 0.0;  ///< [m]
  auto operator<=>(const WaterlinePoint&) const = default;
};

std::vector<WaterlinePoint> waterline(const ShipModel& ship) {
  const auto& stations = ship.stations();
  std::vector<WaterlinePoint> points;
  for (const auto& st : stations) points.push_back({st.x, 0.5 * st.section.properties().waterline_beam});
  std::sort(points.begin(), points.end());
  const auto& hull = ship.hull().stations();
  const double offset = stations.front().x - hull[stations.front().hull_index].x;  // hull x (from AP) to midship x
  points.insert(points.begin(), {hull.front().x + offset, 0.0});
  points.push_back({hull.back().x + offset, 0.0});
  return points;
}

}  // namespace

ReflectionDrift short_wave_drift(const ShipModel& ship, const ConditionResult& r) {
  if (!r.valid || ship.stations().empty()) return {};
  const double g = ship.options().gravity, rho = ship.options().water_density;
  const double k = r.wave_number, omega = r.condition.omega, u = r.condition.speed;
  const double beta = r.condition.heading_deg * pi / 180.0;
  const double kt = k * ship.hydrostatics().draft;
  // K1 / I1 ~ pi e^{-2 k T}: beyond k T = 30 alpha_d is 1 to 1e-25 (and I1 overflows at ~700).
  double alpha = 1.0;
  if (kt < 30.0) {
    const double i1 = boost::math::cyl_bessel_i(1, kt), k1 = kt > 0.0 ? boost::math::cyl_bessel_k(1, kt) : 1.0;
    alpha = kt > 0.0 ? pi * pi * i1 * i1 / (pi * pi * i1 * i1 + k1 * k1) : 0.0;
  }
  const double dx = std::cos(beta), dy = std::sin(beta);  // the direction the wave travels
  const auto line = waterline(ship);
  ReflectionDrift sum;
  for (double side : {-1.0, 1.0}) {  // starboard (y < 0), port
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const double x0 = line[i].x, y0 = side * line[i].half_breadth, x1 = line[i + 1].x, y1 = side * line[i + 1].half_breadth;
      const double length = std::hypot(x1 - x0, y1 - y0);
      if (!(length > 0.0)) continue;
      const double tx = (x1 - x0) / length, ty = (y1 - y0) / length;
      // Outward normal: the tangent (aft to fore) turned towards the side's outside, left on
      // port, right on starboard.
      const double nx = -side * ty, ny = side * tx;
      const double facing = nx * dx + ny * dy;
      if (facing >= 0.0) continue;  // in the shadow
      const double pressure = (facing * facing + 2.0 * omega * u / g * (1.0 + tx * (tx * dx + ty * dy))) * length;
      const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
      sum.surge += pressure * nx;
      sum.sway += pressure * ny;
      sum.yaw += pressure * (xm * ny - ym * nx);
    }
  }
  const double factor = -0.5 * rho * g * alpha;
  return {factor * sum.surge, factor * sum.sway, factor * sum.yaw};
}

double added_resistance_short_wave(const ShipModel& ship, const ConditionResult& r) { return -short_wave_drift(ship, r).surge; }

MeanWaveLoads mean_wave_loads(const ShipModel& ship, const ConditionResult& result) {
  MeanWaveLoads loads;
  loads.reflection = short_wave_drift(ship, result);
  loads.added_resistance_reflection = -loads.reflection.surge;
  loads.added_resistance = added_resistance_gerritsma_beukelman(ship, result) + loads.added_resistance_reflection;
  return loads;
}

double added_resistance(const ShipModel& ship, const ConditionResult& result) { return mean_wave_loads(ship, result).added_resistance; }

double added_resistance_coefficient(const ShipModel& ship, double added_resistance) {
  const double beam = ship.hydrostatics().beam;
  return added_resistance / (ship.options().water_density * ship.options().gravity * beam * beam / ship.length());
}

}  // namespace seastrip::strip
