#pragma once
/// \file
/// The radiation force of a 6x6 memory (memory/radiation_kernels.hpp) by direct convolution over
/// the stored history:
///
///   F = -B_inf x' - C' x - int_0^t K_v(t - tau) x'(tau) d tau - int_0^t K_d(t - tau) x(tau) d tau,
///
/// with A_inf moved to the left-hand side. The integrals are product integrations: the history
/// linear over each step, the kernels (sampled at half the time step, so RK4's half-step stages
/// fall on samples) linear between samples, each product integrated exactly, so the time domain
/// reproduces the kernels' own A(omega), B(omega) (RadiationKernels::model_added_mass,
/// model_damping) to O((omega h)^2 / 12) whatever the kernels' high-frequency content. The
/// history part does not depend on the stage and is formed once per step as dot products of each
/// active entry's reversed even- or odd-lag hat-filtered samples with the history of its mode.
/// Cost per step O(active entries x window / h).

#include <memory>

#include "seastrip/memory/radiation_kernels.hpp"
#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

class RadiationConvolution final : public ForceModel {
 public:
  explicit RadiationConvolution(std::shared_ptr<const memory::RadiationKernels> kernels);
  [[nodiscard]] std::string name() const override { return "radiation memory (convolution)"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, const Vector6& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 added_inertia() const override { return kernels_->infinite.added_mass; }
  [[nodiscard]] Matrix6 linear_stiffness() const override { return kernels_->infinite.stiffness; }
  [[nodiscard]] Matrix6 linear_damping() const override { return kernels_->infinite.damping; }
  /// The kernels must be sampled at half the time step.
  void check(const RigidBodyOptions& options, IssueList& issues) const override;
  [[nodiscard]] const memory::RadiationKernels& kernels() const noexcept { return *kernels_; }

 private:
  std::shared_ptr<const memory::RadiationKernels> kernels_;
};

}  // namespace seastrip::timedomain
