#pragma once
/// \file
/// Viscous roll damping as a couple in the roll equation, -(B1 + B2 |phi'|) phi' [N m; the
/// section's per unit length], e.g. Ikeda's components fitted by ship_quadratic_roll_damping or
/// quadratic_roll_damping (a QuadraticRollDamping), or a user's linear B44.

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

template <int Dofs>
class QuadraticRollDampingModel final : public BodyForceModel<Dofs> {
 public:
  using typename BodyForceModel<Dofs>::Run;
  using typename BodyForceModel<Dofs>::Vector;
  using typename BodyForceModel<Dofs>::Matrix;
  using typename BodyForceModel<Dofs>::Options;

  /// B1 [N m s/rad] >= 0, B2 [N m s^2/rad^2] >= 0.
  QuadraticRollDampingModel(double linear, double quadratic);
  [[nodiscard]] std::string name() const override { return "viscous roll damping"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector& x0, const Vector& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix linear_damping() const override;
  void check(const Options& options, IssueList& issues) const override;

 private:
  double linear_ = 0.0, quadratic_ = 0.0;
};

using ViscousRollDamping = QuadraticRollDampingModel<6>;
using SectionViscousRollDamping = QuadraticRollDampingModel<3>;

extern template class QuadraticRollDampingModel<3>;
extern template class QuadraticRollDampingModel<6>;

}  // namespace seastrip::timedomain
