#pragma once
/// \file
/// The radiation memory of a section realised as linear systems (memory::StateSpaceRadiation):
/// every active kernel entry K_kj is z' = A z + B x_j', y = C z, and the force on mode k is
/// -sum_j y_kj, with A_inf on the left-hand side. The states are integrated with the motions, so
/// the cost per step does not depend on the memory's window, and any integrator may be used.

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <optional>

#include "seastrip/memory/state_space.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

/// A periodic motion the states start in: velocity Re[V e^{i omega t}].
struct PeriodicVelocity {
  double omega = 0.0;                                   ///< [rad/s]
  Eigen::Vector3cd amplitude = Eigen::Vector3cd::Zero();  ///< V [m/s, rad/s]
};

class SectionRadiationStateSpace final : public SectionForceModel {
 public:
  /// `start_in`: the states at t = 0 of the steady response to that velocity (z = Re[(i omega
  /// - A)^-1 B V_j]); without it they start at 0.
  SectionRadiationStateSpace(std::shared_ptr<const memory::StateSpaceRadiation> realisation, Matrix3 added_mass_infinite,
                             std::optional<PeriodicVelocity> start_in = std::nullopt);
  [[nodiscard]] std::string name() const override { return "radiation memory (state space)"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector3& x0, const Vector3& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix3 added_inertia() const override { return added_mass_infinite_; }
  [[nodiscard]] int state_count() const override { return realisation_->total_order(); }
  [[nodiscard]] double fastest_state_rate() const override { return fastest_; }
  void initial_states(Eigen::Ref<Eigen::VectorXd> states) const override;

 private:
  std::shared_ptr<const memory::StateSpaceRadiation> realisation_;
  Matrix3 added_mass_infinite_;
  std::optional<PeriodicVelocity> start_in_;
  double fastest_ = 0.0;
};

}  // namespace seastrip::timedomain
