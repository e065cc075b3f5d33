#include "seastrip/timedomain/forces/linear_spring_damper.hpp"

namespace seastrip::timedomain {
namespace {

class SpringDamperRun final : public ForceModel::Run {
 public:
  SpringDamperRun(const Matrix6& k, const Matrix6& b) : k_(k), b_(b) {}
  void add_force(const Evaluation& e, Vector6& force) override { force.noalias() -= k_ * e.x + b_ * e.v; }

 private:
  const Matrix6& k_;
  const Matrix6& b_;
};

}  // namespace

LinearSpringDamper::LinearSpringDamper(std::string name, Matrix6 stiffness, Matrix6 damping)
    : name_(std::move(name)), stiffness_(std::move(stiffness)), damping_(std::move(damping)) {}

std::unique_ptr<ForceModel::Run> LinearSpringDamper::start(const Vector6&, double, std::size_t) const {
  return std::make_unique<SpringDamperRun>(stiffness_, damping_);
}

void LinearSpringDamper::check(const RigidBodyOptions&, IssueList& issues) const {
  if (!stiffness_.allFinite() || !damping_.allFinite()) issues.add({"time domain", 0, name_, "", "the matrices must be finite"});
}

}  // namespace seastrip::timedomain
