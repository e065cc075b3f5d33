// Far-field waves and Maruo's mean drift force of a section in beam seas (bem2d/drift.hpp).
#include "seastrip/bem2d/drift.hpp"

#include <fmt/format.h>

#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::bem2d {
namespace {

// +1 for 90 deg (towards +y), -1 for 270 deg; InputError for any other heading.
double beam_sea_direction(const FrequencyResult& result, std::size_t heading) {
  if (heading >= result.excitation.size()) {
    throw InputError({{"drift force", 0, "heading", std::to_string(heading), fmt::format("the result has {} headings", result.excitation.size())}});
  }
  const double deg = std::remainder(result.excitation[heading].heading_deg, 360.0);
  if (std::abs(deg - 90.0) <= 1e-9) return 1.0;
  if (std::abs(deg + 90.0) <= 1e-9) return -1.0;
  throw InputError({{"drift force", 0, "heading", fmt::format("{:g} deg", result.excitation[heading].heading_deg),
                     "the far-field drift force of a section needs beam seas (90 or 270 deg)"}});
}

}  // namespace

bool is_beam_sea_heading(double heading_deg) { return std::abs(std::abs(std::remainder(heading_deg, 360.0)) - 90.0) <= 1e-9; }

BeamSeaWaves fixed_section_waves(const FrequencyResult& result, std::size_t heading) {
  BeamSeaWaves waves;
  waves.direction = beam_sea_direction(result, heading);
  const auto& e = result.excitation[heading];
  // Towards +y the up-wave side is starboard (y -> -inf) and the down-wave side port.
  const bool to_port = waves.direction > 0.0;
  waves.reflected = to_port ? e.scattered_far_field_starboard : e.scattered_far_field_port;
  waves.transmitted = 1.0 + (to_port ? e.scattered_far_field_port : e.scattered_far_field_starboard);
  waves.group_to_phase_velocity = waves::group_to_phase_velocity(result.propagating_wave_number, result.water_depth);
  return waves;
}

BeamSeaWaves floating_section_waves(const FrequencyResult& result, std::size_t heading, const ComplexVector3& motions) {
  BeamSeaWaves waves = fixed_section_waves(result, heading);
  const bool to_port = waves.direction > 0.0;
  const auto radiated = [&](const ComplexVector3& amplitude) { return (amplitude.array() * motions.array()).sum(); };  // sum_j A_j xi_j
  waves.reflected += radiated(to_port ? result.far_field_starboard : result.far_field_port);
  waves.transmitted += radiated(to_port ? result.far_field_port : result.far_field_starboard);
  return waves;
}

double far_field_drift_force(const BeamSeaWaves& waves, double rho, double g) {
  return 0.5 * rho * g * waves.group_to_phase_velocity * (1.0 + std::norm(waves.reflected) - std::norm(waves.transmitted));
}

}  // namespace seastrip::bem2d
