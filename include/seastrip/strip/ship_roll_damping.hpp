#pragma once
/// \file
/// Ikeda's roll damping for a ship at forward speed (Ikeda, Himeno & Tanaka 1978; Himeno 1981;
/// ITTC 7.5-02-07-04.5, 2011; numerics brief 3.1): friction with the speed correction, eddy
/// making per section with the speed reduction, lift, bilge keels and the speed correction of the
/// wave damping. All are equivalent linear coefficients about G [N m s/rad] for roll of amplitude
/// phi_a [rad] at the encounter frequency; the roll axis is G (OG = -z_G).

#include <string>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/roll/ikeda.hpp"

namespace seastrip::strip {

class ShipModel;

/// The components [N m s/rad], whole ship, about G.
struct ShipRollDamping {
  double friction = 0.0;            ///< Kato, sectional girths, x (1 + 4.1 U / (omega L))
  double eddy = 0.0;                ///< Ikeda (1978) per section, x (0.04 K)^2/(1 + (0.04 K)^2), K = omega L / U
  double lift = 0.0;                ///< Ikeda et al. (1978) lift of the hull as a wing
  double bilge_keel_normal = 0.0;   ///< keels' own drag
  double bilge_keel_hull_pressure = 0.0;
  double wave_zero_speed = 0.0;     ///< potential B44 about G at U = 0 (strip theory), not added
  double wave_speed_correction = 0.0;  ///< B_W(U) - B_W0, added to the potential damping
  double user_linear = 0.0;         ///< user B44 added as is
  int sections_without_eddy = 0;    ///< sections outside Ikeda's range (sigma > 1, no Lewis form): no eddy part
  /// What is added to the potential damping of the equations of motion.
  [[nodiscard]] double added() const {
    return friction + eddy + lift + bilge_keel_normal + bilge_keel_hull_pressure + wave_speed_correction + user_linear;
  }
};

/// Bilge keels of a ship: breadth and their extent along x.
struct ShipBilgeKeels {
  double breadth = 0.0;   ///< b_BK [m]; 0 = none
  double x_aft = 0.0;     ///< aft end, from midship [m]
  double x_fore = 0.0;    ///< forward end, from midship [m]
};

/// Which components to use; validates itself.
struct ShipRollDampingModel {
  enum class Kind { none, ikeda };
  Kind kind = Kind::ikeda;
  bool friction = true;
  bool eddy = true;
  bool lift = true;
  bool wave_speed_correction = true;
  ShipBilgeKeels bilge_keels{};
  double kinematic_viscosity = roll::default_kinematic_viscosity;
  double user_linear = 0.0;  ///< extra linear roll damping [N m s/rad]

  void validate(const std::string& source = "roll damping") const;
};

/// Lift-damping coefficient kappa of Ikeda's k_N for the midship coefficient Cm (Journee's smooth
/// fit 106 (Cm - 0.91)^2 - 700 (Cm - 0.91)^3 for 0.91 < Cm < 1, 0 below).
[[nodiscard]] double lift_kappa(double midship_coefficient);

/// Ratio B_W(U)/B_W0 of Ikeda's speed correction of the wave damping, tau = U omega / g,
/// xi_d = omega^2 d / g.
[[nodiscard]] double wave_damping_speed_ratio(double omega, double speed, double draft, double gravity);

/// The components for `ship` rolling with amplitude phi_a at encounter frequency omega and speed
/// U; `wave_damping_about_g` is the zero-speed potential B44 about G at omega.
[[nodiscard]] ShipRollDamping ship_roll_damping(const ShipModel& ship, const ShipRollDampingModel& model,
                                                double roll_amplitude, double omega, double speed,
                                                double wave_damping_about_g);

}  // namespace seastrip::strip

template <>
struct seastrip::EnumNames<seastrip::strip::ShipRollDampingModel::Kind> {
  using E = strip::ShipRollDampingModel::Kind;
  static constexpr std::array<EnumName<E>, 2> table{{{E::ikeda, "ikeda"}, {E::none, "none"}}};
};
