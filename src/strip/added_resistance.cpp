// Gerritsma & Beukelman's (1972) radiated-energy added resistance (strip/added_resistance.hpp).
#include "seastrip/strip/added_resistance.hpp"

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
  const double omega = std::sqrt(k * ship.options().gravity);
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

double added_resistance_coefficient(const ShipModel& ship, double added_resistance) {
  const double beam = ship.hydrostatics().beam;
  return added_resistance / (ship.options().water_density * ship.options().gravity * beam * beam / ship.length());
}

}  // namespace seastrip::strip
