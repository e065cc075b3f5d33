#pragma once
/// \file
/// Linear deep-water wave relations.

#include "seastrip/core/constants.hpp"

namespace seastrip::waves {

/// Deep-water wave number k = omega^2 / g [rad/m] for wave frequency `omega` [rad/s].
[[nodiscard]] constexpr double deep_water_wave_number(double omega, double gravity = default_gravity) {
  return omega * omega / gravity;
}

/// Deep-water wavelength lambda = 2 pi g / omega^2 [m].
[[nodiscard]] constexpr double deep_water_wavelength(double omega, double gravity = default_gravity) {
  return 2.0 * pi * gravity / (omega * omega);
}

}  // namespace seastrip::waves
