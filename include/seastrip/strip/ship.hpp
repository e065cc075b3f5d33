#pragma once
/// \file
/// A ship for strip theory: hull stations cut at the waterline, one 2D section solver per
/// immersed station, hydrostatics, mass properties and the options of the strip method.
///
/// Frame (docs/conventions.md): origin O on the still waterline, on the centreline, at midship
/// (Lpp/2 forward of the AP); x forward, y to port, z up. Matrices are 6x6 over surge, sway,
/// heave, roll, pitch, yaw (indices 0..5) about O unless stated.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace seastrip::strip {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6c = Eigen::Matrix<std::complex<double>, 6, 6>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Vector3 = Eigen::Vector3d;
using Matrix36 = Eigen::Matrix<double, 3, 6>;
using Matrix36c = Eigen::Matrix<std::complex<double>, 3, 6>;

/// Mass distribution of the ship (rigid body). Defaults (when built by `MassProperties::defaults`):
/// mass = displacement, LCG = LCB, radii of gyration 0.35 B (roll), 0.25 Lpp (pitch, yaw).
struct MassProperties {
  double mass = 0.0;                    ///< [kg]
  Vector3 centre_of_gravity = Vector3::Zero();  ///< G in the ship frame [m] (x from midship, z from WL)
  double roll_gyradius = 0.0;           ///< k_xx about G [m]
  double pitch_gyradius = 0.0;          ///< k_yy about G [m]
  double yaw_gyradius = 0.0;            ///< k_zz about G [m]

  /// 6x6 rigid-body mass matrix about O (Fossen 2011, eq. 3.44 with r_G from O; no products of
  /// inertia).
  [[nodiscard]] Matrix6 mass_matrix() const;
  /// Throws InputError listing every invalid value.
  void validate(const std::string& source = "mass properties") const;
};

/// Options of the strip method; `validate()` reports every invalid value at once.
struct StripOptions {
  /// Panels on each half-section (the 2D solver's default Richardson pair N, N/2 applies).
  int panels = 24;
  bool remove_irregular_frequencies = true;
  /// STF transom-stern terms (boundary terms at the aftmost immersed station).
  bool transom_terms = false;
  /// Exciting-force method used in the equations of motion; both are always computed.
  enum class Excitation { haskind, direct };
  Excitation excitation = Excitation::haskind;
  /// Surge: included with Froude-Krylov excitation and added mass = this fraction of the mass
  /// (no potential surge damping); false: surge is excluded (5 degrees of freedom).
  bool include_surge = true;
  double surge_added_mass_fraction = 0.05;
  /// Section hydrodynamics are solved exactly at every needed encounter frequency when there are
  /// at most this many distinct ones; otherwise on a geometric grid of this many frequencies
  /// spanning them, with linear interpolation in ln(omega_e).
  int frequency_grid_count = 64;
  /// Encounter frequencies below this fraction of sqrt(g / Lpp) are rejected (waves nearly
  /// riding with the ship; strip theory gives no answer).
  double min_encounter_fraction = 0.01;
  double water_density = default_water_density;
  double gravity = default_gravity;
  /// Water depth h [m] over a flat bottom; infinite (the default) is deep water. The sections are
  /// solved in depth h (bem2d::SolverOptions::water_depth), the waves have omega^2 = g k tanh(kh)
  /// and meet the ship at omega_e = omega - k U cos(beta). Must exceed the hull's draught.
  double water_depth = waves::deep_water;

  void validate(const std::string& source = "strip options") const;
};

/// One immersed station.
struct StripStation {
  std::size_t hull_index = 0;         ///< index into Hull::stations()
  double x = 0.0;                     ///< from midship [m]
  double waterline_z = 0.0;           ///< local waterline relative to the midship waterline [m]
  double weight = 0.0;                ///< integration weight along x [m]
  geometry::Section section;          ///< immersed half-section (local waterline at z = 0)
  std::shared_ptr<const bem2d::SectionSolver> solver;
  double froude_krylov_area_scale = 0.0;  ///< immersed area [m^2]
  std::vector<Point2> full_contour;   ///< immersed contour, starboard WL -> keel -> port WL
  /// Ikeda's section particulars about G (fixed for the ship), computed once.
  roll::SectionParticulars roll_particulars;
  /// Ikeda's eddy coefficient C_R of those particulars, computed once (a roll iteration had
  /// formed it, and thrown for each bulbous section, at every step: a tenth of an RAO set);
  /// empty outside the formula's range (area coefficient > 1, or no Lewis form).
  std::optional<double> eddy_coefficient;
};

/// The ship model shared by the frequency-domain and (later) time-domain strip methods.
class ShipModel {
 public:
  /// Cuts the hull at the loading's waterline, builds the section solvers, the hydrostatics
  /// and the restoring matrix. Throws InputError for invalid inputs (all at once).
  ShipModel(geometry::Hull hull, geometry::LoadingCondition loading, MassProperties mass, StripOptions options);

  /// Default mass properties for `hull` in `loading` with centre of gravity height KG [m above base].
  static MassProperties default_mass_properties(const geometry::Hull& hull, const geometry::LoadingCondition& loading,
                                                double kg, double water_density = default_water_density);

  [[nodiscard]] const geometry::Hull& hull() const noexcept { return hull_; }
  [[nodiscard]] const geometry::LoadingCondition& loading() const noexcept { return loading_; }
  [[nodiscard]] const MassProperties& mass() const noexcept { return mass_; }
  [[nodiscard]] const StripOptions& options() const noexcept { return options_; }
  [[nodiscard]] const geometry::Hydrostatics& hydrostatics() const noexcept { return hydrostatics_; }
  [[nodiscard]] const std::vector<StripStation>& stations() const noexcept { return stations_; }
  [[nodiscard]] double length() const noexcept { return hull_.length(); }
  /// Linear hydrostatic restoring matrix about O [N/m, N, N m/rad].
  [[nodiscard]] const Matrix6& restoring() const noexcept { return restoring_; }
  /// Rigid-body mass matrix about O.
  [[nodiscard]] const Matrix6& mass_matrix() const noexcept { return mass_matrix_; }
  /// Warnings found while building (mass differs from displacement, G not above B, ...).
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  geometry::Hull hull_;
  geometry::LoadingCondition loading_;
  MassProperties mass_;
  StripOptions options_;
  geometry::Hydrostatics hydrostatics_;
  std::vector<StripStation> stations_;
  Matrix6 restoring_ = Matrix6::Zero();
  Matrix6 mass_matrix_ = Matrix6::Zero();
  std::vector<std::string> warnings_;
};

/// Section motions (sway, heave, roll about the ship's x axis) of a station at x [m from midship]
/// from the global motions: sway = eta2 + x eta6, heave = eta3 - x eta5, roll = eta4 (pitch bow
/// down, yaw bow to port): s = P(x) eta.
[[nodiscard]] Matrix36 section_motion_map(double x);
/// dP/dx: the slopes a section sees from pitch and yaw (the U d/dx terms of STF).
[[nodiscard]] Matrix36 section_motion_slope();

/// Encounter frequency omega_e = omega - k U cos(beta) [rad/s], k the wave number of omega in
/// `depth` (omega^2 / g in deep water, waves/finite_depth.hpp); negative when following waves
/// overtake the ship faster than it moves.
[[nodiscard]] double encounter_frequency(double omega, double speed, double heading_deg,
                                         double gravity = default_gravity, double depth = waves::deep_water);

}  // namespace seastrip::strip

template <>
struct seastrip::EnumNames<seastrip::strip::StripOptions::Excitation> {
  using E = strip::StripOptions::Excitation;
  static constexpr std::array<EnumName<E>, 2> table{{{E::haskind, "haskind"}, {E::direct, "direct"}}};
};
