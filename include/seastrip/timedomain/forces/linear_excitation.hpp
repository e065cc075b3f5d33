#pragma once
/// \file
/// The linear exciting force of regular wave components (Froude-Krylov and diffraction, or the
/// part of it a non-linear model leaves linear), in the frame of the body:
///
///   F(t) = r(t) sum_c a_c Re[X_c e^{i (omega_c t + phase_c)}],
///
/// X_c the force per unit wave amplitude at the component's (encounter) frequency omega_c
/// (seastrip's e^{+i omega t}, phase of the incident crest at O), r(t) the raised-cosine ramp.

#include <vector>

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

struct ExcitationComponent {
  double amplitude = 0.0;  ///< a [m]
  double omega = 0.0;      ///< frequency in the body's frame [rad/s] (signed encounter frequency)
  double phase = 0.0;      ///< [rad]: the incident elevation at O is a cos(omega t + phase)
  strip::Vector6c force = strip::Vector6c::Zero();  ///< X per unit wave amplitude [N/m, N m/m]
};

/// r(t) = (1 - cos(pi t / T)) / 2 for t < T, else 1 (T = ramp_time; T <= 0: no ramp).
[[nodiscard]] double ramp_factor(double t, double ramp_time);

class LinearExcitation final : public ForceModel {
 public:
  LinearExcitation(std::vector<ExcitationComponent> components, double ramp_time);
  [[nodiscard]] std::string name() const override { return "linear excitation"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, double time_step, std::size_t steps) const override;
  /// The incident elevation at O with the ramp (what the forces see) [m].
  [[nodiscard]] double elevation(double t) const;
  [[nodiscard]] const std::vector<ExcitationComponent>& components() const noexcept { return components_; }
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }

 private:
  std::vector<ExcitationComponent> components_;
  double ramp_time_ = 0.0;
};

}  // namespace seastrip::timedomain
