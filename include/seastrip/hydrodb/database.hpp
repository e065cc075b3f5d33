#pragma once
/// \file
/// A rigid body's frequency-domain hydrodynamic database at zero forward speed, whatever produced
/// it: a 3D panel code (WAMIT, NEMOH, Capytaine, HAMS, read by io/hydrodynamic_database.hpp) or
/// seastrip's own strip theory. It is what `rao` and `simulate` need instead of the strips when a
/// case names `[hydrodynamics] database`: A(omega), B(omega), the exciting forces X(omega, beta)
/// (with their Froude-Krylov and diffraction parts when known), A(infinity), the linear restoring
/// C and, from a netCDF file, the rigid-body mass matrix.
///
/// Conventions (docs/conventions.md): dimensional SI values about the body's reference point
/// (the origin of the case's frame: x forward, y to port, z up); matrices indexed (force i,
/// motion j) over surge..yaw; complex amplitudes relative to e^{+i omega t} (WAMIT's convention;
/// Capytaine's e^{-i omega t} values are conjugated by the reader) with the phase of the incident
/// crest at the origin at t = 0; headings beta [deg] are the direction the waves travel towards
/// (0 following, 90 towards port, 180 head seas), as WAMIT's BETA.

#include <Eigen/Core>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace seastrip::hydrodb {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;

inline constexpr double deep_water = std::numeric_limits<double>::infinity();

struct HydrodynamicDatabase {
  std::string source;  ///< the file (or files) it came from, for messages
  std::string format;  ///< "WAMIT", "Capytaine netCDF", "seastrip netCDF", ...
  double water_density = 1025.0;    ///< rho the coefficients were made dimensional with [kg/m^3]
  double gravity = 9.81;            ///< g [m/s^2]
  double water_depth = deep_water;  ///< [m]
  /// A reference length [m] (WAMIT's ulen; 0 when the file has none), e.g. for lambda / L.
  double reference_length = 0.0;

  std::vector<double> omegas;            ///< wave frequencies, strictly ascending, > 0 [rad/s]
  std::vector<Matrix6> added_mass;       ///< A(omega) per frequency [kg, kg m, kg m^2]
  std::vector<Matrix6> damping;          ///< B(omega) per frequency [kg/s, ...]
  std::optional<Matrix6> infinite_frequency_added_mass;  ///< A(infinity), when the file has it
  std::optional<Matrix6> zero_frequency_added_mass;      ///< A(0), when the file has it

  std::vector<double> headings_deg;      ///< strictly ascending [deg]
  /// Exciting force per unit wave amplitude [N/m, N m/m], index omega * headings + heading.
  std::vector<Vector6c> excitation;
  /// Its Froude-Krylov and diffraction parts (same layout), both or neither.
  std::vector<Vector6c> froude_krylov, diffraction;

  std::optional<Matrix6> hydrostatic_stiffness;  ///< linear restoring, hydrostatic + gravity [N/m, N, N m/rad]
  std::optional<Matrix6> inertia_matrix;         ///< rigid-body mass matrix about the reference point

  [[nodiscard]] std::size_t index(std::size_t omega, std::size_t heading) const { return omega * headings_deg.size() + heading; }
  [[nodiscard]] bool has_force_parts() const { return !froude_krylov.empty(); }
  /// Throws InputError (source = the file) listing every inconsistency: sizes, ordering, values
  /// that are not finite, rho or g not positive, a negative damping diagonal.
  void validate() const;
};

/// The database's coefficients at one wave frequency and heading.
struct Coefficients {
  Matrix6 added_mass = Matrix6::Zero();
  Matrix6 damping = Matrix6::Zero();
  Vector6c excitation = Vector6c::Zero();
  Vector6c froude_krylov = Vector6c::Zero();  ///< zero when the database has no parts
  Vector6c diffraction = Vector6c::Zero();
};

/// True when omega [rad/s] lies in the database's range (to 1e-9 relative) and heading_deg
/// (taken modulo 360) in its range of headings.
[[nodiscard]] bool covers(const HydrodynamicDatabase& database, double omega, double heading_deg);

/// The coefficients at (omega, heading), linear between the database's frequencies and (forces)
/// headings; exact at their nodes. Throws InputError when the point lies outside (`covers`).
[[nodiscard]] Coefficients interpolate(const HydrodynamicDatabase& database, double omega, double heading_deg);

/// The radiation coefficients alone at omega (no heading needed), linear between frequencies.
[[nodiscard]] std::pair<Matrix6, Matrix6> radiation_at(const HydrodynamicDatabase& database, double omega);

}  // namespace seastrip::hydrodb
