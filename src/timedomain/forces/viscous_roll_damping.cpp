#include "seastrip/timedomain/forces/viscous_roll_damping.hpp"

#include <fmt/format.h>

#include <cmath>

namespace seastrip::timedomain {
namespace {

class RollDampingRun final : public ForceModel::Run {
 public:
  RollDampingRun(double b1, double b2) : b1_(b1), b2_(b2) {}
  void add_force(const Evaluation& e, Vector6& force) override {
    const double rate = e.v(3);
    force(3) -= (b1_ + b2_ * std::abs(rate)) * rate;
  }

 private:
  double b1_, b2_;
};

}  // namespace

ViscousRollDamping::ViscousRollDamping(double linear, double quadratic) : linear_(linear), quadratic_(quadratic) {}

std::unique_ptr<ForceModel::Run> ViscousRollDamping::start(const Vector6&, double, std::size_t) const {
  return std::make_unique<RollDampingRun>(linear_, quadratic_);
}

Matrix6 ViscousRollDamping::linear_damping() const {
  Matrix6 b = Matrix6::Zero();
  b(3, 3) = linear_;
  return b;
}

void ViscousRollDamping::check(const RigidBodyOptions&, IssueList& issues) const {
  if (!(linear_ >= 0.0) || !(quadratic_ >= 0.0)) {
    issues.add({"time domain", 0, "roll damping", fmt::format("B1 {}, B2 {}", linear_, quadratic_), "must be >= 0"});
  }
}

}  // namespace seastrip::timedomain
