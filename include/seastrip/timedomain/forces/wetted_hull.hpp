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

/// A run of WettedHull as observers see it (Observation::runs): with `keep_station_forces` the
/// vertical force per metre on every hull station [N/m] (ShipWettedHull::forces) at the last
/// first-stage evaluation, i.e. at the state of the observed step, for the wave loads.
class WettedHullRun : public ForceModel::Run {
 public:
  [[nodiscard]] virtual const std::vector<double>& station_forces() const = 0;
};

class WettedHull final : public ForceModel {
 public:
  /// `linear_restoring` (the hull's C) stands for the model in the integrator's stability check.
  WettedHull(std::shared_ptr<const ShipWettedHull> hull, std::vector<HullWave> waves, double ramp_time, bool froude_krylov,
             Matrix6 linear_restoring, bool keep_station_forces = false);
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::unique_ptr<Run> start(const Vector6& x0, const Vector6& v0, double time_step, std::size_t steps) const override;
  [[nodiscard]] Matrix6 linear_stiffness() const override { return linear_restoring_; }

  [[nodiscard]] const ShipWettedHull& hull() const noexcept { return *hull_; }
  [[nodiscard]] const std::vector<HullWave>& waves() const noexcept { return waves_; }
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }
  [[nodiscard]] bool froude_krylov() const noexcept { return froude_krylov_; }
  [[nodiscard]] bool keeps_station_forces() const noexcept { return keep_station_forces_; }

 private:
  std::shared_ptr<const ShipWettedHull> hull_;
  std::vector<HullWave> waves_;
  double ramp_time_ = 0.0;
  bool froude_krylov_ = true;
  Matrix6 linear_restoring_;
  bool keep_station_forces_ = false;
};

}  // namespace seastrip::timedomain
