#pragma once
/// \file
/// A linear force F = -K x - B x' about O: the linear hydrostatic restoring (K = C, B = 0), a
/// mooring, course keeping (a yaw spring and damper), or any external 6x6 terms.

#include <string>

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

class LinearSpringDamper final : public ForceModel {
 public:
  LinearSpringDamper(std::string name, Matrix6 stiffness, Matrix6 damping = Matrix6::Zero());
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 linear_stiffness() const override { return stiffness_; }
  [[nodiscard]] Matrix6 linear_damping() const override { return damping_; }
  void check(const RigidBodyOptions& options, IssueList& issues) const override;

 private:
  std::string name_;
  Matrix6 stiffness_, damping_;
};

}  // namespace seastrip::timedomain
