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
/// a long-to-intermediate-wave method: the short-wave reflection off the bow is not in it.

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

/// R_aw [N per m^2 of wave amplitude] of a solved condition (its motions and the per-station
/// coefficients of compute_hydrodynamics); 0 for an invalid condition.
[[nodiscard]] double added_resistance_gerritsma_beukelman(const ShipModel& ship, const ConditionResult& result);

/// The non-dimensional sigma_aw = R_aw / (rho g B^2 / L) [-] per unit squared amplitude.
[[nodiscard]] double added_resistance_coefficient(const ShipModel& ship, double added_resistance);

}  // namespace seastrip::strip
