#pragma once
/// \file
/// Viscous roll damping of a 2D section by Ikeda's component method (Ikeda, Himeno & Tanaka
/// 1978; Himeno 1981; ITTC 7.5-02-07-04.5, 2011), at zero forward speed.
///
/// Every component is an equivalent *linear* roll damping coefficient [N m s/rad per metre of
/// section length] for harmonic roll of amplitude `roll_amplitude` [rad] at frequency `omega`
/// [rad/s]: the roll moment is -B(phi_a, omega) * dphi/dt, a pure couple. Terms proportional to
/// omega phi_a are equivalent-linear forms of quadratic damping (B_eq = 8/(3 pi) omega phi_a B2).
/// The wave component is not here: it is the BEM roll damping (bem2d) about the roll axis.
/// Formulas and references: docs/theory/roll-damping.md.

#include <optional>
#include <string>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/core/point2.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::roll {

/// Kinematic viscosity of fresh water at 15 deg C [m^2/s] (ITTC 7.5-02-01-03).
inline constexpr double default_kinematic_viscosity = 1.14e-6;

/// What Ikeda's formulas need to know about a section and its roll axis.
struct SectionParticulars {
  double beam = 0.0;              ///< waterline beam B [m]
  double draft = 0.0;             ///< draught d [m]
  double area_coefficient = 0.0;  ///< sigma = A / (B d) [-]
  /// Bilge radius R [m]; empty = estimated from B, d, sigma (estimated_bilge_radius).
  std::optional<double> bilge_radius;
  /// OG: distance from the waterline *down* to the roll axis [m] (Ikeda's sign: a roll axis
  /// above the waterline has OG < 0). For a roll axis at G, OG = -z_G.
  double roll_axis_below_waterline = 0.0;
  /// Wetted girth of the section [m] (the friction area per unit length).
  double wetted_girth = 0.0;
  /// Mean distance of the wetted contour from the roll axis [m] (Kato's r_f).
  double mean_roll_radius = 0.0;

  /// From a section's contour and a roll axis (y, z) [m]: B, d, sigma, the girth and the mean
  /// distance of the contour from the axis are computed from the offsets.
  static SectionParticulars from_section(const geometry::Section& section, Point2 roll_axis,
                                         std::optional<double> bilge_radius = std::nullopt);

  /// Throws InputError listing every invalid value (`source` names where they came from).
  void validate(const std::string& source = "roll damping section") const;

  /// R to use: the given bilge radius or the estimate.
  [[nodiscard]] double effective_bilge_radius() const;
};

/// Bilge radius estimated from the area lost at two round bilges: sigma = 1 - (4 - pi) R^2/(2 B d)
/// solved for R, R = 2 d sqrt(H0 (sigma - 1)/(pi - 4)), clipped to d when H0 >= 1 and to B/2
/// otherwise (Ikeda's convention; numerics brief 3.1). H0 = B / (2 d).
[[nodiscard]] double estimated_bilge_radius(double beam, double draft, double area_coefficient);

/// Kato (1958) skin-friction damping, laminar with Kato's turbulent correction:
/// B_F = 0.787 rho S_f r_f^2 sqrt(omega nu) [1 + 0.00814 (r_f^2 phi_a^2 omega / nu)^0.386],
/// S_f = girth x 1 m, r_f = mean roll radius. [N m s/rad per m]
[[nodiscard]] double friction_damping(const SectionParticulars& section, double roll_amplitude, double omega,
                                      double water_density, double kinematic_viscosity = default_kinematic_viscosity);

/// Ikeda's fitted pressure coefficient C_P(gamma) = (0.87 e^-gamma - 4 e^-0.187 gamma + 3) / 2,
/// gamma = ratio of the maximum to the mean relative velocity on the hull (Ikeda 1978).
[[nodiscard]] double pressure_coefficient(double velocity_ratio);

/// The intermediate quantities of Ikeda's (1978) eddy formula, for reports and tests.
struct EddyCoefficient {
  double lewis_a1 = 0.0;         ///< Lewis coefficients from H0 and sigma
  double lewis_a3 = 0.0;
  double lewis_scale = 0.0;      ///< M = B / (2 (1 + a1 + a3)) [m]
  double bilge_angle = 0.0;      ///< psi of the maximum radius (0 keel, or psi2) [rad]
  double max_radius = 0.0;       ///< r_max [m]
  double velocity_ratio = 0.0;   ///< gamma
  double pressure_coefficient = 0.0;  ///< C_P(gamma)
  double bilge_radius = 0.0;     ///< R used [m]
  /// C_R as the formula gives it; negative outside its fitted range (e.g. a V-section rolling
  /// about a point well below the waterline, where f2 < 0 outweighs the bottom term).
  double formula_coefficient = 0.0;
  double coefficient = 0.0;      ///< C_R used: max(0, formula_coefficient)
};

/// C_R of Ikeda's eddy formula for a naked section (numerics brief 3.1, thesis appendix A).
/// Throws InputError for sigma > 1 (bulbous sections, outside the formula's range) or when no
/// Lewis coefficients exist.
[[nodiscard]] EddyCoefficient eddy_coefficient(const SectionParticulars& section);

/// Eddy-making damping B_E = (4 / (3 pi)) rho d^4 omega phi_a C_R (Ikeda 1978). [N m s/rad per m]
[[nodiscard]] double eddy_damping(const SectionParticulars& section, double roll_amplitude, double omega,
                                  double water_density);

/// The same from C_R = eddy_coefficient(section).coefficient and the draught d [m], for callers
/// that keep C_R: it depends on the section's form and roll axis only, not on the amplitude or
/// the frequency that a roll iteration changes.
[[nodiscard]] double eddy_damping_with_coefficient(double eddy_coefficient, double draft, double roll_amplitude, double omega,
                                                   double water_density);

/// A pair of bilge keels (one each side) on the section.
struct BilgeKeels {
  double breadth = 0.0;          ///< b_BK, breadth of each keel normal to the hull [m]
  double length_fraction = 1.0;  ///< l_BK per metre of section (1 = keels along the whole length)
};

struct BilgeKeelDamping {
  double normal_force = 0.0;   ///< B_N, drag on the keels themselves
  double hull_pressure = 0.0;  ///< B_S, pressure the keels create on the hull
  [[nodiscard]] double total() const { return normal_force + hull_pressure; }
};

/// Ikeda's bilge-keel components for both keels (Ikeda, Himeno & Tanaka 1978; ITTC 2011). The
/// keels are taken at the bilge, at radius r_b from the roll axis. [N m s/rad per m]
[[nodiscard]] BilgeKeelDamping bilge_keel_damping(const SectionParticulars& section, const BilgeKeels& keels,
                                                  double roll_amplitude, double omega, double water_density);

/// Linear + quadratic damping B1 dphi/dt + B2 |dphi/dt| dphi/dt as the equivalent linear
/// coefficient for harmonic roll: B1 + 8/(3 pi) omega phi_a B2 (equal dissipation per cycle).
[[nodiscard]] double equivalent_linear_damping(double linear, double quadratic, double omega,
                                               double roll_amplitude);

/// The components of the roll damping at one amplitude and frequency [N m s/rad per m].
struct RollDampingComponents {
  double wave = 0.0;                ///< potential (BEM) damping about the roll axis
  double friction = 0.0;
  double eddy = 0.0;
  double bilge_keel_normal = 0.0;
  double bilge_keel_hull_pressure = 0.0;
  double user = 0.0;                ///< user-given B1 + 8/(3 pi) omega phi_a B2
  /// Everything except the wave part (what is added to the BEM damping).
  [[nodiscard]] double viscous() const {
    return friction + eddy + bilge_keel_normal + bilge_keel_hull_pressure + user;
  }
  [[nodiscard]] double total() const { return wave + viscous(); }
};

/// Which viscous roll damping to add to the wave damping, as a self-validating options struct.
struct RollDampingModel {
  enum class Kind { none, ikeda, linear_quadratic };
  Kind kind = Kind::ikeda;
  /// Ikeda: bilge radius (empty = estimated), bilge keels (breadth 0 = none), viscosity.
  std::optional<double> bilge_radius;
  BilgeKeels bilge_keels{};
  double kinematic_viscosity = default_kinematic_viscosity;
  /// Ikeda components to include.
  bool friction = true;
  bool eddy = true;
  /// linear_quadratic: B1 [N m s/rad per m] and B2 [N m s^2/rad^2 per m].
  double linear = 0.0;
  double quadratic = 0.0;

  /// Throws InputError listing every invalid value.
  void validate(const std::string& source = "roll damping") const;

  /// Viscous components (the wave part is left 0) for a section at amplitude and frequency.
  [[nodiscard]] RollDampingComponents evaluate(const SectionParticulars& section, double roll_amplitude,
                                               double omega, double water_density) const;
};

}  // namespace seastrip::roll

template <>
struct seastrip::EnumNames<seastrip::roll::RollDampingModel::Kind> {
  using E = roll::RollDampingModel::Kind;
  static constexpr std::array<EnumName<E>, 3> table{
      {{E::ikeda, "ikeda"}, {E::linear_quadratic, "linear-quadratic"}, {E::none, "none"}}};
};
