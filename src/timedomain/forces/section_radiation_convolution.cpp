#include "seastrip/timedomain/forces/section_radiation_convolution.hpp"

#include <fmt/format.h>

#include <cmath>

#include "../section_history.hpp"

namespace seastrip::timedomain {
namespace {

class SectionConvolutionRun final : public SectionForceModel::Run {
 public:
  SectionConvolutionRun(const std::array<std::unique_ptr<detail::HatWeights>, 9>& weights, std::size_t memory_length,
                        std::size_t steps, double h, const std::function<Vector3(double)>& past, const Vector3& v0)
      : weights_(weights), history_(memory_length, steps, h, past), current_(v0) {
    history_.store(0, v0);
  }

  void step_starting(std::size_t n, bool half_steps) override {
    for (int kj = 0; kj < 9; ++kj) {
      if (weights_[kj]) sums_[kj] = history_.sums(*weights_[kj], kj % 3, n, half_steps);
    }
  }

  void add_force(const SectionEvaluation& e, Vector3& force) override {
    for (int kj = 0; kj < 9; ++kj) {
      if (!weights_[kj]) continue;
      force(kj / 3) -= detail::convolution_at(e.fraction, sums_[kj], *weights_[kj], e.v(kj % 3), current_(kj % 3));
    }
  }

  void step_taken(std::size_t n, const Vector3&, const Vector3& v) override {
    history_.store(n + 1, v);
    current_ = v;
  }

 private:
  const std::array<std::unique_ptr<detail::HatWeights>, 9>& weights_;
  detail::SectionVelocityHistory history_;
  std::array<std::array<double, 3>, 9> sums_{};
  Vector3 current_;  // v_n during step n
};

}  // namespace

SectionRadiationConvolution::SectionRadiationConvolution(std::shared_ptr<const memory::RetardationFunctions> kernels,
                                                         double time_step, std::function<Vector3(double)> past_velocity)
    : kernels_(std::move(kernels)), time_step_(time_step), past_velocity_(std::move(past_velocity)) {
  memory_length_ = static_cast<std::size_t>(std::ceil(kernels_->cutoff_time() / time_step_)) + 1;
  for (int kj = 0; kj < 9; ++kj) {
    if (!kernels_->active(kj / 3, kj % 3)) continue;
    const auto kernel = [&](double t) { return (*kernels_)(t)(kj / 3, kj % 3); };
    weights_[kj] = std::make_unique<detail::HatWeights>(
        detail::hat_kernel_weights(kernel, kernels_->cutoff_time(), kernels_->time_step(), time_step_, memory_length_));
  }
}

SectionRadiationConvolution::~SectionRadiationConvolution() = default;

std::unique_ptr<SectionForceModel::Run> SectionRadiationConvolution::start(const Vector3&, const Vector3& v0, double time_step,
                                                                          std::size_t steps) const {
  return std::make_unique<SectionConvolutionRun>(weights_, memory_length_, steps, time_step, past_velocity_, v0);
}

void SectionRadiationConvolution::check(const SectionBodyOptions& options, IssueList& issues) const {
  if (std::abs(options.time_step - time_step_) > 1e-12 * time_step_) {
    issues.add({"time domain", 0, "time_step", fmt::format("{:g}", options.time_step),
                fmt::format("the convolution weights were made for a step of {:g} s", time_step_)});
  }
  if (options.integrator == Integrator::adaptive) {
    issues.add({"time domain", 0, "integrator", "adaptive",
                "the adaptive integrator needs the state-space radiation engine (the convolution needs a uniform "
                "velocity history)"});
  }
}

}  // namespace seastrip::timedomain
