#pragma once
/// \file
/// Viscous roll damping as a couple in the roll equation, -(B1 + B2 |phi'|) phi' [N m], e.g.
/// Ikeda's components fitted by ship_quadratic_roll_damping (a QuadraticRollDamping), or a user's linear B44.

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

class ViscousRollDamping final : public ForceModel {
 public:
  /// B1 [N m s/rad] >= 0, B2 [N m s^2/rad^2] >= 0.
  ViscousRollDamping(double linear, double quadratic);
  [[nodiscard]] std::string name() const override { return "viscous roll damping"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 linear_damping() const override;
  void check(const RigidBodyOptions& options, IssueList& issues) const override;

 private:
  double linear_ = 0.0, quadratic_ = 0.0;
};

}  // namespace seastrip::timedomain
