#pragma once
/// \file
/// Wave spectra and their discretisation into regular components (deep water).
///
/// S(omega) is the one-sided variance density of the elevation [m^2 s / rad], so that
/// m0 = int S d omega = (Hs / 4)^2.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "seastrip/core/constants.hpp"

namespace seastrip::waves {

/// Pierson-Moskowitz / ITTC (Bretschneider) spectrum with significant height Hs [m] and peak
/// period Tp [s]: S = (5/16) Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4).
[[nodiscard]] inline double pierson_moskowitz(double omega, double hs, double tp) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp;
  const double r = wp / omega;
  return 5.0 / 16.0 * hs * hs * wp * wp * wp * wp / std::pow(omega, 5) * std::exp(-1.25 * r * r * r * r);
}

/// JONSWAP spectrum (Hasselmann et al. 1973) with peak enhancement gamma, normalised to Hs by
/// the factor 1 - 0.287 ln(gamma) (DNV-RP-C205, eq. 3.5.5.4).
[[nodiscard]] inline double jonswap(double omega, double hs, double tp, double gamma = 3.3) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * pi / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double shape = std::exp(-0.5 * std::pow((omega - wp) / (sigma * wp), 2));
  return (1.0 - 0.287 * std::log(gamma)) * pierson_moskowitz(omega, hs, tp) * std::pow(gamma, shape);
}

/// One regular component of an irregular sea: zeta(0, t) = amplitude cos(omega t + phase).
struct WaveComponent {
  double amplitude = 0.0;  ///< [m]
  double omega = 0.0;      ///< [rad/s]
  double phase = 0.0;      ///< [rad]
};

/// Discretises `spectrum(omega)` on [omega_min, omega_max] into `count` components: one per
/// band of equal width, at a frequency drawn uniformly inside the band (so the record does not
/// repeat with the band period), amplitude sqrt(2 S(omega) d omega), phase uniform in [0, 2 pi).
/// The same seed gives the same sea.
template <class Spectrum>
[[nodiscard]] std::vector<WaveComponent> discretise(Spectrum&& spectrum, double omega_min, double omega_max, int count,
                                                    std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WaveComponent> components;
  const double band = (omega_max - omega_min) / count;
  for (int i = 0; i < count; ++i) {
    const double omega = omega_min + (i + unit(random)) * band;
    const double phase = 2.0 * pi * unit(random);
    components.push_back({std::sqrt(2.0 * spectrum(omega) * band), omega, phase});
  }
  return components;
}

}  // namespace seastrip::waves
