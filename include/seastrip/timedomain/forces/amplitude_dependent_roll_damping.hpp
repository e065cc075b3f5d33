#pragma once
/// \file
/// Ikeda's viscous roll damping at the roll amplitude the section reaches (seed thesis 6.1):
/// -B(phi_a, omega) phi' [N m/m], B the viscous part of roll::RollDampingModel at the wave
/// frequency, phi_a half the peak-to-peak roll over the last wave period, updated once per step
/// (not per stage) and starting from the frequency-domain estimate. Regular waves only; needs a
/// fixed-step integrator (it follows the roll step by step).

#include "seastrip/roll/ikeda.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

class AmplitudeDependentRollDamping final : public SectionForceModel {
 public:
  /// `omega`: the regular wave's frequency [rad/s]; `initial_amplitude`: phi_a until a period has
  /// been run [rad].
  AmplitudeDependentRollDamping(roll::RollDampingModel model, roll::SectionParticulars section, double omega,
                                double water_density, double initial_amplitude);
  [[nodiscard]] std::string name() const override { return "amplitude-dependent roll damping (Ikeda)"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector3& x0, const Vector3& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix3 linear_damping() const override;
  void check(const SectionBodyOptions& options, IssueList& issues) const override;
  /// B(phi_a) [N m s/rad per m].
  [[nodiscard]] double damping(double roll_amplitude) const;
  [[nodiscard]] double omega() const noexcept { return omega_; }
  [[nodiscard]] double initial_amplitude() const noexcept { return initial_amplitude_; }

 private:
  roll::RollDampingModel model_;
  roll::SectionParticulars section_;
  double omega_, water_density_, initial_amplitude_;
};

}  // namespace seastrip::timedomain
