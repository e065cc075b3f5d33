#pragma once
/// \file
/// The mean sway drift force and yaw drift moment of a ship at zero speed in beam seas, as the sum
/// of its sections' 2D far-field drift forces (Maruo 1960; bem2d/drift.hpp). Each station's
/// section moves with s = P(x) eta (strip/ship.hpp) and sends back the reflected wave R(x) and on
/// the transmitted wave T(x) (scattered plus radiated, incident included); then
///
///   f_y(x) = d (rho g / 4)(1 + |R|^2 - |T|^2),   F_y = sum_s w_s f_y(x_s),   M_z = sum_s w_s x_s f_y(x_s),
///
/// per unit squared wave amplitude, d = +1 for waves travelling towards port (90 deg), -1 towards
/// starboard (270 deg). This is strip theory's 2D flow: the ends' 3D waves are left out, so it
/// suits long ships. It includes the ship's motions and, in short waves, the full reflection of a
/// wall-sided hull, (rho g / 2) L. docs/theory/strip-theory.md, section 11.

#include <optional>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

struct BeamSeaDrift {
  double sway = 0.0;  ///< F_y [N per m^2 of wave amplitude]
  double yaw = 0.0;   ///< M_z about O [N m/m^2]
  /// sum_s w_s (1 - |R|^2 - |T|^2) [m]: the wave energy the sections take out, as a length; zero
  /// for a ship without viscous damping, springs or dampers besides the waves' (energy balance).
  double absorbed_length = 0.0;
};

/// For every condition of `results` (solved, with motions) at zero speed and heading 90 or 270
/// deg: its beam-sea drift loads; nullopt for every other condition. The sections are solved again
/// at each such wave frequency (in parallel over stations).
[[nodiscard]] std::vector<std::optional<BeamSeaDrift>> beam_sea_drift(const ShipModel& ship, const std::vector<ConditionResult>& results);

}  // namespace seastrip::strip
