#pragma once
/// \file
/// Hydrostatics of a hull in a loading condition, and its righting-arm (GZ) curve.
///
/// Integrals along the length use the station offsets and `longitudinal_weights` (uneven
/// Simpson). Sectional quantities are exact for the piecewise-linear offsets. Positions are in
/// the ship frame (docs/conventions.md): x from midship (forward +), z from the still waterline
/// at midship (up +); the K-values (KB, KM) are above the baseline.

#include <string>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/geometry/hull.hpp"

namespace seastrip::geometry {

/// Hydrostatic particulars (upright, in the given loading condition).
struct Hydrostatics {
  double volume = 0.0;              ///< displaced volume [m^3]
  double displacement = 0.0;        ///< rho * volume [kg]
  double lcb = 0.0;                 ///< x of the centre of buoyancy from midship [m]
  double vcb = 0.0;                 ///< z of the centre of buoyancy from the waterline [m] (< 0)
  double kb = 0.0;                  ///< centre of buoyancy above base [m]
  double waterplane_area = 0.0;     ///< [m^2]
  double lcf = 0.0;                 ///< x of the centre of flotation from midship [m]
  double waterplane_inertia_transverse = 0.0;    ///< I_T about the centreline [m^4]
  double waterplane_inertia_longitudinal = 0.0;  ///< I_L about the centre of flotation [m^4]
  double bm_transverse = 0.0;       ///< BM_T = I_T / V [m]
  double bm_longitudinal = 0.0;     ///< BM_L = I_L / V [m]
  double km_transverse = 0.0;       ///< KB + BM_T [m]
  double km_longitudinal = 0.0;     ///< KB + BM_L [m]
  double kg = 0.0;                  ///< given KG [m above base]
  double gm_transverse = 0.0;       ///< KM_T - KG [m]
  double gm_longitudinal = 0.0;     ///< KM_L - KG [m]
  double length = 0.0;              ///< Lpp [m]
  double beam = 0.0;                ///< largest waterline beam [m]
  double draft = 0.0;               ///< midship draft [m]
  double midship_area = 0.0;        ///< immersed area at x = Lpp/2 [m^2]
  double block_coefficient = 0.0;   ///< Cb = V / (Lpp B T)
  double midship_coefficient = 0.0; ///< Cm = A_M / (B T)
  double waterplane_coefficient = 0.0;  ///< Cwp = A_WP / (Lpp B)
  double prismatic_coefficient = 0.0;   ///< Cp = Cb / Cm
  double wetted_surface = 0.0;      ///< sum of station girths along x (no transom face) [m^2]
  int immersed_stations = 0;        ///< stations with an immersed section
};

/// Hydrostatics of `hull` in `loading` with centre of gravity KG [m above base].
[[nodiscard]] Hydrostatics compute_hydrostatics(const Hull& hull, const LoadingCondition& loading, double kg,
                                                double water_density = default_water_density);

/// Fixed-width text table of the hydrostatics (for the terminal).
[[nodiscard]] std::string format_hydrostatics(const Hydrostatics& h);

/// One point of the GZ curve.
struct RightingArm {
  double heel_deg = 0.0;   ///< heel angle (starboard down +) [deg]
  double gz = 0.0;         ///< righting arm [m], > 0 restoring
  double sinkage = 0.0;    ///< downward displacement of the midship waterline point [m]
  double trim_deg = 0.0;   ///< pitch angle, bow down + [deg]
  double displacement_error = 0.0;  ///< relative volume error left by the equilibrium iteration
  bool deck_immersed = false;       ///< the waterline crosses the deck at some station
};

/// GZ curve at the given heel angles, with free sinkage and trim at constant displacement (the
/// upright volume of `loading`) and the centre of gravity at (lcg from midship, KG). Each station's
/// closed contour (deck watertight) is clipped by the inclined waterplane; roll then pitch (Euler
/// angles, x then y). Throws NumericalError if the equilibrium iteration fails at some heel.
[[nodiscard]] std::vector<RightingArm> righting_arm_curve(const Hull& hull, const LoadingCondition& loading,
                                                          double kg, double lcg,
                                                          const std::vector<double>& heel_deg);

}  // namespace seastrip::geometry
