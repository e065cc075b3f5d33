#include "seastrip/timedomain/forces/radiation_convolution.hpp"

#include <fmt/format.h>

#include <cmath>

#include "../convolution_history.hpp"

namespace seastrip::timedomain {
namespace {

using detail::KernelRun;

// The memory integrals by product integration (convolution_history.hpp: the history linear
// over each step, the kernels linear between their samples at h/2, every product exact): the
// history points weigh the hat-filtered kernel, the oldest only its newer half-hat, the newest
// only its older one, and the stage's own segment [t_n, t_n + f h] (y linear from y_n to the
// stage's) is integrated in add_force. The time domain then has the kernels' own A(omega),
// B(omega) (memory::RadiationKernels::model_added_mass, model_damping) up to the interpolation of
// y over a step, O((omega h)^2 / 12) at omega, however much high-frequency content K carries
// (the trapezoidal rule on K(tau) y(t - tau) errs by K's own (omega_K h)^2).
class ConvolutionRun final : public ForceModel::Run {
 public:
  ConvolutionRun(const memory::RadiationKernels& kernels, const Vector6& x0, const Vector6& v0, double h, std::size_t steps)
      : k_(kernels), h_(h), active_(detail::active_entries(kernels)), start_position_(x0), start_velocity_(v0) {
    const auto filtered = [&](int k, int j) {
      return [&, k, j](std::size_t lag, bool velocity) {
        return detail::hat_filtered([&](std::size_t l) { return K(k, j, l, velocity); }, lag);
      };
    };
    for (const auto& [k, j] : active_) {
      even_.push_back(detail::kernel_run(k, j, 0, k_.samples() + 2, filtered(k, j)));
      odd_.push_back(detail::kernel_run(k, j, 1, k_.samples() + 2, filtered(k, j)));
    }
    for (std::size_t parity = 0; parity < 2; ++parity) {
      std::vector<const KernelRun*> runs;
      for (const auto& run : parity == 0 ? even_ : odd_) runs.push_back(&run);
      groups_[parity] = detail::group_by_history(runs);
      history_dots_[parity].resize(active_.size());
    }
    for (int j = 0; j < 6; ++j) {
      position_[j].reserve(steps + 2);
      velocity_[j].reserve(steps + 2);
      position_[j].push_back(x0(j));
      velocity_[j].push_back(v0(j));  // the history starts at t = 0 (nothing before it)
    }
  }

  ConvolutionRun(const ConvolutionRun&) = delete;  // groups_ point into even_ and odd_
  ConvolutionRun& operator=(const ConvolutionRun&) = delete;

  // sums[o](n) = sum_{m=1}^{n-1} h F(2 (n - m) + o) y_m + newer(2 n + o) y_0 + older(o) y_n for
  // n >= 1 (0 at n = 0). The offset-0 sum needs no pass of its own: it has the lags of the
  // previous step's offset-2 sum but for its newest point, sums[0](n) = sums[2](n - 1) +
  // newer(2) y_{n-1} + older(0) y_n.
  void step_starting(std::size_t n, bool half_steps) override {
    for (auto& sum : sums_) sum.setZero();
    if (n == 0) {
      previous_offset2_.setZero();
      return;
    }
    sums_[0] = previous_offset2_;
    form_history_dots(n, half_steps);
    for (std::size_t e = 0; e < active_.size(); ++e) {
      const auto [k, j] = active_[e];
      sums_[0](k) += newer(k, j, 2, n - 1) + older(k, j, 0, n);
      for (std::size_t o = 1; o <= 2; ++o) {
        if (o == 1 && !half_steps) continue;
        // The oldest point's older half lies before t = 0; the newest's newer half is the stage's.
        sums_[o](k) += history_dots_[o % 2][e] - older(k, j, 2 * n + o, 0) + older(k, j, o, n);
      }
    }
    previous_offset2_ = sums_[2];
  }

  void add_force(const Evaluation& e, Vector6& force) override {
    const auto offset = static_cast<std::size_t>(std::lround(2.0 * e.fraction));  // in kernel steps
    Vector6 f = -sums_[offset] - k_.infinite.damping * e.v - k_.infinite.stiffness * e.x;
    // The stage's segment: K linear over `offset` samples, y linear from the step's start.
    double start_weight[3] = {0.0, 0.0, 0.0}, stage_weight[3] = {0.0, 0.0, 0.0};  // per K(0), K(1), K(2)
    if (offset == 1) {
      start_weight[0] = h_ / 12.0, start_weight[1] = h_ / 6.0;
      stage_weight[0] = h_ / 6.0, stage_weight[1] = h_ / 12.0;
    } else if (offset == 2) {
      start_weight[0] = h_ / 24.0, start_weight[1] = h_ / 4.0, start_weight[2] = 5.0 * h_ / 24.0;
      stage_weight[0] = 5.0 * h_ / 24.0, stage_weight[1] = h_ / 4.0, stage_weight[2] = h_ / 24.0;
    }
    for (std::size_t lag = 0; lag <= offset; ++lag) {
      for (const auto& [k, j] : active_) {
        f(k) -= start_weight[lag] * (K(k, j, lag, true) * start_velocity_(j) + K(k, j, lag, false) * start_position_(j)) +
                stage_weight[lag] * (K(k, j, lag, true) * e.v(j) + K(k, j, lag, false) * e.x(j));
      }
    }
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
  // history_dots_[parity][e]: the history sum (detail::HistoryDots) of entry e's odd (offset 1)
  // or even (offset 2) run, formed group by group: the entries of one mode share its history's loads.
  void form_history_dots(std::size_t n, bool half_steps) {
    for (std::size_t o = 1; o <= 2; ++o) {
      if (o == 1 && !half_steps) continue;
      const std::size_t parity = o % 2;  // offset 1: the odd runs, offset 2: the even runs
      for (const auto& group : groups_[parity]) {
        group_dots_.resize(group.runs.size());
        dots_.compute(group.runs, o / 2, velocity_[group.column], position_[group.column], n, h_, group_dots_.data());
        for (std::size_t i = 0; i < group.runs.size(); ++i) history_dots_[parity][group.indices[i]] = group_dots_[i];
      }
    }
  }

  // K_v or K_d of entry (k, j) at a lag, 0 beyond the kernel's end.
  double K(int k, int j, std::size_t lag, bool velocity) const {
    return lag < k_.samples() ? detail::kernel_sample(k_, k, j, lag, velocity) : 0.0;
  }
  // The older (lags l .. l + 2) and newer (l .. l - 2) half-hat weights times history point m.
  double older(int k, int j, std::size_t l, std::size_t m) const {
    return detail::older_half_hat([&](std::size_t i) { return K(k, j, i, true); }, l, h_) * velocity_[j][m] +
           detail::older_half_hat([&](std::size_t i) { return K(k, j, i, false); }, l, h_) * position_[j][m];
  }
  double newer(int k, int j, std::size_t l, std::size_t m) const {
    return detail::newer_half_hat([&](std::size_t i) { return K(k, j, i, true); }, l, h_) * velocity_[j][m] +
           detail::newer_half_hat([&](std::size_t i) { return K(k, j, i, false); }, l, h_) * position_[j][m];
  }

  const memory::RadiationKernels& k_;
  double h_;
  std::vector<std::pair<int, int>> active_;
  std::vector<KernelRun> even_, odd_;
  std::array<std::vector<detail::RunGroup>, 2> groups_;  // [0] the even runs, [1] the odd runs
  std::array<std::vector<double>, 2> history_dots_;      // per entry, by parity as groups_
  detail::HistoryDots dots_;
  std::vector<double> group_dots_;
  std::array<std::vector<double>, 6> position_, velocity_;  // the history, mode by mode
  std::array<Vector6, 3> sums_{};
  Vector6 previous_offset2_ = Vector6::Zero();
  Vector6 start_position_ = Vector6::Zero(), start_velocity_ = Vector6::Zero();  // the state at t_n
};

}  // namespace

RadiationConvolution::RadiationConvolution(std::shared_ptr<const memory::RadiationKernels> kernels) : kernels_(std::move(kernels)) {}

std::unique_ptr<ForceModel::Run> RadiationConvolution::start(const Vector6& x0, const Vector6& v0, double time_step, std::size_t steps) const {
  return std::make_unique<ConvolutionRun>(*kernels_, x0, v0, time_step, steps);
}

void RadiationConvolution::check(const RigidBodyOptions& options, IssueList& issues) const {
  if (std::abs(kernels_->time_step - 0.5 * options.time_step) > 1e-9 * options.time_step) {
    issues.add({"time domain", 0, "time_step", fmt::format("{:g}", options.time_step),
                fmt::format("the memory kernels must be sampled at half the time step ({:g} s), not {:g} s", 0.5 * options.time_step,
                            kernels_->time_step)});
  }
  if (options.integrator == Integrator::adaptive) {
    issues.add({"time domain", 0, "integrator", "adaptive",
                "the radiation convolution integrates a history stored on the time-step grid, which the adaptive integrator "
                "leaves: use the state-space radiation engine, or rk4 / abm4"});
  }
  if (kernels_->samples() < 2) issues.add({"time domain", 0, "radiation memory", "", "the kernels need at least 2 samples"});
}

}  // namespace seastrip::timedomain
