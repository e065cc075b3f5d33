#include "seastrip/timedomain/forces/linear_spring_damper.hpp"

namespace seastrip::timedomain {
namespace {

template <int Dofs>
class SpringDamperRun final : public BodyForceModel<Dofs>::Run {
 public:
  SpringDamperRun(const BodyMatrix<Dofs>& k, const BodyMatrix<Dofs>& b) : k_(k), b_(b) {}
  void add_force(const BodyEvaluation<Dofs>& e, BodyVector<Dofs>& force) override { force.noalias() -= k_ * e.x + b_ * e.v; }

 private:
  const BodyMatrix<Dofs>& k_;
  const BodyMatrix<Dofs>& b_;
};

}  // namespace

template <int Dofs>
BodySpringDamper<Dofs>::BodySpringDamper(std::string name, Matrix stiffness, Matrix damping)
    : name_(std::move(name)), stiffness_(std::move(stiffness)), damping_(std::move(damping)) {}

template <int Dofs>
std::unique_ptr<typename BodySpringDamper<Dofs>::Run> BodySpringDamper<Dofs>::start(const Vector&, const Vector&, double, std::size_t) const {
  return std::make_unique<SpringDamperRun<Dofs>>(stiffness_, damping_);
}

template <int Dofs>
void BodySpringDamper<Dofs>::check(const Options&, IssueList& issues) const {
  if (!stiffness_.allFinite() || !damping_.allFinite()) issues.add({"time domain", 0, name_, "", "the matrices must be finite"});
}

template class BodySpringDamper<3>;
template class BodySpringDamper<6>;

}  // namespace seastrip::timedomain
