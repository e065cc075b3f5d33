#pragma once
/// \file
/// The radiation memory of a section by direct convolution over its stored velocity history
/// (Cummins 1962; seed thesis chapter 5):
///
///   F_k = -sum_j int_0^t K_kj(t - tau) x_j'(tau) d tau,
///
/// with A_inf moved to the left-hand side. The velocity is linear between the step nodes and
/// each kernel is integrated exactly against that hat basis (Simpson at the kernel's own
/// sampling), so results do not depend on the step beyond the integrator's error; RK4's
/// half-step stages have their own node set. Cost per step O(active entries x window / h).
/// Needs the fixed-step integrators (rk4, abm4).

#include <Eigen/Core>
#include <functional>
#include <memory>

#include "seastrip/memory/retardation.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

namespace detail {
struct HatWeights;
}

class SectionRadiationConvolution final : public SectionForceModel {
 public:
  /// The weights for time step `time_step` [s]; `past_velocity(t)` for t < 0 prefills the
  /// history (empty: at rest before t = 0).
  SectionRadiationConvolution(std::shared_ptr<const memory::RetardationFunctions> kernels, double time_step,
                              std::function<Vector3(double)> past_velocity = {});
  ~SectionRadiationConvolution() override;
  [[nodiscard]] std::string name() const override { return "radiation memory (convolution)"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector3& x0, const Vector3& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix3 added_inertia() const override { return kernels_->added_mass_infinite(); }
  /// The weights were made for one time step, and the history needs a fixed-step integrator.
  void check(const SectionBodyOptions& options, IssueList& issues) const override;
  /// Nodes of history covering the kernels' cut-off: ceil(T_c / h) + 1.
  [[nodiscard]] std::size_t memory_length() const noexcept { return memory_length_; }

 private:
  std::shared_ptr<const memory::RetardationFunctions> kernels_;
  double time_step_;
  std::function<Vector3(double)> past_velocity_;
  std::size_t memory_length_ = 0;
  std::array<std::unique_ptr<detail::HatWeights>, 9> weights_;  ///< per active entry kj = 3 k + j
};

}  // namespace seastrip::timedomain
