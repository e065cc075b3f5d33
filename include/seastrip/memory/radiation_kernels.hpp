#pragma once
/// \file
/// The radiation memory of a rigid body in the form the time domain integrates (Cummins 1962),
/// 6x6 about the origin O, whatever it was built from (the strips' sectional memory,
/// memory/strip_memory.hpp, or a hydrodynamic database, memory/database_memory.hpp):
///
///   F_rad(t) = -A_inf x'' - B_inf x' - C' x - int_0^t K_v(t - tau) x'(tau) d tau
///              - int_0^t K_d(t - tau) x(tau) d tau.
///
/// The kernels are sampled every `time_step` (the time integrators use twice that step, so that
/// RK4's half-step stages fall on samples) and taken piecewise linear between samples.

#include <complex>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::memory {

struct RadiationKernels {
  double time_step = 0.0;                      ///< sampling step of the kernels [s]
  std::vector<strip::Matrix6> velocity;        ///< K_v(n dt), n = 0 .. samples - 1
  std::vector<strip::Matrix6> displacement;    ///< K_d(n dt), the same length, or empty (zero)
  strip::InfiniteFrequencyTerms infinite;      ///< A_inf, B_inf, C' (the last two zero at zero speed)

  [[nodiscard]] std::size_t samples() const noexcept { return velocity.size(); }
  [[nodiscard]] bool has_displacement_kernel() const noexcept { return !displacement.empty(); }
  [[nodiscard]] double cutoff_time() const noexcept { return time_step * static_cast<double>(samples() > 0 ? samples() - 1 : 0); }
  /// The added mass and damping this model has at omega [rad/s]: A_inf - C'/omega^2 and B_inf
  /// with the exact transforms of the sampled (piecewise-linear) kernels.
  [[nodiscard]] strip::Matrix6 model_added_mass(double omega) const;
  [[nodiscard]] strip::Matrix6 model_damping(double omega) const;
  /// omega^2 A(omega) - i omega B(omega) of the model (the frequency response of -F_rad / x).
  [[nodiscard]] strip::Matrix6c response(double omega) const;
};

}  // namespace seastrip::memory
