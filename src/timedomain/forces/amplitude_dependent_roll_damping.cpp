#include "seastrip/timedomain/forces/amplitude_dependent_roll_damping.hpp"

#include <algorithm>
#include <cmath>

#include "seastrip/core/constants.hpp"

namespace seastrip::timedomain {
namespace {

class AmplitudeDampingRun final : public SectionForceModel::Run {
 public:
  AmplitudeDampingRun(const AmplitudeDependentRollDamping& model, const Vector3& x0, double h, std::size_t steps)
      : model_(model), per_period_(static_cast<std::size_t>(std::lround(2.0 * pi / model.omega() / h))),
        damping_(model.damping(model.initial_amplitude())) {
    roll_.reserve(steps + 1);
    roll_.push_back(x0(2));
  }

  void add_force(const SectionEvaluation& e, Vector3& force) override { force(2) -= damping_ * e.v(2); }

  // Half the peak-to-peak roll over the last wave period (the thesis' estimate), once per step.
  void step_taken(std::size_t n, const Vector3& x, const Vector3&) override {
    roll_.push_back(x(2));
    const std::size_t now = n + 1;
    if (now < per_period_) return;
    const auto [low, high] = std::minmax_element(roll_.begin() + static_cast<long>(now - per_period_), roll_.end());
    damping_ = model_.damping(0.5 * (*high - *low));
  }

 private:
  const AmplitudeDependentRollDamping& model_;
  std::size_t per_period_;
  double damping_;
  std::vector<double> roll_;
};

}  // namespace

AmplitudeDependentRollDamping::AmplitudeDependentRollDamping(roll::RollDampingModel model, roll::SectionParticulars section,
                                                             double omega, double water_density, double initial_amplitude)
    : model_(std::move(model)), section_(std::move(section)), omega_(omega), water_density_(water_density),
      initial_amplitude_(initial_amplitude) {}

double AmplitudeDependentRollDamping::damping(double roll_amplitude) const {
  return model_.evaluate(section_, roll_amplitude, omega_, water_density_).viscous();
}

std::unique_ptr<SectionForceModel::Run> AmplitudeDependentRollDamping::start(const Vector3& x0, const Vector3&, double time_step,
                                                                            std::size_t steps) const {
  return std::make_unique<AmplitudeDampingRun>(*this, x0, time_step, steps);
}

Matrix3 AmplitudeDependentRollDamping::linear_damping() const {
  Matrix3 b = Matrix3::Zero();
  b(2, 2) = damping(initial_amplitude_);
  return b;
}

void AmplitudeDependentRollDamping::check(const SectionBodyOptions& options, IssueList& issues) const {
  if (options.integrator == Integrator::adaptive) {
    issues.add({"time domain", 0, "viscous_roll", "amplitude-dependent",
                "the amplitude-dependent roll damping tracks roll extremes per step: use rk4 / abm4 or the quadratic model"});
  }
}

}  // namespace seastrip::timedomain
