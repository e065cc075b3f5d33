#pragma once
/// \file
/// Hydrostatic and Froude-Krylov forces on a ship over its exact instantaneous wetted surface,
/// strip by strip (seed thesis 8.4): every hull station (its real outline up to the deck) is
/// displaced by the ship's motions, clipped by the incident-wave surface across it (a straight
/// line through the elevations at its two sides) and the pressures rho g (-z) and the incident
/// dynamic pressure rho g a e^{kz} cos(...) are integrated over its wetted part; the section
/// forces are summed along x with the hull's integration weights. Minus the weight, this is the
/// non-linear replacement of the linear restoring C eta (and, with Froude-Krylov, of the linear
/// Froude-Krylov excitation).
///
/// Kinematics (documented sequence): the station at x (from midship) is moved by
/// sway eta2 + x sin(eta6), heave eta3 - x sin(eta5) and rolled by eta4 about the ship's x axis
/// through O; the station plane stays vertical (strip approximation). Moments about O: F4 the
/// section moments, F5 = -sum (x + z_c sin(eta5)) f_z with z_c the height of the wetted area's
/// centroid above O (the fore-aft shift of buoyancy of a pitched hull, the V z_B of C55),
/// F6 = sum x f_y.

#include <vector>

#include "seastrip/strip/ship.hpp"
#include "seastrip/timedomain/wetted_section.hpp"

namespace seastrip::timedomain {

/// A regular incident-wave component as the ship sees it at time t (frame moving with the ship):
/// elevation a cos(omega_e t + phase - k (x cos(beta) + y sin(beta))).
struct IncidentComponent {
  double amplitude = 0.0;   ///< [m], ramp included
  double wave_number = 0.0; ///< [rad/m]
  double cos_heading = -1.0;
  double sin_heading = 0.0;
  double phase_at_origin = 0.0;  ///< omega_e t + phase [rad]
};

struct WettedHullForces {
  strip::Vector6 hydrostatic = strip::Vector6::Zero();   ///< buoyancy minus weight [N, N m] about O
  strip::Vector6 froude_krylov = strip::Vector6::Zero(); ///< incident dynamic pressure [N, N m]
  bool deck_wet = false;
};

class ShipWettedHull {
 public:
  /// `panels_per_station` <= 0 uses each station's offsets as they are (exact for the polygon).
  explicit ShipWettedHull(const strip::ShipModel& ship, int panels_per_station = 0);

  /// Forces for the motions of O `eta` (surge..yaw; angles in rad) in the incident waves
  /// `components` (empty: still water); `froude_krylov` = false skips the dynamic pressure.
  /// `station_vertical_force`, when given, receives per hull station (Hull::stations() order) the
  /// vertical force per metre of the hydrostatic and (if selected) Froude-Krylov pressures [N/m],
  /// 0 for stations out of the water, for the wave loads.
  [[nodiscard]] WettedHullForces forces(const strip::Vector6& eta, const std::vector<IncidentComponent>& components,
                                        bool froude_krylov, std::vector<double>* station_vertical_force = nullptr) const;

 private:
  struct Station {
    std::size_t hull_index = 0;
    double x = 0.0;       ///< from midship [m]
    double weight = 0.0;  ///< integration weight [m]
    double half_width = 0.0;  ///< largest half-breadth, for the free-surface line [m]
    double height_above_origin = 0.0;  ///< still water line of the station above O's plane [m]
    WettedSection section;
  };
  std::vector<Station> stations_;
  std::size_t hull_station_count_ = 0;
  double weight_force_ = 0.0;   ///< m g [N]
  strip::Vector3 centre_of_gravity_;
  double water_density_ = 0.0, gravity_ = 0.0;
};

}  // namespace seastrip::timedomain
