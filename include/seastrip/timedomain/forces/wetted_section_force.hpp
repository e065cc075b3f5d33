#pragma once
/// \file
/// Buoyancy minus weight, and optionally the incident-wave (Froude-Krylov) pressure, integrated
/// over the exact instantaneous wetted section (timedomain/wetted_section.hpp), clipped by the
/// free surface at the section's sides: still water, the incident wave, or the incident plus the
/// diffracted and the radiated waves (`FreeSurfaceModel::full`; the radiated elevation is a
/// convolution of the elevation responses with the velocity history, memory::ElevationResponses).
/// The non-linear replacement of the linear restoring C x (then leave out the linear spring) and
/// of the linear Froude-Krylov force (then leave it out of the excitation), so nothing is
/// counted twice. Warns once, with the time, when the deck edge goes under water.

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include "seastrip/memory/retardation.hpp"
#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/simulation.hpp"
#include "seastrip/timedomain/wetted_section.hpp"

namespace seastrip::timedomain {

namespace detail {
struct HatWeights;
}

/// A regular incident-wave component as the section sees it, with its linear diffracted
/// elevation at the two sides per unit amplitude (e^{+i omega t}).
struct SectionWave {
  double amplitude = 0.0;    ///< [m]
  double omega = 0.0;        ///< [rad/s]
  double phase = 0.0;        ///< [rad]: the incident elevation at the origin is a cos(omega t + phase)
  double wave_number = 0.0;  ///< k of the water depth [rad/m]
  std::array<std::complex<double>, 2> diffracted_side{};  ///< starboard, port
};

struct WettedSectionOptions {
  bool hydrostatics = true;    ///< buoyancy minus weight (else only the Froude-Krylov force)
  bool froude_krylov = false;  ///< the incident-wave pressure over the wetted section
  FreeSurfaceModel free_surface = FreeSurfaceModel::full;
  std::array<double, 2> side_y{-1.0, 1.0};  ///< y of the starboard and port waterline points [m]
  double sin_heading = 1.0;                 ///< sin(beta) of the waves' direction
  double water_depth = 0.0;                 ///< [m]; deep water above waves::deep_water
  double water_density = 1025.0, gravity = 9.81;
  double weight = 0.0;     ///< m g of the section [N/m]
  double ramp_time = 0.0;  ///< raised-cosine ramp of the wave amplitudes [s]
};

class WettedSectionForce final : public SectionForceModel {
 public:
  /// With FreeSurfaceModel::full and hydrostatics, `elevation` (the radiated-elevation responses,
  /// sampled for memory length `memory_length` at time step `time_step`) and `past_velocity`
  /// (t < 0, as SectionRadiationConvolution) are needed; `linear_restoring` stands for the model
  /// in the integrator's stability check.
  WettedSectionForce(std::shared_ptr<const WettedSection> section, std::vector<SectionWave> waves, WettedSectionOptions options,
                     Matrix3 linear_restoring, std::shared_ptr<const memory::ElevationResponses> elevation = {},
                     double time_step = 0.0, std::size_t memory_length = 0, std::function<Vector3(double)> past_velocity = {});
  ~WettedSectionForce() override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::unique_ptr<Run> start(const Vector3& x0, const Vector3& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix3 linear_stiffness() const override { return linear_restoring_; }
  /// The radiated elevation is a convolution over the history on the step grid.
  void check(const SectionBodyOptions& options, IssueList& issues) const override;

  [[nodiscard]] bool radiated_elevation() const noexcept {
    return options_.hydrostatics && options_.free_surface == FreeSurfaceModel::full;
  }
  [[nodiscard]] const WettedSection& section() const noexcept { return *section_; }
  [[nodiscard]] const std::vector<SectionWave>& waves() const noexcept { return waves_; }
  [[nodiscard]] const WettedSectionOptions& options() const noexcept { return options_; }

 private:
  std::shared_ptr<const WettedSection> section_;
  std::vector<SectionWave> waves_;
  WettedSectionOptions options_;
  Matrix3 linear_restoring_;
  double time_step_ = 0.0;
  std::size_t memory_length_ = 0;
  std::function<Vector3(double)> past_velocity_;
  std::array<std::unique_ptr<detail::HatWeights>, 6> elevation_weights_;  ///< side s, mode j: 3 s + j
};

}  // namespace seastrip::timedomain
