#pragma once
/// \file
/// Hydrostatic and Froude-Krylov forces on a ship over its exact instantaneous wetted surface,
/// strip by strip (seed thesis 8.4): every hull station (its real outline up to the deck) is
/// displaced by the ship's motions, clipped by the incident-wave surface across it (a straight
/// line through the elevations at its two sides) and the pressures rho g (-z) and the incident
/// dynamic pressure rho g a Z(z) cos(...) (Z = e^{kz}, in water of depth h (the ship's
/// StripOptions::water_depth) cosh k(z + h) / cosh k h) are integrated over its wetted part; the section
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

#include <array>
#include <complex>
#include <cstdint>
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
  /// e^{i phase_at_origin} when the caller has it (0: computed from phase_at_origin), which saves
  /// the tabulated path a complex exponential per component.
  std::complex<double> unit_phasor{0.0, 0.0};
};

struct WettedHullForces {
  strip::Vector6 hydrostatic = strip::Vector6::Zero();   ///< buoyancy minus weight [N, N m] about O
  strip::Vector6 froude_krylov = strip::Vector6::Zero(); ///< incident dynamic pressure [N, N m]
  bool deck_wet = false;
  /// Stations whose Froude-Krylov pressure was evaluated vertex by vertex (all of them unless
  /// prepare_waves tabulated the components; otherwise those with a point outside the table).
  int exact_stations = 0;
  /// Of those, the stations the tabulated profiles (prepare_waves) did not cover (a fallback).
  int profile_fallbacks = 0;
};

class ShipWettedHull {
 public:
  /// `panels_per_station` <= 0 uses each station's offsets as they are (exact for the polygon).
  explicit ShipWettedHull(const strip::ShipModel& ship, int panels_per_station = 0);

  /// Forces for the motions of O `eta` (surge..yaw; angles in rad) in the incident waves
  /// `components` (empty: still water); `froude_krylov` = false skips the dynamic pressure.
  /// Tabulates, for this set of components (wave numbers and headings; amplitudes and phases may
  /// change from call to call), what the Froude-Krylov pressure needs when every component
  /// travels along x (long-crested head or following seas): per station the phase factors
  /// e^{-i k x cos(beta)} and the Chebyshev coefficients of Z(z) over two depth ranges: the
  /// station's keel to deck widened by half its height below and 1/4 above, and a wide one (2
  /// heights below, 1 above). forces() then sums the components once per station into a depth
  /// profile (a Chebyshev series of 16-64 terms, truncation < 1e-8 rho g a) instead of one
  /// exponential per component and wet vertex; a station with a wet point outside the narrow
  /// range takes the wide one, outside both the exact evaluation. Without it (or for oblique
  /// components) every vertex is evaluated exactly.
  void prepare_waves(const std::vector<IncidentComponent>& components);

  /// Adds the linear diffracted wave elevation to the free-surface line of every station: per
  /// component (same order as in forces()) and hull station (Hull::stations() order, 0 for
  /// stations without), the complex elevations at y = -/+ strip::station_side_offset per unit
  /// incident amplitude, relative to the incident crest at O (strip::ConditionResult::
  /// section_side_diffracted_elevation). Only the clipping changes: the diffraction pressure stays
  /// in the linear diffraction force, and the extra wetted strip carries a pressure of second
  /// order, so nothing is counted twice.
  void set_side_diffraction(const std::vector<std::vector<std::array<std::complex<double>, 2>>>& per_component);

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
  std::size_t side_components_ = 0;
  std::vector<std::complex<double>> side_diffraction_;  ///< [(component * stations_ + station) * 2 + side]
  struct WaveTables {
    std::vector<double> wave_numbers, cos_heading;      ///< of the tabulated components
    std::vector<std::complex<double>> station_factor;   ///< [station][component]
    struct Level {
      std::size_t nodes = 0;                             ///< Chebyshev nodes per station
      std::vector<double> node_decay;                    ///< [station][n][component]: Chebyshev c_n of Z(z)
      std::vector<double> z_low, z_high;                 ///< [station], section coordinates
    };
    std::array<Level, 2> levels;                         ///< narrow range first, then a wide one
    double k_max = 0.0;                                  ///< largest wave number [rad/m]
    std::uint64_t generation = 0;                        ///< distinguishes tables for the per-thread phasor cache
    [[nodiscard]] bool matches(const std::vector<IncidentComponent>& components) const;
  } tables_;
  // forces(): the tabulated path's per-thread state, one station tabulated or exact.
  struct TabulatedState;
  void update_time_factors(const strip::Vector6& eta, const std::vector<IncidentComponent>& components,
                           std::vector<std::complex<double>>& time_factor) const;
  TabulatedState& tabulated_state(const strip::Vector6& eta, const std::vector<IncidentComponent>& components) const;
  /// Fills the station's component pressures and returns their sum (rho g times the level).
  double station_amplitudes(std::size_t station, TabulatedState& state) const;
  /// False when a wet point lies outside both tables (then the station is evaluated exactly).
  bool tabulated_station(std::size_t station, const Eigen::Vector3d& motion, TabulatedState& state, SectionForces& f) const;
  SectionForces exact_station(std::size_t station, const Eigen::Vector3d& motion, const strip::Vector6& eta,
                              const std::vector<IncidentComponent>& components, bool froude_krylov) const;

  double weight_force_ = 0.0;   ///< m g [N]
  strip::Vector3 centre_of_gravity_;
  double water_density_ = 0.0, gravity_ = 0.0;
  double water_depth_ = 0.0;  ///< [m] (waves::deep_water: deep)
};

}  // namespace seastrip::timedomain
