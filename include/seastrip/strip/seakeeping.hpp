#pragma once
/// \file
/// Frequency-domain strip theory (Salvesen, Tuck & Faltinsen 1970): global added mass and damping
/// with the forward-speed terms, exciting forces, and the 6-DOF equations of motion with Ikeda
/// roll damping, for any speed and heading.
///
/// Conventions (docs/conventions.md): e^{+i omega_e t} in the frame moving with the ship; phase
/// reference the incident crest at O at t = 0; heading beta = direction the waves travel towards
/// (180 deg head seas). When omega_e < 0 (following waves overtaking the ship) complex amplitudes
/// are relative to e^{i omega_e t} with the signed omega_e, so x(t) = |X| cos(omega_e t + arg X)
/// still holds. Derivation and equations: docs/theory/strip-theory.md.

#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "seastrip/strip/ship.hpp"
#include "seastrip/strip/ship_roll_damping.hpp"

namespace seastrip::strip {

class HydrodynamicsStore;  // strip/hydrodynamics_store.hpp

/// A section's first-order hull pressures at the midpoints of its full hull panels
/// (bem2d::SectionSolver::full_hull_panels()), in the section's own terms: e^{+i |omega_e| t},
/// the section heading (section_heading_deg), phase reference the section's origin; incident and
/// diffraction per unit wave amplitude, radiation per unit motion of sway, heave, roll about O.
/// strip::hull_pressure_transfer turns them into the ship's (strip/hull_pressure.hpp).
struct SectionPressures {
  Eigen::VectorXcd incident, diffraction;
  Eigen::MatrixX3cd radiation;
};

/// What compute_hydrodynamics keeps per station besides the coefficients and forces.
struct SectionOutputs {
  /// The diffracted wave elevation beside every station (ConditionResult::section_side_diffracted_elevation).
  bool side_elevations = false;
  /// The sections' hull pressures (ConditionResult::section_hull_pressures), for the pressure
  /// transfer functions; they cost little to compute but are large to keep.
  bool hull_pressures = false;
};

/// One regular-wave condition.
struct WaveCondition {
  double speed = 0.0;        ///< ship speed U [m/s], >= 0
  double heading_deg = 180;  ///< wave heading [deg]
  double omega = 1.0;        ///< wave frequency in the earth frame [rad/s]
};

/// A point of the ship whose motion is reported (relative motion, vertical acceleration).
struct MotionPoint {
  std::string name;
  Vector3 position = Vector3::Zero();  ///< ship frame [m] (x from midship, z from the waterline)
};

/// How the viscous roll damping is linearised.
struct RollLinearisation {
  /// Roll amplitude [rad] at which the Ikeda components are linearised, when not iterating.
  double roll_amplitude = 5.0 * pi / 180.0;
  /// > 0: iterate the roll amplitude in regular waves of this amplitude [m] until the damping
  /// and the roll it produces agree (fixed point, TOMS 748); 0: fixed roll_amplitude.
  double wave_amplitude = 0.0;
  /// Per-condition roll amplitudes [rad] overriding roll_amplitude (spectral linearisation).
  std::vector<double> roll_amplitudes;
};

/// Everything computed for one condition; motions are per unit wave amplitude.
struct ConditionResult {
  WaveCondition condition;
  double wave_number = 0.0;          ///< k [rad/m] of omega in the water depth (omega^2 / g in deep water)
  double encounter_frequency = 0.0;  ///< omega_e [rad/s], signed
  bool valid = true;                 ///< false: rejected (|omega_e| too small), see `message`
  /// Why the condition was rejected, or (valid) the first physics warning of the 2D sections
  /// it used (e.g. panels too long for the wavelength); empty when all is well.
  std::string message;
  Matrix6 added_mass = Matrix6::Zero();  ///< A_kj(omega_e; U) about O (surge: the simple model)
  Matrix6 damping = Matrix6::Zero();     ///< B_kj(omega_e; U) about O, potential only
  Vector6c froude_krylov = Vector6c::Zero();
  Vector6c diffraction = Vector6c::Zero();          ///< direct 2D diffraction + speed terms
  Vector6c diffraction_haskind = Vector6c::Zero();  ///< Haskind (radiation potentials) + speed terms
  Vector6c excitation = Vector6c::Zero();  ///< FK + the chosen diffraction [N/m, N m/m]
  Vector6c motions = Vector6c::Zero();     ///< of O: surge..heave [m/m], roll..yaw [rad/m]
  Vector6c motions_at_g = Vector6c::Zero();  ///< translations of G, rotations
  ShipRollDamping roll_damping;            ///< viscous components about G used [N m s/rad]
  double roll_amplitude = 0.0;             ///< roll amplitude [rad] of the linearisation
  int roll_iterations = 0;
  /// Per point: vertical motion [m/m], vertical acceleration [m/s^2 per m], relative motion
  /// (incident elevation minus vertical motion) [m/m].
  std::vector<std::complex<double>> point_vertical_motion, point_vertical_acceleration, point_relative_motion;
  /// Per immersed station (ShipModel::stations() order): sectional added mass and damping at
  /// |omega_e| [per metre], and the sectional Froude-Krylov and diffraction (the chosen method)
  /// forces per unit wave amplitude with the incident phase at the station, e^{i omega_e t}
  /// (sway, heave [N/m], roll [N m/m]); for the wave loads (strip/loads.hpp).
  std::vector<bem2d::Matrix3> section_added_mass, section_damping;
  std::vector<bem2d::ComplexVector3> section_froude_krylov, section_diffraction;
  /// With SectionOutputs::side_elevations and omega_e > 0: per immersed station
  /// the diffracted wave elevation per unit incident amplitude at y = -/+ station_side_offset
  /// (starboard, port), with the incident phase at the station (the 2D zero-speed elevation
  /// -(i omega_e / g) phi_D of the section's diffraction problem); empty otherwise.
  std::vector<std::array<std::complex<double>, 2>> section_side_diffracted_elevation;
  /// With SectionOutputs::hull_pressures: per immersed station the section's hull pressures at
  /// |omega_e|, interpolated on the frequency grid like the forces; empty otherwise.
  std::vector<SectionPressures> section_hull_pressures;
};

/// What to add to the equations besides the hydrodynamics (all about O, 6x6).
struct ExternalTerms {
  Matrix6 damping = Matrix6::Zero();    ///< e.g. mooring or autopilot [N s/m, ...]
  Matrix6 stiffness = Matrix6::Zero();  ///< e.g. mooring [N/m, ...]
};

/// Solves the strip-theory problem for all `conditions`. Section hydrodynamics run in parallel
/// (OpenMP) over stations x frequency nodes; `progress(done, total)` is called as they finish,
/// counted in section solves (one station at one frequency node). Throws
/// NumericalError (naming the condition) if a system cannot be solved. `store` as in
/// compute_hydrodynamics.
[[nodiscard]] std::vector<ConditionResult> solve_conditions(
    const ShipModel& ship, const std::vector<WaveCondition>& conditions, const ShipRollDampingModel& roll_model,
    const RollLinearisation& linearisation, const ExternalTerms& external = {},
    const std::vector<MotionPoint>& points = {},
    const std::function<void(std::size_t, std::size_t)>& progress = {}, const SectionOutputs& outputs = {},
    HydrodynamicsStore* store = nullptr);

/// The hydrodynamic part of solve_conditions: encounter frequencies, A, B and the exciting
/// forces of every condition (motions left zero). The expensive part (2D sections).
/// `outputs` adds per-station data: the diffracted elevation beside every station (valid
/// conditions with omega_e > 0), the sections' hull pressures (every valid condition).
/// With a `store` (strip/hydrodynamics_store.hpp), results kept under the same hydrodynamics_key
/// are returned without solving anything (and without progress calls); otherwise the solved
/// results are saved there.
[[nodiscard]] std::vector<ConditionResult> compute_hydrodynamics(
    const ShipModel& ship, const std::vector<WaveCondition>& conditions,
    const std::function<void(std::size_t, std::size_t)>& progress = {}, const SectionOutputs& outputs = {},
    HydrodynamicsStore* store = nullptr);

/// The wave heading [deg] the 2D sections of a condition are solved for: its heading, turned by
/// 180 deg when following waves overtake the ship (omega_e < 0: the sections see the mirrored
/// wave at |omega_e|, and the results are turned back to e^{i omega_e t} by conjugation).
[[nodiscard]] double section_heading_deg(const ConditionResult& result);

/// y [m] of the free-surface points beside a station where the time domain places its straight
/// free surface: 1.2 times the largest half-breadth of the hull station up to its deck.
[[nodiscard]] double station_side_offset(const ShipModel& ship, std::size_t hull_index);

/// The equations of motion of every valid condition of `results` (from compute_hydrodynamics),
/// with the roll damping linearised as `linearisation` says. Cheap; may be called repeatedly.
void solve_motions(const ShipModel& ship, std::vector<ConditionResult>& results, const ShipRollDampingModel& roll_model,
                   const RollLinearisation& linearisation, const ExternalTerms& external = {},
                   const std::vector<MotionPoint>& points = {});

/// The body terms of the 6-DOF equations of motion about O, whatever the hydrodynamics came from
/// (the strips, or a 3D hydrodynamic database):
///   [-omega_e^2 (M + A) + i omega_e (B + B_ext + B_visc) + C + C_ext] x = X.
struct MotionEquations {
  Matrix6 mass_matrix = Matrix6::Zero();  ///< rigid-body M about O
  Matrix6 restoring = Matrix6::Zero();    ///< linear restoring C about O (hydrostatics and gravity)
  Vector3 centre_of_gravity = Vector3::Zero();  ///< G [m], for the roll axis and the motions of G
  bool include_surge = true;              ///< false: surge held (row and column 0 removed)
  /// Viscous roll damping added to B44 (e.g. Ikeda's components) for a roll amplitude [rad] at
  /// the encounter frequency |omega_e| [rad/s] and speed [m/s], given the potential B44 about G;
  /// empty: none.
  std::function<ShipRollDamping(double roll_amplitude, double omega_e, double speed, double wave_damping_about_g)> roll_damping;
  /// The roll damping depends on the roll amplitude (RollLinearisation::wave_amplitude iterates it).
  bool amplitude_dependent_roll_damping = false;
};
/// The equations of a strip-theory ship: its mass matrix, hydrostatic restoring, G and surge
/// option, and the roll damping model (Ikeda's components, or the user's linear B44).
[[nodiscard]] MotionEquations motion_equations(const ShipModel& ship, const ShipRollDampingModel& roll_model);
/// solve_motions for any equations (`results` need A, B, X, omega_e, k and the condition).
void solve_motions(const MotionEquations& equations, std::vector<ConditionResult>& results,
                   const RollLinearisation& linearisation, const ExternalTerms& external = {},
                   const std::vector<MotionPoint>& points = {});

/// Sectional hydrodynamics at one encounter frequency: the global A, B of STF from the sectional
/// a, b of each station (exposed for tests of the speed terms).
struct GlobalCoefficients {
  Matrix6 added_mass = Matrix6::Zero();
  Matrix6 damping = Matrix6::Zero();
};
[[nodiscard]] GlobalCoefficients strip_coefficients(const ShipModel& ship,
                                                    const std::vector<bem2d::Matrix3>& sectional_added_mass,
                                                    const std::vector<bem2d::Matrix3>& sectional_damping,
                                                    double encounter_frequency, double speed);

/// Global A(omega_e; U), B(omega_e; U) (potential, about O) at the given encounter frequencies
/// [rad/s, > 0], sections solved exactly at each (in parallel over stations); surge entries zero.
[[nodiscard]] std::vector<GlobalCoefficients> radiation_coefficients(const ShipModel& ship,
                                                                     const std::vector<double>& encounter_frequencies,
                                                                     double speed);

/// The omega_e -> infinity limits of the STF coefficients at speed U (King 1987; numerics brief
/// 4.2): A_inf = int P^T a_inf P dx; the damping-type B_inf(U) = -U int (P^T a_inf P' -
/// P'^T a_inf P) dx (B35 = U A33_inf, B53 = -U A33_inf, ...); the restoring-type
/// C'(U) = -U^2 int P'^T a_inf P' dx (C55 = -U^2 A33_inf, C66 = -U^2 A22_inf); transom terms
/// included when selected.
struct InfiniteFrequencyTerms {
  Matrix6 added_mass = Matrix6::Zero();
  Matrix6 damping = Matrix6::Zero();
  Matrix6 stiffness = Matrix6::Zero();
};
[[nodiscard]] InfiniteFrequencyTerms infinite_frequency_terms(const ShipModel& ship, double speed);

}  // namespace seastrip::strip
