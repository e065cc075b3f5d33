#pragma once
/// \file
/// Buoyancy minus weight, and optionally the incident-wave (Froude-Krylov) pressure, integrated
/// over the exact instantaneous wetted hull (timedomain/ship_wetted_hull.hpp): the non-linear
/// replacement of the linear restoring C x (and of the linear Froude-Krylov force, which the
/// excitation model must then leave out; surge keeps its linear Froude-Krylov force, which the
/// strips do not carry).

#include <memory>
#include <vector>

#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/ship_wetted_hull.hpp"

namespace seastrip::timedomain {

/// A regular incident-wave component as the hull sees it: elevation a cos(omega t + phase - k (x
/// cos(beta) + y sin(beta))) in the body's frame.
struct HullWave {
  double amplitude = 0.0;    ///< [m]
  double wave_number = 0.0;  ///< k [rad/m]
  double omega = 0.0;        ///< (encounter) frequency [rad/s]
  double phase = 0.0;        ///< [rad]
  double heading_deg = 180.0;
};

class WettedHull final : public ForceModel {
 public:
  /// `linear_restoring` (the hull's C) stands for the model in the integrator's stability check.
  WettedHull(std::shared_ptr<const ShipWettedHull> hull, std::vector<HullWave> waves, double ramp_time, bool froude_krylov,
             Matrix6 linear_restoring);
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 linear_stiffness() const override { return linear_restoring_; }

  [[nodiscard]] const ShipWettedHull& hull() const noexcept { return *hull_; }
  [[nodiscard]] const std::vector<HullWave>& waves() const noexcept { return waves_; }
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }
  [[nodiscard]] bool froude_krylov() const noexcept { return froude_krylov_; }

 private:
  std::shared_ptr<const ShipWettedHull> hull_;
  std::vector<HullWave> waves_;
  double ramp_time_ = 0.0;
  bool froude_krylov_ = true;
  Matrix6 linear_restoring_;
};

}  // namespace seastrip::timedomain
