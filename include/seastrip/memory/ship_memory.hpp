#pragma once
/// \file
/// Radiation memory of a ship at forward speed, from the strip-theory (STF) coefficients
/// (Cummins 1962; Ogilvie 1964; King 1987; Fonseca & Guedes Soares 1998; numerics brief 4.2):
///
///   F_rad(t) = -A_inf x'' - B_inf(U) x' - C'(U) x - int_0^t K(t - tau; U) x'(tau) d tau,
///   K(t; U)  = (2/pi) int_0^inf [B(omega_e; U) - B_inf(U)] cos(omega_e t) d omega_e,
///
/// 6x6 about the ship origin O (surge entries are zero: surge has no strip-theory radiation).
/// A_inf, B_inf(U) = (B35 = U A33_inf, B53 = -U A33_inf, ...) and C'(U) (C55 = -U^2 A33_inf, ...)
/// are the omega -> infinity limits of STF (strip::infinite_frequency_terms). The model
/// reproduces B(omega; U) exactly (the cosine-transform pair) and A(omega; U) up to the residual
///   A(omega) - [A_inf - C'/omega^2 - (1/omega) int K sin(omega t) dt],
/// which `kramers_kronig` reports per entry: it is the part of the U/omega^2 and U^2/omega^2
/// speed terms that no decaying K can carry (largest in A55, A66 at low omega_e).
/// B(omega) below the lowest frequency of the grid is taken linear to 0 at omega = 0: the STF
/// speed terms diverge there (U^2 B33 / omega^2 in B55, U A33(omega) in B35 with the logarithmic
/// 2D a33), so K is that of the regularised B.
///
/// Status: at U = 0 this is the complete radiation model (Kramers-Kronig within 1 % in b, 3 % in a,
/// tests/unit/memory/ship_memory_test.cpp). At U > 0 the global-kernel route measured on Wigley III
/// at Fn 0.3 leaves B26 7.6 %, B55 2.5 % and A55 up to 2x off for omega_e sqrt(L/g) >= 0.5: the
/// divergent speed terms do not fit a decaying K. The ship time domain at speed (issue 6) needs the
/// sectional form instead (f = -(d/dt - U d/dx)[a_inf V + Lambda * V], Lambda = int_0^t K_2D).

#include <string>
#include <vector>

#include "seastrip/memory/retardation.hpp"
#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::memory {

/// The STF coefficients of a ship at one speed over a grid of encounter frequencies.
struct ShipRadiationData {
  double speed = 0.0;                          ///< U [m/s]
  std::vector<double> omegas;                  ///< encounter frequencies, ascending [rad/s]
  std::vector<strip::Matrix6> added_mass;      ///< A(omega_e; U) about O
  std::vector<strip::Matrix6> damping;         ///< B(omega_e; U) about O
  strip::InfiniteFrequencyTerms infinite;      ///< A_inf, B_inf(U), C'(U)
  double length = 1.0;                         ///< Lpp [m], to compare rotational entries with translations
};

/// Encounter-frequency grid for the ship's memory: `count` uniform frequencies from
/// 0.05 sqrt(g / Lpp) up to where the coarse mesh of every section still has 6 panels per
/// wavelength (capped at 12 sqrt(g / Lpp)).
[[nodiscard]] std::vector<double> ship_frequency_grid(const strip::ShipModel& ship, int count = 160);

/// Solves the sections at every frequency (parallel over stations) and assembles STF at `speed`.
[[nodiscard]] ShipRadiationData compute_ship_radiation_data(const strip::ShipModel& ship, double speed,
                                                            const std::vector<double>& omegas);

/// Retardation functions K_kj(t; U) of a ship, 6x6.
class ShipRetardation {
 public:
  ShipRetardation() = default;
  explicit ShipRetardation(const ShipRadiationData& data, const RetardationOptions& options = {});

  [[nodiscard]] double time_step() const noexcept { return dt_; }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  [[nodiscard]] double cutoff_time() const noexcept { return dt_ * static_cast<double>(samples_ - 1); }
  /// K_kj at sample n (t = n dt), 0 <= n < samples(); 0 for an entry that is not active.
  [[nodiscard]] double sample(int k, int j, std::size_t n) const {
    const auto kj = static_cast<std::size_t>(k * 6 + j);
    return active_[kj] ? kernels_[kj][n] : 0.0;
  }
  [[nodiscard]] bool active(int k, int j) const { return active_[static_cast<std::size_t>(k * 6 + j)]; }
  [[nodiscard]] const strip::InfiniteFrequencyTerms& infinite() const noexcept { return infinite_; }

  /// A_inf - C'/omega^2 - (1/omega) int_0^Tc K sin(omega t) dt: the added mass the time-domain model has.
  [[nodiscard]] strip::Matrix6 rebuilt_added_mass(double omega) const;
  /// B_inf + int_0^Tc K cos(omega t) dt.
  [[nodiscard]] strip::Matrix6 rebuilt_damping(double omega) const;
  /// Relative errors (max over omega >= minimum_omega of |rebuilt - STF| / max |STF| of the entry)
  /// of every active entry; k, j are 0..5 (surge..yaw).
  [[nodiscard]] std::vector<KramersKronigError> kramers_kronig(const ShipRadiationData& data, double minimum_omega) const;

 private:
  double dt_ = 0.0;
  std::size_t samples_ = 0;
  std::vector<std::vector<double>> kernels_;  ///< 36 entries, row-major
  std::vector<bool> active_;
  strip::InfiniteFrequencyTerms infinite_;
};

}  // namespace seastrip::memory
