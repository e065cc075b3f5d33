#pragma once
/// \file
/// A floating 2D section as a rigid body: mass properties, hydrostatic restoring and the
/// frequency-domain sway-heave-roll equations of motion (seed thesis 4.4-4.6).
///
/// Everything is per unit length and about the same reference point as the hydrodynamic
/// coefficients (bem2d::SolverOptions::reference_point): motions are sway and heave of the
/// reference point and roll about it; conventions in docs/conventions.md (e^{+i omega t}, crest
/// at the origin). This is the linear core; viscous roll damping (Ikeda) is added through
/// `additional_damping`.

#include <Eigen/Core>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::motions2d {

/// Mass properties per unit length.
struct SectionBody {
  double mass = 0.0;                   ///< kg/m; must equal rho * area for free floating
  Point2 centre_of_gravity{0.0, 0.0};  ///< (y_G, z_G) [m]
  double roll_inertia_about_g = 0.0;   ///< I_xx about G [kg m^2/m]

  /// Freely floating body: mass rho * area, G above the centre of buoyancy at height z_G, roll
  /// inertia m * k^2 from the radius of gyration k about G.
  static SectionBody freely_floating(const geometry::SectionProperties& properties, double water_density,
                                     double z_g, double roll_radius_of_gyration);
};

/// Rigid-body mass matrix about `reference`: sway and heave of the reference point, roll about
/// it (M24 = -m (z_G - z_r), M34 = m (y_G - y_r), M44 = I_G + m |G - r|^2).
[[nodiscard]] Eigen::Matrix3d mass_matrix(const SectionBody& body, Point2 reference);

/// Linear hydrostatic and gravity restoring about `reference`:
/// c33 = rho g B, c34 = c43 = rho g B (y_F - y_r), c44 = rho g (I_wl(y_r) + A (z_B - z_r)) - m g (z_G - z_r),
/// with B the waterline beam, y_F the waterline centre and I_wl(y_r) = B^3/12 + B (y_F - y_r)^2.
[[nodiscard]] Eigen::Matrix3d hydrostatic_restoring(const geometry::SectionProperties& properties,
                                                    const SectionBody& body, double water_density,
                                                    double gravity, Point2 reference);

/// Metacentric height GM = KB + BM - KG of the freely floating section [m]: z_B + B^3/(12 A) - z_G.
[[nodiscard]] double metacentric_height(const geometry::SectionProperties& properties, double z_g);

/// Complex response (motion amplitudes per unit wave amplitude) at one frequency:
/// [-omega^2 (M + A) + i omega (B + B_add) + C + C_add] X = F.
struct Response {
  double omega = 0.0;
  Eigen::Vector3cd motion = Eigen::Vector3cd::Zero();  ///< sway [m/m], heave [m/m], roll [rad/m]
};

[[nodiscard]] Response solve_response(const bem2d::FrequencyResult& hydrodynamics, std::size_t heading_index,
                                      const Eigen::Matrix3d& mass, const Eigen::Matrix3d& restoring,
                                      const Eigen::Matrix3d& additional_damping = Eigen::Matrix3d::Zero(),
                                      const Eigen::Matrix3d& additional_restoring = Eigen::Matrix3d::Zero());

}  // namespace seastrip::motions2d
