// The sum of the sections' 2D far-field drift forces in beam seas (strip/beam_sea_drift.hpp).
#include "seastrip/strip/beam_sea_drift.hpp"

#include <cmath>
#include <map>

#include "seastrip/bem2d/drift.hpp"
#include "../core/parallel_for.hpp"

namespace seastrip::strip {

std::vector<std::optional<BeamSeaDrift>> beam_sea_drift(const ShipModel& ship, const std::vector<ConditionResult>& results) {
  // The sections are solved again, exactly at each wave frequency, rather than taken from
  // compute_hydrodynamics: on its frequency grid a node's frequency differs from the condition's
  // while the incident wave keeps the condition's wave number, and the far-field amplitudes hold
  // only where the two agree (bem2d::WaveExcitation::scattered_far_field_port).
  // The qualifying conditions, by wave frequency and heading (one 2D solve serves both headings).
  std::map<double, std::vector<std::size_t>> by_omega;
  for (std::size_t c = 0; c < results.size(); ++c) {
    const auto& r = results[c];
    if (r.valid && r.condition.speed == 0.0 && bem2d::is_beam_sea_heading(r.condition.heading_deg)) by_omega[r.condition.omega].push_back(c);
  }
  std::vector<std::optional<BeamSeaDrift>> out(results.size());
  for (const auto& [omega, conditions] : by_omega) {
    for (std::size_t c : conditions) out[c] = BeamSeaDrift{};
  }
  const auto& stations = ship.stations();
  const double rho = ship.options().water_density, g = ship.options().gravity;
  // [station][condition]: the section's f_y and its absorbed share 1 - |R|^2 - |T|^2.
  std::vector<std::vector<std::pair<double, double>>> sectional(stations.size(), std::vector<std::pair<double, double>>(results.size()));
  core::parallel_for(stations.size(), [&](std::size_t s) {
    const auto& station = stations[s];
    for (const auto& [omega, conditions] : by_omega) {
      bem2d::FrequencyRequest request;
      request.omega = omega;
      request.headings_deg = {90.0, 270.0};
      const auto solved = station.solver->solve(request);
      for (std::size_t c : conditions) {
        const auto& r = results[c];
        const std::size_t heading = std::abs(std::remainder(r.condition.heading_deg - 90.0, 360.0)) < 1.0 ? 0 : 1;
        const Eigen::Vector3cd motion = section_motion_map(station.x).cast<std::complex<double>>() * r.motions;
        const auto waves = bem2d::floating_section_waves(solved, heading, motion);
        sectional[s][c] = {waves.direction * bem2d::far_field_drift_force(waves, rho, g),
                           1.0 - std::norm(waves.reflected) - std::norm(waves.transmitted)};
      }
    }
  });
  for (std::size_t s = 0; s < stations.size(); ++s) {
    for (std::size_t c = 0; c < results.size(); ++c) {
      if (!out[c]) continue;
      const auto [force, absorbed] = sectional[s][c];
      out[c]->sway += stations[s].weight * force;
      out[c]->yaw += stations[s].weight * stations[s].x * force;
      out[c]->absorbed_length += stations[s].weight * absorbed;
    }
  }
  return out;
}

}  // namespace seastrip::strip
