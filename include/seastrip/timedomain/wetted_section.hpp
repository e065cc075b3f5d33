#pragma once
/// \file
/// Pressure forces on a section over its exact instantaneous wetted part (seed thesis 5.4):
/// the section is moved by sway, heave and an exact roll rotation about G, clipped by a straight
/// free-surface line through the elevations at its two sides, and the hydrostatic pressure
/// -rho g z (and optionally the incident-wave Froude-Krylov pressure, deep water or finite depth)
/// is integrated over the wetted hull. Forces on the body per metre: F = -int p n ds with n out of the body; the moment
/// is about the displaced G, positive starboard-down, like the roll.
///
/// The hot loop allocates nothing (per-thread buffers grow to the component count once): the
/// contour is fixed at construction and every call walks its segments once; the cost is one
/// complex exponential per wave component per wet vertex.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "seastrip/core/point2.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip::timedomain {

/// A straight free surface through (y0, z0) and (y1, z1) in the section's plane [m].
struct FreeSurfaceLine {
  double y0 = -1.0, z0 = 0.0;
  double y1 = 1.0, z1 = 0.0;
};

/// One exponential term of the incident-wave Froude-Krylov pressure
/// p = rho g a e^{kappa z} cos(omega t - k y sin(beta) + phase): in deep water a wave is one term
/// with kappa = k; in finite depth its profile cosh k(z + h) / cosh k h is two terms,
/// kappa = +k and -k (append_incident_pressure).
struct PressureComponent {
  double amplitude = 0.0;            ///< [m] times the term's weight, including any ramp
  double wave_number = 0.0;          ///< horizontal wave number k [rad/m]
  double phase_now = 0.0;            ///< omega t + phase [rad]
  double sin_heading = 1.0;          ///< sin(beta)
  double vertical_wave_number = 0.0; ///< kappa [rad/m]: the pressure grows as e^{kappa z}
};

/// Appends the term(s) of one incident wave a cos(omega t - k y sin(beta) + phase) in water of
/// depth `water_depth` [m] (waves::deep_water: one term e^{k z}): in finite depth
/// cosh k(z + h) / cosh k h = w_+ e^{k z} + w_- e^{-k z}, w_+ = 1 / (1 + e^{-2 k h}),
/// w_- = e^{-2 k h} / (1 + e^{-2 k h}), so each term keeps the exact piece integrals.
void append_incident_pressure(std::vector<PressureComponent>& out, double amplitude, double wave_number, double phase_now,
                              double sin_heading, double water_depth);

/// Incident dynamic pressure that depends on depth only (waves travelling along the ship's x axis,
/// seen by one station): p(z) = sum_n c_n T_n(u), u = (2 z - z_low - z_high) / (z_high - z_low),
/// a Chebyshev series valid for z_low <= z <= z_high [N/m^2] (see ShipWettedHull).
struct PressureProfile {
  double z_low = 0.0, z_high = 0.0;
  const double* coefficients = nullptr;  ///< c_0 .. c_{count-1}
  std::size_t count = 0;
  /// Optional: the Chebyshev coefficients (in u) of the first and second antiderivatives in u
  /// (count + 1 and count + 2 of them, see chebyshev_antiderivative); with them the pieces are
  /// integrated exactly from antiderivative values at their ends.
  const double* first_integral = nullptr;
  const double* second_integral = nullptr;
  [[nodiscard]] double to_u(double z) const { return (2.0 * z - z_low - z_high) / (z_high - z_low); }
  [[nodiscard]] double operator()(double z) const { return series(coefficients, count, to_u(z)); }
  /// sum_n a_n T_n(u) by Clenshaw's recurrence.
  static double series(const double* a, std::size_t n_terms, double u) {
    double b1 = 0.0, b2 = 0.0;
    for (std::size_t n = n_terms; n-- > 1;) {
      const double b0 = 2.0 * u * b1 - b2 + a[n];
      b2 = b1;
      b1 = b0;
    }
    return u * b1 - b2 + a[0];
  }
};

/// Coefficients (count + 1) of an antiderivative in u of sum_{n < count} c_n T_n(u):
/// int T_0 = T_1, int T_1 = T_2 / 4, int T_n = T_{n+1} / (2 (n+1)) - T_{n-1} / (2 (n-1)); the
/// constant is arbitrary (it cancels in the piece integrals).
void chebyshev_antiderivative(const double* c, std::size_t count, double* out);

struct SectionForces {
  Eigen::Vector3d hydrostatic = Eigen::Vector3d::Zero();   ///< sway, heave force [N/m], roll moment [N m/m]
  Eigen::Vector3d froude_krylov = Eigen::Vector3d::Zero();
  double wetted_area = 0.0;  ///< immersed area below the free-surface line [m^2/m]
  Point2 wetted_centroid{};  ///< centroid of that area (earth section coordinates) [m]
  bool deck_wet = false;     ///< the free surface reaches the deck (closing line at the top)
  /// With a PressureProfile: a wet point lay outside its z range (the result is then incomplete
  /// and the caller must use the components instead).
  bool outside_profile = false;
};

class WettedSection {
 public:
  /// `section` is the underwater contour; it is extended above the waterline along the direction
  /// of its last segment on each side up to `freeboard` [m] and closed by a flat deck. The contour
  /// is taken from the section's panels (`panel_count` on the full contour; the Froude-Krylov
  /// pressure is integrated exactly along straight pieces, so this only refines curved outlines).
  WettedSection(const geometry::Section& section, Point2 centre_of_gravity, double freeboard, int panel_count = 120);
  /// From a hull outline up to the deck (starboard deck edge -> keel -> port deck edge, section
  /// coordinates, counter-clockwise), closed by a flat deck; for ship stations (Hull::closed_contour).
  /// `panel_count` <= 0 keeps the outline's own vertices.
  WettedSection(const std::vector<Point2>& outline, Point2 centre_of_gravity, int panel_count = 120);

  /// Forces with the section displaced by (sway, heave) of G and rotated by `roll` [rad] about G.
  /// `components` may be empty (hydrostatics only).
  [[nodiscard]] SectionForces forces(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface,
                                     double water_density, double gravity,
                                     const std::vector<PressureComponent>& components = {}) const;
  /// The same with the Froude-Krylov pressure given as a depth profile (each wet piece integrated
  /// from the profile's antiderivatives when given, else by 5-point Gauss-Legendre; used for many
  /// components travelling along x, where it replaces one exponential per component and vertex
  /// by a short Chebyshev series).
  [[nodiscard]] SectionForces forces(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface,
                                     double water_density, double gravity, const PressureProfile& profile) const;

  /// Closed contour in body coordinates (hull from the starboard deck edge round to the port deck edge).
  [[nodiscard]] const std::vector<Point2>& contour() const noexcept { return contour_; }

 private:
  void subdivide(const std::vector<Point2>& outline, int panel_count);
  [[nodiscard]] SectionForces integrate(const Eigen::Vector3d& motion, const FreeSurfaceLine& surface, double water_density,
                                        double gravity, const std::vector<PressureComponent>& components,
                                        const PressureProfile* profile) const;
  void build_edges();
  struct Edge {
    Point2 normal;  ///< outward unit normal in body coordinates
    double length = 0.0;
  };
  std::vector<Point2> contour_;  ///< hull vertices, starboard deck edge -> keel -> port deck edge
  std::vector<Edge> edges_;      ///< edge i runs from contour_[i] to contour_[i + 1] (the last closes the deck)
  std::size_t deck_start_ = 0;   ///< index of the port deck edge (deck runs back to vertex 0)
  Point2 centre_of_gravity_;
};

}  // namespace seastrip::timedomain
