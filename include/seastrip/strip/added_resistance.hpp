#pragma once
/// \file
/// Added resistance of a ship in regular waves by the radiated-energy method of Gerritsma &
/// Beukelman (1972): the energy the ship's vertical motion relative to the water radiates in
/// one encounter period is the work the added resistance does over one wavelength,
///
///   R_aw = -(k cos beta / (2 omega_e)) sum_stations w_s b*_33(x) |V_z(x)|^2,
///   b*_33 = b_33(omega_e) - U d a_33 / dx,
///   V_z = (i omega_e - U d/dx) (heave(x) - zeta*(x)),  heave(x) = eta3 - x eta5 (strip/ship.hpp),
///
/// per unit squared wave amplitude [N/m^2], zeta*(x) = e^{-k T_m(x)} e^{-i k x cos beta} the
/// Smith-corrected incident elevation at the station (T_m = immersed area / waterline beam) and
/// (i omega_e - U d/dx) zeta* = i omega zeta*, the water's vertical velocity. The factor
/// -cos beta extends the head-sea method to oblique waves (Loukakis & Sclavounos 1978); it is
/// a long-to-intermediate-wave method: the short-wave reflection off the bow is
/// added_resistance_short_wave.

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

/// R_aw [N per m^2 of wave amplitude] of a solved condition (its motions and the per-station
/// coefficients of compute_hydrodynamics); 0 for an invalid condition.
[[nodiscard]] double added_resistance_gerritsma_beukelman(const ShipModel& ship, const ConditionResult& result);

/// The added resistance of short waves reflected at the bow (Faltinsen, Minsaas, Liapis &
/// Skjordal 1980) [N per m^2 of wave amplitude]: each element dl of the waterline the wave
/// reaches (outward normal n, unit tangent t, n . d < 0 for the propagation direction d) is a wall
/// reflecting it,
///
///   R = (rho g / 2) alpha_d sum [ (n . d)^2 + (2 omega U / g)(1 + t_x (t . d)) ] n_x dl,
///
/// with the draught factor alpha_d = pi^2 I1^2(k T) / (pi^2 I1^2(k T) + K1^2(k T)) (Fujii &
/// Takahashi 1975; the part of the wave that does not pass under the keel). The waterline is the
/// stations' half-breadths closed to the centreline at the hull's ends (a flat bow or transom is
/// a transverse element); both sides.
[[nodiscard]] double added_resistance_short_wave(const ShipModel& ship, const ConditionResult& result);

/// The mean horizontal loads of the short waves the waterline reflects (Faltinsen et al. 1980,
/// who give the same integrand for the force's three horizontal components), per unit squared
/// wave amplitude, in the ship frame:
///
///   (F_x, F_y, M_z) = -(rho g / 2) alpha_d sum [ (n . d)^2 + (2 omega U / g)(1 + t_x (t . d)) ] (n_x, n_y, x n_y - y n_x) dl,
///
/// the yaw moment about O with (x, y) the element's midpoint. R_awr = -F_x
/// (added_resistance_short_wave). In beam seas on a wall-sided hull F_y tends to (rho g / 2) L:
/// the 2D wall. This is the reflection part only: the transverse drift of the ship's own motions,
/// which dominates in waves longer than the beam, is not in it.
struct ReflectionDrift {
  double surge = 0.0;  ///< F_x [N per m^2 of wave amplitude]
  double sway = 0.0;   ///< F_y [N/m^2]
  double yaw = 0.0;    ///< M_z about O [N m/m^2]
};
[[nodiscard]] ReflectionDrift short_wave_drift(const ShipModel& ship, const ConditionResult& result);

/// The mean horizontal wave loads of a solved condition, each computed once: R_aw (radiated energy
/// plus reflection, as added_resistance), the reflection's part of it and the reflection's loads.
struct MeanWaveLoads {
  double added_resistance = 0.0;             ///< R_aw [N per m^2 of wave amplitude]
  double added_resistance_reflection = 0.0;  ///< its short-wave reflection part, -reflection.surge
  ReflectionDrift reflection;
};
[[nodiscard]] MeanWaveLoads mean_wave_loads(const ShipModel& ship, const ConditionResult& result);

/// R_aw of a solved condition: the radiated-energy part plus the short-wave reflection, the sum
/// ITTC's procedure 7.5-02-07-02.2 (2014) uses (R_awm + R_awr); each vanishes where the other
/// dominates (the reflection in long waves by alpha_d, the radiation in short waves by e^{-k T_m}).
[[nodiscard]] double added_resistance(const ShipModel& ship, const ConditionResult& result);

/// The non-dimensional sigma_aw = R_aw / (rho g B^2 / L) [-] per unit squared amplitude.
[[nodiscard]] double added_resistance_coefficient(const ShipModel& ship, double added_resistance);

}  // namespace seastrip::strip
