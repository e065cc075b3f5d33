#include "seastrip/timedomain/forces/section_radiation_state_space.hpp"

#include <Eigen/Dense>

namespace seastrip::timedomain {
namespace {

class SectionStateSpaceRun final : public SectionForceModel::Run {
 public:
  explicit SectionStateSpaceRun(const memory::StateSpaceRadiation& s) : s_(s) {}

  void add_force(const SectionEvaluation& e, Vector3& force) override {
    Eigen::Index offset = 0;
    for (int kj = 0; kj < 9; ++kj) {
      const auto& entry = s_.entry(kj / 3, kj % 3);
      const int r = entry.order();
      if (r == 0) continue;
      force(kj / 3) -= entry.c.dot(e.states.segment(offset, r));
      offset += r;
    }
  }

  void state_rate(const SectionEvaluation& e, Eigen::Ref<Eigen::VectorXd> rate) override {
    Eigen::Index offset = 0;
    for (int kj = 0; kj < 9; ++kj) {
      const auto& entry = s_.entry(kj / 3, kj % 3);
      const int r = entry.order();
      if (r == 0) continue;
      rate.segment(offset, r).noalias() = entry.a * e.states.segment(offset, r);
      rate.segment(offset, r) += entry.b * e.v(kj % 3);
      offset += r;
    }
  }

 private:
  const memory::StateSpaceRadiation& s_;
};

}  // namespace

SectionRadiationStateSpace::SectionRadiationStateSpace(std::shared_ptr<const memory::StateSpaceRadiation> realisation,
                                                       Matrix3 added_mass_infinite, std::optional<PeriodicVelocity> start_in)
    : realisation_(std::move(realisation)), added_mass_infinite_(std::move(added_mass_infinite)), start_in_(std::move(start_in)) {
  for (int kj = 0; kj < 9; ++kj) {
    const auto& e = realisation_->entry(kj / 3, kj % 3);
    if (e.order() == 0) continue;
    fastest_ = std::max(fastest_, Eigen::EigenSolver<Eigen::MatrixXd>(e.a, false).eigenvalues().cwiseAbs().maxCoeff());
  }
}

std::unique_ptr<SectionForceModel::Run> SectionRadiationStateSpace::start(const Vector3&, const Vector3&, double, std::size_t) const {
  return std::make_unique<SectionStateSpaceRun>(*realisation_);
}

void SectionRadiationStateSpace::initial_states(Eigen::Ref<Eigen::VectorXd> states) const {
  states.setZero();
  if (!start_in_) return;
  using complex = std::complex<double>;
  Eigen::Index offset = 0;
  for (int kj = 0; kj < 9; ++kj) {
    const auto& e = realisation_->entry(kj / 3, kj % 3);
    const int r = e.order();
    if (r == 0) continue;
    const Eigen::MatrixXcd system = complex(0.0, start_in_->omega) * Eigen::MatrixXcd::Identity(r, r) - e.a.cast<complex>();
    states.segment(offset, r) = system.partialPivLu().solve(e.b.cast<complex>() * start_in_->amplitude(kj % 3)).real();
    offset += r;
  }
}

}  // namespace seastrip::timedomain
