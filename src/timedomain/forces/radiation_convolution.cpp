#include "seastrip/timedomain/forces/radiation_convolution.hpp"

#include <fmt/format.h>

#include <cmath>

#include "../convolution_history.hpp"

namespace seastrip::timedomain {
namespace {

using detail::history_sum;
using detail::KernelRun;

class ConvolutionRun final : public ForceModel::Run {
 public:
  ConvolutionRun(const memory::RadiationKernels& kernels, const Vector6& x0, double h, std::size_t steps)
      : k_(kernels), h_(h), active_(detail::active_entries(kernels)), start_position_(x0) {
    const auto sample = [&](int k, int j) {
      return [&, k, j](std::size_t lag, bool velocity) { return detail::kernel_sample(k_, k, j, lag, velocity); };
    };
    for (const auto& [k, j] : active_) {
      even_.push_back(detail::kernel_run(k, j, 0, k_.samples(), sample(k, j)));
      odd_.push_back(detail::kernel_run(k, j, 1, k_.samples(), sample(k, j)));
    }
    for (int j = 0; j < 6; ++j) {
      position_[j].reserve(steps + 2);
      velocity_[j].reserve(steps + 2);
      position_[j].push_back(x0(j));
      velocity_[j].push_back(0.0);
    }
  }

  // sums[o] = sum_m w_m (K_v(2 (n - m) + o) v_m + K_d(...) x_m), w = h inside, h/2 at m = 0 and
  // m = n (0 at m = n = 0); the stage's own part is added in add_force. The offset-0 sum needs no
  // pass of its own: it has the lags of the previous step's offset-2 sum, whose weights differ at
  // m = n - 1 only, so sums[0](n) = sums[2](n - 1) + h/2 (K(2) y_{n-1} + K(0) y_n).
  void step_starting(std::size_t n, bool half_steps) override {
    for (auto& sum : sums_) sum.setZero();
    if (n > 0) {
      sums_[0] = previous_offset2_;
      for (const auto& [k, j] : active_) {
        if (k_.samples() > 2) sums_[0](k) += 0.5 * h_ * term(k, j, 2, n - 1);
        sums_[0](k) += 0.5 * h_ * term(k, j, 0, n);
      }
    }
    for (std::size_t e = 0; e < active_.size(); ++e) {
      const auto [k, j] = active_[e];
      sums_[2](k) += history_sum(even_[e], 1, velocity_[j], position_[j], n, h_);
      if (half_steps) sums_[1](k) += history_sum(odd_[e], 0, velocity_[j], position_[j], n, h_);
    }
    previous_offset2_ = sums_[2];
  }

  void add_force(const Evaluation& e, Vector6& force) override {
    const auto offset = static_cast<std::size_t>(std::lround(2.0 * e.fraction));  // in kernel steps
    Vector6 f = -sums_[offset] - k_.infinite.damping * e.v - k_.infinite.stiffness * e.x;
    const auto add = [&](std::size_t lag, double weight, const Vector6& x, const Vector6& v) {
      if (lag >= k_.samples() || weight == 0.0) return;
      for (const auto& [k, j] : active_) {
        f(k) -= weight * (detail::kernel_sample(k_, k, j, lag, true) * v(j) + detail::kernel_sample(k_, k, j, lag, false) * x(j));
      }
    };
    add(offset, 0.5 * e.fraction * h_, start_position_, start_velocity_);
    add(0, 0.5 * e.fraction * h_, e.x, e.v);
    force += f;
  }

  void step_taken(std::size_t, const Vector6& x, const Vector6& v) override {
    start_position_ = x;
    start_velocity_ = v;
    for (int j = 0; j < 6; ++j) {
      position_[j].push_back(x(j));
      velocity_[j].push_back(v(j));
    }
  }

 private:
  // K(lag) y_m of entry (k, j) for the history index m.
  double term(int k, int j, std::size_t lag, std::size_t m) const {
    return detail::kernel_sample(k_, k, j, lag, true) * velocity_[j][m] + detail::kernel_sample(k_, k, j, lag, false) * position_[j][m];
  }

  const memory::RadiationKernels& k_;
  double h_;
  std::vector<std::pair<int, int>> active_;
  std::vector<KernelRun> even_, odd_;
  std::array<std::vector<double>, 6> position_, velocity_;  // the history, mode by mode
  std::array<Vector6, 3> sums_{};
  Vector6 previous_offset2_ = Vector6::Zero();
  Vector6 start_position_ = Vector6::Zero(), start_velocity_ = Vector6::Zero();  // the state at t_n
};

}  // namespace

RadiationConvolution::RadiationConvolution(std::shared_ptr<const memory::RadiationKernels> kernels) : kernels_(std::move(kernels)) {}

std::unique_ptr<ForceModel::Run> RadiationConvolution::start(const Vector6& x0, double time_step, std::size_t steps) const {
  return std::make_unique<ConvolutionRun>(*kernels_, x0, time_step, steps);
}

void RadiationConvolution::check(const RigidBodyOptions& options, IssueList& issues) const {
  if (std::abs(kernels_->time_step - 0.5 * options.time_step) > 1e-9 * options.time_step) {
    issues.add({"time domain", 0, "time_step", fmt::format("{:g}", options.time_step),
                fmt::format("the memory kernels must be sampled at half the time step ({:g} s), not {:g} s", 0.5 * options.time_step,
                            kernels_->time_step)});
  }
  if (kernels_->samples() < 2) issues.add({"time domain", 0, "radiation memory", "", "the kernels need at least 2 samples"});
}

}  // namespace seastrip::timedomain
