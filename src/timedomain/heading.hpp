#pragma once
// Private to the timedomain module.
#include <cmath>
#include <utility>

#include "seastrip/core/constants.hpp"

namespace seastrip::timedomain::detail {

/// cos and sin of a heading [deg], exact at multiples of 90 deg (head and following seas then
/// have sin = 0, which the wetted hull's long-crested paths test for).
inline std::pair<double, double> heading_direction(double heading_deg) {
  const double quarter_turns = heading_deg / 90.0;
  if (quarter_turns == std::round(quarter_turns)) {
    const long q = ((static_cast<long>(std::round(quarter_turns)) % 4) + 4) % 4;
    const double c[4] = {1.0, 0.0, -1.0, 0.0}, s[4] = {0.0, 1.0, 0.0, -1.0};
    return {c[q], s[q]};
  }
  const double beta = heading_deg * pi / 180.0;
  return {std::cos(beta), std::sin(beta)};
}

}  // namespace seastrip::timedomain::detail
