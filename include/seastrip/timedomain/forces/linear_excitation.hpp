#pragma once
/// \file
/// The linear exciting force of regular wave components (Froude-Krylov and diffraction, or the
/// part of it a non-linear model leaves linear), in the frame of the body:
///
///   F(t) = r(t) sum_c a_c Re[X_c e^{i (omega_c t + phase_c)}],
///
/// X_c the force per unit wave amplitude at the component's (encounter) frequency omega_c
/// (seastrip's e^{+i omega t}, phase of the incident crest at the reference point), r(t) the
/// raised-cosine ramp. For the ship (6 degrees of freedom about O) and the section (3, about G).

#include <complex>
#include <vector>

#include "seastrip/timedomain/rigid_body.hpp"

namespace seastrip::timedomain {

template <int Dofs>
struct WaveForceComponent {
  double amplitude = 0.0;  ///< a [m]
  double omega = 0.0;      ///< frequency in the body's frame [rad/s] (signed encounter frequency)
  double phase = 0.0;      ///< [rad]: the incident elevation at the reference point is a cos(omega t + phase)
  /// X per unit wave amplitude [N/m, N m/m] (the section's per unit length too)
  Eigen::Matrix<std::complex<double>, Dofs, 1> force = Eigen::Matrix<std::complex<double>, Dofs, 1>::Zero();
};

/// r(t) = (1 - cos(pi t / T)) / 2 for t < T, else 1 (T = ramp_time; T <= 0: no ramp).
[[nodiscard]] double ramp_factor(double t, double ramp_time);

template <int Dofs>
class LinearWaveExcitation final : public BodyForceModel<Dofs> {
 public:
  using Component = WaveForceComponent<Dofs>;
  using typename BodyForceModel<Dofs>::Run;
  using typename BodyForceModel<Dofs>::Vector;

  LinearWaveExcitation(std::vector<Component> components, double ramp_time);
  [[nodiscard]] std::string name() const override { return "linear excitation"; }
  [[nodiscard]] std::unique_ptr<Run> start(const Vector& x0, const Vector& v0, double time_step, std::size_t steps) const override;
  /// The incident elevation at the reference point with the ramp (what the forces see) [m].
  [[nodiscard]] double elevation(double t) const;
  [[nodiscard]] const std::vector<Component>& components() const noexcept { return components_; }
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }

 private:
  std::vector<Component> components_;
  double ramp_time_ = 0.0;
};

using ExcitationComponent = WaveForceComponent<6>;
using LinearExcitation = LinearWaveExcitation<6>;
using SectionExcitationComponent = WaveForceComponent<3>;
using SectionExcitation = LinearWaveExcitation<3>;

extern template class LinearWaveExcitation<3>;
extern template class LinearWaveExcitation<6>;

}  // namespace seastrip::timedomain
