#pragma once
/// \file
/// Physical constants and defaults (SI units throughout).

#include <numbers>

namespace seastrip {

inline constexpr double pi = std::numbers::pi;
/// Euler-Mascheroni constant, used by the exponential integral and the Green function.
inline constexpr double euler_gamma = std::numbers::egamma;

/// Default sea-water density [kg/m^3].
inline constexpr double default_water_density = 1025.0;
/// Default gravitational acceleration [m/s^2].
inline constexpr double default_gravity = 9.81;

}  // namespace seastrip
