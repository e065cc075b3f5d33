#pragma once
/// \file
/// Wave spectra and their discretisation into regular components (deep water).
///
/// S(omega) is the one-sided variance density of the elevation [m^2 s / rad], so that
/// m0 = int S d omega = (Hs / 4)^2.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/enum_names.hpp"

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

/// Sea-state description: spectrum family, Hs and a period, and directional spreading.
struct SeaSpectrum {
  /// pierson_moskowitz: ITTC/ISSC two-parameter form (also called Bretschneider) in Hs, Tp;
  /// bretschneider: the same shape given with the zero-crossing period Tz (Tp = 1.4077 Tz);
  /// jonswap: peak enhancement gamma, DNV normalisation.
  enum class Kind { pierson_moskowitz, bretschneider, jonswap };
  Kind kind = Kind::jonswap;
  double significant_height = 1.0;  ///< Hs [m]
  double peak_period = 10.0;        ///< Tp [s] (converted from Tz where given)
  double gamma = 3.3;               ///< JONSWAP peak enhancement [-]
  double mean_direction_deg = 180;  ///< main direction the waves travel towards [deg]
  double spreading_exponent = 0.0;  ///< s of cos^{2s}(theta - theta0); 0 = long-crested
  int direction_count = 15;         ///< directions of the spreading discretisation (odd)

  /// S(omega) [m^2 s/rad].
  [[nodiscard]] double operator()(double omega) const {
    return kind == Kind::jonswap ? jonswap(omega, significant_height, peak_period, gamma)
                                 : pierson_moskowitz(omega, significant_height, peak_period);
  }
};

/// Tp/Tz of the Pierson-Moskowitz shape: (1.25 pi)^{1/4} = 1.4077 (from its moments m0, m2).
[[nodiscard]] inline double pierson_moskowitz_peak_to_zero_crossing() { return std::pow(1.25 * pi, 0.25); }

/// Tz/Tp of JONSWAP (DNV-RP-C205 eq. 3.5.5.6): 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3.
[[nodiscard]] inline double jonswap_zero_crossing_over_peak(double gamma) {
  return 0.6673 + 0.05037 * gamma - 0.006230 * gamma * gamma + 0.0003341 * gamma * gamma * gamma;
}

/// T1 / Tp of a spectrum's shape (kind and gamma), T1 = 2 pi m0 / m1 the mean period, by Simpson's
/// rule from 0.2 to 50 omega_p (the tails beyond carry below 1e-5 of m1): Pierson-Moskowitz
/// 0.7718, JONSWAP gamma 3.3 0.8343.
[[nodiscard]] inline double mean_period_over_peak(SeaSpectrum shape) {
  shape.significant_height = 1.0;
  shape.peak_period = 2.0 * pi;  // omega_p = 1
  const int n = 20000;
  const double lo = 0.2, hi = 50.0, h = (hi - lo) / n;
  double m0 = 0.0, m1 = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = lo + h * i, weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    m0 += weight * shape(w);
    m1 += weight * w * shape(w);
  }
  return 2.0 * pi * m0 / m1 / shape.peak_period;
}

/// One direction of a spread sea: heading [deg] and its share of the variance (shares sum to 1).
struct DirectionShare {
  double heading_deg = 0.0;
  double weight = 1.0;
};

/// Directions and weights of cos^{2s}(theta - theta0) spreading on |theta - theta0| < 90 deg,
/// D = Gamma(s + 1) / (sqrt(pi) Gamma(s + 1/2)) cos^{2s} (integral 1; s = 1 is ITTC's 2/pi cos^2),
/// discretised with `count` equal sectors (midpoint values, renormalised). s = 0: one direction.
[[nodiscard]] inline std::vector<DirectionShare> spreading_directions(const SeaSpectrum& sea) {
  if (sea.spreading_exponent <= 0.0 || sea.direction_count <= 1) return {{sea.mean_direction_deg, 1.0}};
  std::vector<DirectionShare> shares;
  double total = 0.0;
  const int n = sea.direction_count;
  for (int j = 0; j < n; ++j) {
    const double offset = -90.0 + 180.0 * (j + 0.5) / n;
    const double w = std::pow(std::cos(offset * pi / 180.0), 2.0 * sea.spreading_exponent);
    shares.push_back({sea.mean_direction_deg + offset, w});
    total += w;
  }
  for (auto& s : shares) s.weight /= total;
  return shares;
}

/// A uniform number in [0, 1) from the engine's raw 64-bit output, (x >> 11) 2^-53: the same on
/// every platform (std::mt19937_64's sequence is fixed by the C++ standard; the conversion of
/// std::uniform_real_distribution is not), so a seed gives the same sea everywhere.
[[nodiscard]] inline double unit_interval(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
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
  std::vector<WaveComponent> components;
  const double band = (omega_max - omega_min) / count;
  for (int i = 0; i < count; ++i) {
    const double omega = omega_min + (i + unit_interval(random)) * band;
    const double phase = 2.0 * pi * unit_interval(random);
    components.push_back({std::sqrt(2.0 * spectrum(omega) * band), omega, phase});
  }
  return components;
}

/// A regular component of a directional sea: zeta(x, y, t) = amplitude cos(omega t - k (x cos(beta)
/// + y sin(beta)) + phase) in the earth frame (crest at the origin at t = 0 for phase 0).
struct DirectionalComponent {
  double amplitude = 0.0;    ///< [m]
  double omega = 0.0;        ///< [rad/s]
  double heading_deg = 0.0;  ///< [deg]
  double phase = 0.0;        ///< [rad]
};

/// Equal-area discretisation of `sea` (with its spreading) into `count` components per direction
/// on [omega_min, omega_max]: the bands hold equal variance, so their widths (and the
/// frequencies, each at the band's median) are uneven and the record has no common period; every
/// amplitude is sqrt(2 m0 D / count) with D the direction's share; phases uniform from `seed`.
[[nodiscard]] inline std::vector<DirectionalComponent> equal_area_components(const SeaSpectrum& sea, double omega_min,
                                                                            double omega_max, int count,
                                                                            std::uint64_t seed) {
  // Cumulative variance on a fine grid, then inverted at equal steps.
  constexpr int fine = 4000;
  std::vector<double> omegas(fine + 1), cumulative(fine + 1, 0.0);
  for (int i = 0; i <= fine; ++i) omegas[i] = omega_min + (omega_max - omega_min) * i / fine;
  for (int i = 1; i <= fine; ++i) cumulative[i] = cumulative[i - 1] + 0.5 * (sea(omegas[i - 1]) + sea(omegas[i])) * (omegas[i] - omegas[i - 1]);
  const double m0 = cumulative.back();
  const auto invert = [&](double target) {
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cumulative.begin()));
    const double span = cumulative[i] - cumulative[i - 1];
    const double t = span > 0.0 ? (target - cumulative[i - 1]) / span : 0.0;
    return omegas[i - 1] + t * (omegas[i] - omegas[i - 1]);
  };
  std::mt19937_64 random(seed);
  std::vector<DirectionalComponent> components;
  for (const auto& direction : spreading_directions(sea)) {
    const double amplitude = std::sqrt(2.0 * m0 * direction.weight / count);
    for (int n = 0; n < count; ++n) {
      components.push_back({amplitude, invert(m0 * (n + 0.5) / count), direction.heading_deg, 2.0 * pi * unit_interval(random)});
    }
  }
  return components;
}

}  // namespace seastrip::waves

template <>
struct seastrip::EnumNames<seastrip::waves::SeaSpectrum::Kind> {
  using E = waves::SeaSpectrum::Kind;
  static constexpr std::array<EnumName<E>, 3> table{
      {{E::jonswap, "jonswap"}, {E::pierson_moskowitz, "pierson-moskowitz"}, {E::bretschneider, "bretschneider"}}};
};
