#pragma once
/// \file
/// First-order pressure transfer functions on the hull of a strip-theory ship: at chosen points
/// and, on request, at the midpoint of every hull panel of every immersed station.
///
/// Per unit wave amplitude [Pa/m], e^{i omega_e t} in the frame moving with the ship, phase
/// reference the incident crest at O at t = 0 (as the motions, docs/conventions.md). At a point
/// (x, y, z) of the hull fixed to the ship, of the station at x:
///
///   p = p_I + p_D + p_R + p_S,
///   p_I  the incident wave's pressure, rho g e^{k z} e^{-i k (x cos beta + y sin beta)};
///   p_D  the 2D diffracted wave's pressure at |omega_e| with the incident phase at the station;
///   p_R  = sum_j p_j(y, z) s_j,  s = (P(x) - (U / (i omega_e)) P') eta, the section motions
///        whose velocity i omega_e s is STF's V (strip/ship.hpp), p_j the 2D radiation pressure
///        per unit motion of mode j (bem2d::HullPressures);
///   p_S  = -rho g (eta3 + y eta4 - x eta5), the hydrostatic pressure change of the point as the
///        hull moves (the vertical displacement of the point, strip/seakeeping.cpp).
///
/// Bernoulli's term rho U d(phi)/dx is not in the pointwise pressure: strip theory gives it only
/// in integrated form (Tuck's theorem, STF 1970 sec. 4). By that theorem it adds nothing to the
/// sway, heave and roll forces, so -int p n dS over the hull gives STF's forces 2, 3 and 4; the
/// pitch and yaw moments of the pressures differ from STF's by its speed terms
/// -U/(i omega_e) F3 and +U/(i omega_e) F2 of the diffraction and radiation parts. STF's transom
/// terms (StripOptions::transom_terms, off by default) are line integrals at the stern that no
/// hull pressure carries. docs/theory/strip-theory.md, section 12.
///
/// The pressures are linear: they hold below the mean waterline. Above it a point is wet only
/// part of the cycle; docs/theory/strip-theory.md gives the relative-motion correction.

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

/// A hull point for a pressure transfer function ([[pressure_points]]): the immersed station
/// nearest to x, and on it either the girth from the keel or the point of the hull nearest to
/// (y, z).
struct PressurePoint {
  std::string name;
  double x = 0.0;  ///< [m] from midship, ship frame
  /// Girth [m] along the station's immersed contour from the keel (y = 0), positive to port
  /// (y > 0), negative to starboard; its magnitude at most the girth to that side's waterline.
  std::optional<double> girth;
  /// Or a point (y, z) [m] in the ship frame (z from the midship waterline), within
  /// pressure_point_tolerance of the station's immersed contour.
  std::optional<double> y, z;
};

/// How far [m] a point given by (y, z) may lie from the immersed contour of its station, as a
/// fraction of the station's immersed girth.
inline constexpr double pressure_point_tolerance = 0.02;

/// Where a PressurePoint lies on the hull model.
struct PressurePointLocation {
  std::size_t station = 0;  ///< index into ShipModel::stations()
  double station_x = 0.0;   ///< [m]
  double y = 0.0, z = 0.0;  ///< the point on the paneled contour, ship frame [m]
  double arc = 0.0;         ///< arc length [m] along the station's full hull panels from the starboard waterline
  double distance = 0.0;    ///< [m] from the (y, z) given (0 for a girth)
};

/// Locates every point; throws InputError listing every point that cannot be placed (a girth past
/// the waterline, a (y, z) off the hull, neither or both given, ...). `source` names the case.
[[nodiscard]] std::vector<PressurePointLocation> locate_pressure_points(const ShipModel& ship, const std::vector<PressurePoint>& points,
                                                                        const std::string& source = "pressure points");

/// The parts of one pressure transfer function [Pa per m of wave amplitude].
struct PressureComponents {
  std::complex<double> incident = 0.0, diffraction = 0.0, radiation = 0.0, hydrostatic = 0.0;
  [[nodiscard]] std::complex<double> total() const { return incident + diffraction + radiation + hydrostatic; }
};

/// The pressures of one condition.
struct ConditionPressures {
  std::vector<PressureComponents> points;  ///< per located point; empty for a rejected condition
  /// With all_panels: per immersed station, per panel of bem2d::SectionSolver::full_hull_panels()
  /// (section frame: y, z - waterline_z of the station).
  std::vector<std::vector<PressureComponents>> panels;
};

/// The pressures at `points` (from locate_pressure_points) and, with `all_panels`, at every hull
/// panel of every station, for every condition of `results`: solved on this ship by
/// solve_conditions (or compute_hydrodynamics and solve_motions) with
/// SectionOutputs::hull_pressures, so the sections' pressures come from the pass that gave the
/// forces, on its frequency grid. Throws std::invalid_argument for results without them.
[[nodiscard]] std::vector<ConditionPressures> hull_pressure_transfer(const ShipModel& ship, const std::vector<ConditionResult>& results,
                                                                     const std::vector<PressurePointLocation>& points,
                                                                     bool all_panels = false);

}  // namespace seastrip::strip
