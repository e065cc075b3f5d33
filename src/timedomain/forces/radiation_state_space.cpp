#include "seastrip/timedomain/forces/radiation_state_space.hpp"

#include <Eigen/Eigenvalues>

namespace seastrip::timedomain {
namespace {

class StateSpaceRun final : public ForceModel::Run {
 public:
  explicit StateSpaceRun(const memory::ShipStateSpace& s) : s_(s) {}

  void add_force(const Evaluation& e, Vector6& force) override {
    const auto& inf = s_.infinite();
    force.noalias() -= inf.damping * e.v + inf.stiffness * e.x;
    Eigen::Index offset = 0;
    for (const auto& entry : s_.entries()) {
      const int r = entry.realisation.order();
      force(entry.row) -= entry.realisation.c.dot(e.states.segment(offset, r));
      offset += r;
    }
  }

  void state_rate(const Evaluation& e, Eigen::Ref<Eigen::VectorXd> rate) override {
    Eigen::Index offset = 0;
    for (const auto& entry : s_.entries()) {
      const int r = entry.realisation.order();
      const double u = entry.velocity ? e.v(entry.column) : e.x(entry.column);
      rate.segment(offset, r).noalias() = entry.realisation.a * e.states.segment(offset, r);
      rate.segment(offset, r) += entry.realisation.b * u;
      offset += r;
    }
  }

 private:
  const memory::ShipStateSpace& s_;
};

}  // namespace

RadiationStateSpace::RadiationStateSpace(std::shared_ptr<const memory::ShipStateSpace> realisation)
    : realisation_(std::move(realisation)) {
  for (const auto& e : realisation_->entries()) {
    if (e.realisation.order() == 0) continue;
    fastest_ = std::max(fastest_, Eigen::EigenSolver<Eigen::MatrixXd>(e.realisation.a, false).eigenvalues().cwiseAbs().maxCoeff());
  }
}

std::unique_ptr<ForceModel::Run> RadiationStateSpace::start(const Vector6&, const Vector6&, double, std::size_t) const {
  return std::make_unique<StateSpaceRun>(*realisation_);
}

}  // namespace seastrip::timedomain
