#pragma once
/// \file
/// The radiation force of a 6x6 memory realised as linear systems (memory::ShipStateSpace):
/// every active kernel entry K_kj is z' = A z + B u, y = C z with u = x_j' (K_v) or x_j (K_d),
/// and the force on mode k is -sum y, with -B_inf x' - C' x and A_inf on the left-hand side. The
/// states are integrated with the motions; the cost per step does not grow with the window.

#include <memory>

#include "seastrip/memory/strip_memory.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

class RadiationStateSpace final : public ForceModel {
 public:
  explicit RadiationStateSpace(std::shared_ptr<const memory::ShipStateSpace> realisation);
  [[nodiscard]] std::string name() const override { return "radiation memory (state space)"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, const Vector6& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 added_inertia() const override { return realisation_->infinite().added_mass; }
  [[nodiscard]] Matrix6 linear_stiffness() const override { return realisation_->infinite().stiffness; }
  [[nodiscard]] Matrix6 linear_damping() const override { return realisation_->infinite().damping; }
  [[nodiscard]] int state_count() const override { return realisation_->total_order(); }
  [[nodiscard]] double fastest_state_rate() const override { return fastest_; }

 private:
  std::shared_ptr<const memory::ShipStateSpace> realisation_;
  double fastest_ = 0.0;
};

}  // namespace seastrip::timedomain
