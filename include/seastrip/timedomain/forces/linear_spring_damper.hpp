#pragma once
/// \file
/// A linear force F = -K x - B x': the linear hydrostatic restoring (K = C, B = 0), a mooring,
/// course keeping (a yaw spring and damper), or any external terms; for the ship (6x6 about O)
/// and the section (3x3 about G, per unit length).

#include <string>

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

template <int Dofs>
class BodySpringDamper final : public BodyForceModel<Dofs> {
 public:
  using typename BodyForceModel<Dofs>::Run;
  using typename BodyForceModel<Dofs>::Vector;
  using typename BodyForceModel<Dofs>::Matrix;
  using typename BodyForceModel<Dofs>::Options;

  BodySpringDamper(std::string name, Matrix stiffness, Matrix damping = Matrix::Zero());
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector& x0, const Vector& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix linear_stiffness() const override { return stiffness_; }
  [[nodiscard]] Matrix linear_damping() const override { return damping_; }
  void check(const Options& options, IssueList& issues) const override;

 private:
  std::string name_;
  Matrix stiffness_, damping_;
};

using LinearSpringDamper = BodySpringDamper<6>;
using SectionSpringDamper = BodySpringDamper<3>;

extern template class BodySpringDamper<3>;
extern template class BodySpringDamper<6>;

}  // namespace seastrip::timedomain
