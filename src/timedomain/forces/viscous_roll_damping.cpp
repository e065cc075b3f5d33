#include "seastrip/timedomain/forces/viscous_roll_damping.hpp"

#include <fmt/format.h>

#include <cmath>

namespace seastrip::timedomain {
namespace {

template <int Dofs>
class RollDampingRun final : public BodyForceModel<Dofs>::Run {
 public:
  RollDampingRun(double b1, double b2) : b1_(b1), b2_(b2) {}
  void add_force(const BodyEvaluation<Dofs>& e, BodyVector<Dofs>& force) override {
    const double rate = e.v(roll_mode<Dofs>);
    force(roll_mode<Dofs>) -= (b1_ + b2_ * std::abs(rate)) * rate;
  }

 private:
  double b1_, b2_;
};

}  // namespace

template <int Dofs>
QuadraticRollDampingModel<Dofs>::QuadraticRollDampingModel(double linear, double quadratic) : linear_(linear), quadratic_(quadratic) {}

template <int Dofs>
std::unique_ptr<typename QuadraticRollDampingModel<Dofs>::Run> QuadraticRollDampingModel<Dofs>::start(const Vector&, const Vector&, double, std::size_t) const {
  return std::make_unique<RollDampingRun<Dofs>>(linear_, quadratic_);
}

template <int Dofs>
typename QuadraticRollDampingModel<Dofs>::Matrix QuadraticRollDampingModel<Dofs>::linear_damping() const {
  Matrix b = Matrix::Zero();
  b(roll_mode<Dofs>, roll_mode<Dofs>) = linear_;
  return b;
}

template <int Dofs>
void QuadraticRollDampingModel<Dofs>::check(const Options&, IssueList& issues) const {
  if (!(linear_ >= 0.0) || !(quadratic_ >= 0.0)) {
    issues.add({"time domain", 0, "roll damping", fmt::format("B1 {}, B2 {}", linear_, quadratic_), "must be >= 0"});
  }
}

template class QuadraticRollDampingModel<3>;
template class QuadraticRollDampingModel<6>;

}  // namespace seastrip::timedomain
