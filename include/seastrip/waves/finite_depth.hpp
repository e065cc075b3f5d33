#pragma once
/// \file
/// Linear waves in water of finite depth h over a flat rigid bottom (Wehausen & Laitone 1960,
/// section 13; Newman 1977, 6.2): omega^2 = g k tanh(k h), potential profile
/// cosh k(z + h) / cosh(k h), group velocity c_g = (omega / 2k)(1 + 2kh / sinh 2kh).
/// An infinite depth is deep water: every function then gives its deep-water value.

#include <cmath>
#include <limits>

#include "seastrip/core/constants.hpp"

namespace seastrip::waves {

/// The depth that means deep water.
inline constexpr double deep_water = std::numeric_limits<double>::infinity();

/// The propagating wave number k0 [rad/m] with k0 tanh(k0 h) = K, for K = omega^2 / g > 0 [rad/m]
/// and depth h > 0 [m] (K for an infinite depth). Newton's iteration on f(k) = k tanh(kh) - K
/// from Eckart's (1951) estimate k ~ K / sqrt(tanh(K h)), which is within 5 % for all Kh, so a few
/// steps reach the root to machine precision.
[[nodiscard]] inline double propagating_wave_number(double deep_wave_number, double depth) {
  const double big_k = deep_wave_number;
  if (!(depth < deep_water) || big_k * depth > 20.0) return big_k;  // tanh(Kh) = 1 to 1e-17
  double k = big_k / std::sqrt(std::tanh(big_k * depth));
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double t = std::tanh(k * depth);
    const double f = k * t - big_k;
    const double slope = t + k * depth * (1.0 - t * t);
    const double step = f / slope;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

/// The wave number [rad/m] of waves of frequency `omega` [rad/s] in depth `depth` [m].
[[nodiscard]] inline double wave_number(double omega, double depth, double gravity = default_gravity) {
  return propagating_wave_number(omega * omega / gravity, depth);
}

/// The wave frequency [rad/s] of waves of wave number k [rad/m] in depth h [m]:
/// sqrt(g k tanh(k h)).
[[nodiscard]] inline double wave_frequency(double wave_number_k, double depth, double gravity = default_gravity) {
  const double factor = depth < deep_water ? std::tanh(wave_number_k * depth) : 1.0;
  return std::sqrt(gravity * wave_number_k * factor);
}

/// c_g / c_phase = (1 + 2kh / sinh 2kh) / 2 (1/2 in deep water).
[[nodiscard]] inline double group_to_phase_velocity(double wave_number_k, double depth) {
  if (!(depth < deep_water)) return 0.5;
  const double two_kh = 2.0 * wave_number_k * depth;
  if (two_kh > 700.0) return 0.5;
  return 0.5 * (1.0 + two_kh / std::sinh(two_kh));
}

/// Group velocity c_g [m/s] of waves of wave number k [rad/m] in depth h [m].
[[nodiscard]] inline double group_velocity(double wave_number_k, double depth, double gravity = default_gravity) {
  return group_to_phase_velocity(wave_number_k, depth) * wave_frequency(wave_number_k, depth, gravity) / wave_number_k;
}

/// cosh k(z + h) / cosh(k h) for z in [-h, 0] (e^{kz} in deep water), without overflow.
[[nodiscard]] inline double depth_profile(double wave_number_k, double z, double depth) {
  if (!(depth < deep_water)) return std::exp(wave_number_k * z);
  const double e_bottom = std::exp(-2.0 * wave_number_k * (z + depth));
  const double e_depth = std::exp(-2.0 * wave_number_k * depth);
  return std::exp(wave_number_k * z) * (1.0 + e_bottom) / (1.0 + e_depth);
}

/// sinh k(z + h) / cosh(k h): the vertical velocity's profile, d/dz of depth_profile over k.
[[nodiscard]] inline double depth_profile_sinh(double wave_number_k, double z, double depth) {
  if (!(depth < deep_water)) return std::exp(wave_number_k * z);
  const double e_bottom = std::exp(-2.0 * wave_number_k * (z + depth));
  const double e_depth = std::exp(-2.0 * wave_number_k * depth);
  return std::exp(wave_number_k * z) * (1.0 - e_bottom) / (1.0 + e_depth);
}

}  // namespace seastrip::waves
