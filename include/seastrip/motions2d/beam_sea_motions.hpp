#pragma once
/// \file
/// Sway, heave and roll of a floating 2D section in regular waves with viscous roll damping
/// (Ikeda) linearised at the computed roll amplitude, and its undamped natural frequencies.
///
/// The viscous roll damping depends on the roll amplitude, which depends on the damping: the
/// equivalent-linear amplitude phi_a is the fixed point phi_a = zeta_a |X_4(B_visc(phi_a))|. It is
/// found by bracketing (TOMS 748, Alefeld, Potra & Shi 1995) between 0 and the amplitude without
/// viscous damping, which converges wherever more damping means less roll; plain successive
/// substitution oscillates near resonance, where the viscous damping dominates.
/// The viscous moment is a pure couple -B_visc dphi/dt, so it enters only the roll-roll entry,
/// about any reference point.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/motions2d/section_body.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace seastrip::motions2d {

/// Options of the frequency-domain motion solution; `validate()` reports every invalid value.
struct MotionOptions {
  double wave_amplitude = 0.01;  ///< zeta_a [m], sets the roll amplitude for the viscous damping
  roll::RollDampingModel roll_damping{};
  /// External linear restoring and damping about the reference point (e.g. soft mooring lines).
  Eigen::Matrix3d external_restoring = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d external_damping = Eigen::Matrix3d::Zero();
  int max_iterations = 100;      ///< limit on equivalent-linearisation iterations
  double tolerance = 1e-9;       ///< relative tolerance on the roll amplitude

  void validate(const std::string& source = "motion options") const;
};

/// Response at one frequency and heading.
struct MotionResult {
  double omega = 0.0;        ///< wave frequency [rad/s]
  double wave_number = 0.0;  ///< k [rad/m]
  /// Motions per unit wave amplitude: sway [m/m], heave [m/m] of the reference point, roll [rad/m].
  Eigen::Vector3cd rao = Eigen::Vector3cd::Zero();
  double roll_amplitude = 0.0;  ///< phi_a [rad] at the wave amplitude
  /// Roll damping components at phi_a; `wave` is the BEM damping about the roll axis.
  roll::RollDampingComponents roll_damping{};
  int iterations = 0;  ///< evaluations of the linear system in the equivalent linearisation
  /// Beam seas (heading 90 or 270 deg) only: the moving section's far-field waves |R|, |T| per
  /// unit wave amplitude (scattered plus radiated) and Maruo's mean drift force in sway
  /// +-(rho g / 4)(1 + |R|^2 - |T|^2) per unit length and squared wave amplitude [N/m per m^2],
  /// positive towards +y (the wave's direction of travel at 90 deg; bem2d/drift.hpp; the viscous
  /// roll damping's dissipation makes |R|^2 + |T|^2 < 1).
  std::optional<double> mean_drift_force;
  double reflection = 0.0, transmission = 0.0;
};

/// What the solution needs besides the hydrodynamic coefficients, built once per section.
struct SectionMotionModel {
  Eigen::Matrix3d mass = Eigen::Matrix3d::Zero();       ///< about the reference point
  Eigen::Matrix3d restoring = Eigen::Matrix3d::Zero();  ///< hydrostatic, about the reference point
  Point2 reference_point{0.0, 0.0};  ///< the hydrodynamic reference point (bem2d options)
  Point2 roll_axis{0.0, 0.0};        ///< axis of the viscous damping, normally G
  double water_density = default_water_density;  ///< rho [kg/m^3] for the viscous damping and the drift force
  double gravity = default_gravity;              ///< g [m/s^2] for the drift force
  roll::SectionParticulars roll_section{};

  /// Mass and restoring of `body` about `reference`; Ikeda particulars about G.
  static SectionMotionModel build(const geometry::Section& section, const SectionBody& body, double water_density,
                                  double gravity, Point2 reference, std::optional<double> bilge_radius = {});
};

/// Solves the motions at one frequency and heading with the equivalent-linear roll damping.
/// Throws NumericalError (with the frequency and a hint) if the system is singular or the
/// linearisation does not converge.
[[nodiscard]] MotionResult solve_motions(const bem2d::FrequencyResult& hydrodynamics, std::size_t heading_index,
                                         const SectionMotionModel& model, const MotionOptions& options);

/// Motion of `point` from the motion (sway, heave, roll) of `reference`:
/// (x2 - (z_p - z_r) x4, x3 + (y_p - y_r) x4, x4).
[[nodiscard]] Eigen::Vector3cd motion_of_point(const Eigen::Vector3cd& motion, Point2 reference, Point2 point);

/// Roll damping about `axis` from the BEM damping about `reference`: T^T B T with
/// T = (-(z_r - z_a), y_r - y_a, 1), the reference point's motion under unit roll about the axis.
[[nodiscard]] double roll_damping_about(const Eigen::Matrix3d& damping, Point2 reference, Point2 axis);

/// Undamped natural frequencies, self-consistent in the frequency-dependent added mass:
/// omega^2 is the eigenvalue of C v = omega^2 (M + A(omega)) v whose mode is heave- or
/// roll-dominated (by kinetic energy), iterated until omega no longer changes.
struct NaturalFrequencies {
  double heave = 0.0;  ///< [rad/s]
  double roll = 0.0;   ///< [rad/s]; the sway-roll mode dominated by roll
  int heave_iterations = 0;
  int roll_iterations = 0;
};

[[nodiscard]] NaturalFrequencies natural_frequencies(const bem2d::SectionSolver& solver,
                                                     const SectionMotionModel& model,
                                                     const Eigen::Matrix3d& external_restoring = Eigen::Matrix3d::Zero());

}  // namespace seastrip::motions2d
