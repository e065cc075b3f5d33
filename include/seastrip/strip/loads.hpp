#pragma once
/// \file
/// Vertical wave loads: shear force and bending moment at cuts along the ship, from a mass
/// distribution and the sectional forces of strip theory (Salvesen, Tuck & Faltinsen 1970, section
/// 6; docs/theory/strip-theory.md section 10).
///
/// Convention: at a cut x_c the vertical shear force and bending moment are those the aft part
/// exerts on the part forward of the cut,
///
///   V(x_c) = int_{x_c}^{bow} (m(x) a_z(x) - f_z(x)) dx,
///   M(x_c) = int_{x_c}^{bow} (x - x_c) (m(x) a_z(x) - f_z(x)) dx,
///
/// with a_z = eta3'' - x eta5'' and f_z every vertical force per metre on the hull (fluid and
/// gravity): M > 0 is hogging (deck in tension), M < 0 sagging; V > 0 when the forward part is
/// pushed up by the aft part. Only vertical forces enter (the moment of the longitudinal pressure
/// forces on a pitched hull, rho g V z_B eta5, is left out as in STF).
///
/// With forward speed the sectional force of a momentum mu(x) is -(d/dt - U d/dx) mu, so a part
/// of the ship also feels the momentum flux through its cut: int_{x_c}^{bow} U mu' dx = -U mu(x_c)
/// and int (x - x_c) U mu' dx = -U int mu dx; likewise for the diffraction force
/// h - (U / (i omega_e)) h'. Each cut is therefore described by three sets of station weights:
/// for the integral over the forward part, for its first moment about the cut, and for the value
/// at the cut (linear interpolation between the two stations either side).

#include <complex>
#include <string>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"

namespace seastrip::strip {

/// Mass per unit length along the ship, piecewise linear between the points and zero outside.
struct MassDistribution {
  std::vector<double> x;                ///< [m from midship, forward positive], strictly increasing
  std::vector<double> mass_per_length;  ///< [kg/m], >= 0
  /// All problems at once (InputError naming `source`, the point and the rule broken).
  void validate(const std::string& source = "mass distribution") const;
  /// int_{from}^{inf} m(x) (x - from)^lever_power x^x_power dx (exact for the piecewise-linear m).
  [[nodiscard]] double integral(double from, int lever_power, int x_power) const;
  [[nodiscard]] double mass() const;
  [[nodiscard]] double centre() const;  ///< LCG [m from midship]
  /// Radius of gyration about the transverse axis through the centre [m].
  [[nodiscard]] double pitch_gyradius() const;
  /// The displacement's sectional-area curve times (c0 + c1 xi + c2 xi^2), xi = x / Lpp, with the
  /// c chosen so that the mass, LCG and pitch gyradius are the ship's (at the hull stations).
  /// Throws InputError if that needs a negative mass somewhere (gyradius far from the hull's).
  static MassDistribution matching(const ShipModel& ship);
};

/// A cross-section where the loads are wanted.
struct LoadCut {
  std::string name;
  double x = 0.0;  ///< [m from midship]
};

class VerticalLoadModel {
 public:
  /// Checks the distribution against the ship's mass properties: mass within 1 %, LCG within
  /// 0.5 % of Lpp and pitch gyradius within 3 % (otherwise the loads would not close to zero at
  /// the ends), and every cut between the first and last hull stations (at the aft station the
  /// loads are the residual of the heave and pitch equations, ~0); InputError with all problems.
  VerticalLoadModel(const ShipModel& ship, MassDistribution distribution, std::vector<LoadCut> cuts);

  struct Cut {
    LoadCut cut;
    /// Per hull station (Hull::stations() order): int_{x_c}^{bow} g dx ~ sum shear_weights g,
    /// int (x - x_c) g dx ~ sum moment_weights g, g(x_c) ~ sum boundary_weights g.
    std::vector<double> shear_weights, moment_weights, boundary_weights;
    /// Mass integrals of the forward part: int m, int m x, int m (x - x_c), int m (x - x_c) x.
    double mass = 0.0, mass_x = 0.0, mass_lever = 0.0, mass_lever_x = 0.0;
  };
  [[nodiscard]] const std::vector<Cut>& cuts() const noexcept { return cuts_; }
  [[nodiscard]] const MassDistribution& distribution() const noexcept { return distribution_; }
  /// Per hull station: rho g times the immersed area [N/m] and the waterline beam [N/m^2] (0 for
  /// stations out of the water).
  [[nodiscard]] const std::vector<double>& station_buoyancy() const noexcept { return buoyancy_; }
  [[nodiscard]] const std::vector<double>& station_heave_stiffness() const noexcept { return heave_stiffness_; }

 private:
  MassDistribution distribution_;
  std::vector<Cut> cuts_;
  std::vector<double> buoyancy_, heave_stiffness_;
};

/// Loads of one regular-wave condition per unit wave amplitude (e^{i omega_e t}, like the motions).
struct VerticalLoadResponse {
  std::vector<std::complex<double>> shear;   ///< per cut [N/m]
  std::vector<std::complex<double>> moment;  ///< per cut [N m/m]
};

/// Frequency-domain vertical loads of every condition of `results` (from solve_conditions, with
/// motions): inertia minus restoring, Froude-Krylov, diffraction and radiation forces of the part
/// forward of each cut with STF's speed terms. Invalid conditions give zeros.
[[nodiscard]] std::vector<VerticalLoadResponse> vertical_load_raos(const ShipModel& ship, const VerticalLoadModel& loads,
                                                                   const std::vector<ConditionResult>& results);

}  // namespace seastrip::strip
