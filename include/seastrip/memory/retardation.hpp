#pragma once
/// \file
/// Radiation memory of a 2D section: retardation functions K_kj(t) from the BEM damping, their
/// Kramers-Kronig quality report, and the impulse responses of the radiated wave elevation at
/// the two sides of the section (Cummins 1962; Ogilvie 1964; seed thesis 5.2-5.4).
///
///   K_kj(t) = (2/pi) int_0^inf b_kj(omega) cos(omega t) d omega
///
/// b_kj is taken piecewise linear between the BEM frequencies (integrated exactly against the
/// cosine, so any t is accurate), b = 0 at omega = 0, and beyond the last frequency a fitted tail
/// b ~ c / omega^n (integer n >= 2) integrated analytically. K is tabulated on a uniform grid up
/// to a cut-off time chosen from its decay. Radiation force: F_k = -a_inf,kj x_j'' - int K x_j'.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"

namespace seastrip::memory {

/// Hydrodynamic coefficients of one section over a frequency grid (per unit length, about the
/// solver's reference point), and the radiated-wave elevation at the two waterline sides.
struct RadiationData {
  std::vector<double> omegas;                      ///< ascending [rad/s]
  std::vector<Eigen::Matrix3d> added_mass;         ///< a_kj(omega)
  std::vector<Eigen::Matrix3d> damping;            ///< b_kj(omega)
  Eigen::Matrix3d added_mass_infinite = Eigen::Matrix3d::Zero();
  /// y [m] of the free-surface points just outside the starboard (0) and port (1) waterline.
  std::array<double, 2> side_y{0.0, 0.0};
  /// Radiated elevation per unit motion amplitude of each mode at the two sides, per frequency.
  std::vector<std::array<Eigen::Vector3cd, 2>> side_elevation;
  /// Exciting force per unit wave amplitude and diffracted elevation at the sides (heading 0 of
  /// the request), per frequency; used by the time-domain excitation.
  std::vector<Eigen::Vector3cd> excitation;
  std::vector<Eigen::Vector3cd> froude_krylov;
  std::vector<std::array<std::complex<double>, 2>> side_diffracted_elevation;
  double heading_deg = 90.0;
  /// Half beam [m]: the length that makes roll entries comparable with sway and heave when
  /// deciding which entries are zero (a circle rolling about its centre radiates nothing).
  double length_scale = 1.0;
  /// Water depth h [m] of the solve (infinite: deep water). In finite depth heave's damping does
  /// not vanish as omega -> 0 (long waves still carry energy away) while sway's does, so K(t)
  /// takes b(0) from the line through the two lowest frequencies (zero where it changes sign).
  double water_depth = waves::deep_water;
};

/// A frequency grid for the retardation functions: `count` frequencies, uniform from
/// omega_min (k B = 0.005) to omega_max (k B = 40, or where the panels still resolve a
/// wavelength by 6 panels, whichever is lower), B the waterline beam.
[[nodiscard]] std::vector<double> automatic_frequency_grid(const bem2d::SectionSolver& solver, int count = 400);

/// Solves the BEM at every frequency of `omegas` (in parallel) for heading `heading_deg`.
[[nodiscard]] RadiationData compute_radiation_data(const bem2d::SectionSolver& solver, const std::vector<double>& omegas,
                                                   double heading_deg = 90.0,
                                                   const std::function<void(std::size_t, std::size_t)>& progress = {});

/// compute_radiation_coefficients in two steps, for a batch that solves many sections'
/// frequencies together: the frame (the frequencies, side points, length scale, a_inf and water
/// depth, with a_kj and b_kj sized to `omegas` and zero), then the solve at omegas[f] into
/// added_mass[f] and damping[f] (the radiation problems alone; frequencies in any order or
/// in parallel, each its own).
[[nodiscard]] RadiationData radiation_coefficients_frame(const bem2d::SectionSolver& solver, const std::vector<double>& omegas);
void solve_radiation_coefficients(const bem2d::SectionSolver& solver, std::size_t f, RadiationData& data);

/// The radiation coefficients alone: a_kj, b_kj and a_inf at every frequency of `omegas`, with
/// compute_radiation_data's side_y, length scale and depth; the excitation and the elevations
/// are left empty. What a ship's memory needs (its waves come from strip theory): the solves
/// skip the diffraction problem, the incident wave and the free-surface points, and the
/// coefficients are those of compute_radiation_data.
[[nodiscard]] RadiationData compute_radiation_coefficients(const bem2d::SectionSolver& solver, const std::vector<double>& omegas,
                                                           const std::function<void(std::size_t, std::size_t)>& progress = {});

/// High-frequency tail b(omega) ~ coefficient / omega^exponent beyond `start`.
struct Tail {
  double start = 0.0;        ///< last BEM frequency [rad/s]
  double coefficient = 0.0;  ///< c (0: no tail)
  int exponent = 2;          ///< n
};

/// Fits the tail to the last 15 % of the grid (log-log least squares on |b|, n rounded to an
/// integer in [2, 12], c refitted and matched to the last value). Zero tail if b is ~0 there.
[[nodiscard]] Tail fit_tail(const std::vector<double>& omegas, const std::vector<double>& values);

/// c int_Omega^inf omega^-n cos(omega t) d omega (the tail's share of K(t) times pi/2), exact
/// via exponential integrals: Omega^{1-n} Re E_n(-i Omega t).
[[nodiscard]] double tail_cosine_integral(const Tail& tail, double t);

struct RetardationOptions {
  double time_step = 0.0;  ///< [s]; 0 = pi / (32 omega_max): linear interpolation then rebuilds b to ~0.05 %
  /// K is cut at the time after which every |K_kj| stays below this fraction of its maximum.
  double relative_cutoff = 1e-4;
  double maximum_time = 0.0;  ///< [s] computed window; 0 = 60 periods of the damping peak
  void validate(const std::string& source = "retardation options") const;
};

/// Relative error of the Kramers-Kronig reconstruction of one coefficient.
struct KramersKronigError {
  int k = 0, j = 0;            ///< mode indices (0 sway, 1 heave, 2 roll)
  double added_mass = 0.0;     ///< max |a_rebuilt - a_bem| / max |a_bem| over the checked range
  double damping = 0.0;        ///< max |b_rebuilt - b_bem| / max |b_bem|
};

/// Retardation functions K_kj(t) of one section.
class RetardationFunctions {
 public:
  RetardationFunctions() = default;
  RetardationFunctions(const RadiationData& data, const RetardationOptions& options = {});

  [[nodiscard]] double time_step() const noexcept { return dt_; }
  [[nodiscard]] double cutoff_time() const noexcept { return dt_ * static_cast<double>(samples_ - 1); }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  /// K_kj at sample n (t = n dt), 0 <= n < samples(); 0 for an entry that is not active.
  [[nodiscard]] double sample(int k, int j, std::size_t n) const { return active_[k * 3 + j] ? kernels_[k * 3 + j][n] : 0.0; }
  /// K(t) by linear interpolation, 0 beyond the cut-off.
  [[nodiscard]] Eigen::Matrix3d operator()(double t) const;
  [[nodiscard]] const Eigen::Matrix3d& added_mass_infinite() const noexcept { return added_mass_infinite_; }
  [[nodiscard]] const Tail& tail(int k, int j) const { return tails_[k * 3 + j]; }
  /// True for the entries that are not identically zero (couplings zero by symmetry are not).
  [[nodiscard]] bool active(int k, int j) const { return active_[k * 3 + j]; }

  /// a(omega) = a_inf - (1/omega) int_0^Tc K sin(omega t) dt and b(omega) = int_0^Tc K cos dt.
  [[nodiscard]] Eigen::Matrix3d rebuilt_added_mass(double omega) const;
  [[nodiscard]] Eigen::Matrix3d rebuilt_damping(double omega) const;
  /// Kramers-Kronig check against the BEM data at frequencies >= minimum_omega, every active entry.
  [[nodiscard]] std::vector<KramersKronigError> kramers_kronig(const RadiationData& data, double minimum_omega) const;
  /// The same for entry (k, j) alone (none when it is not active): one kernel's transforms
  /// instead of every active entry's (a ship's memory reports heave's).
  [[nodiscard]] std::optional<KramersKronigError> kramers_kronig(const RadiationData& data, double minimum_omega, int k, int j) const;

 private:
  [[nodiscard]] std::vector<KramersKronigError> kramers_kronig_of(const RadiationData& data, double minimum_omega,
                                                                  const std::array<bool, 9>& entries) const;
  double dt_ = 0.0;
  std::size_t samples_ = 0;
  std::array<std::vector<double>, 9> kernels_;
  std::array<Tail, 9> tails_;
  std::array<bool, 9> active_{};
  Eigen::Matrix3d added_mass_infinite_ = Eigen::Matrix3d::Zero();
};

/// Impulse responses of the radiated elevation at the two sides to the mode velocities:
/// eta_side(t) = sum_j int h_side,j(t - tau) x_j'(tau) d tau, with
/// h(t) = (2/pi) int_0^inf Re[H(omega) / (i omega)] cos(omega t) d omega (H per unit motion).
class ElevationResponses {
 public:
  ElevationResponses() = default;
  ElevationResponses(const RadiationData& data, double time_step, double cutoff_time);
  [[nodiscard]] double time_step() const noexcept { return dt_; }
  [[nodiscard]] std::size_t samples() const noexcept { return samples_; }
  [[nodiscard]] double sample(int side, int mode, std::size_t n) const { return kernels_[side * 3 + mode][n]; }
  /// Rebuilt H(omega) / (i omega) for the quality check.
  [[nodiscard]] std::complex<double> rebuilt(int side, int mode, double omega) const;

 private:
  double dt_ = 0.0;
  std::size_t samples_ = 0;
  std::array<std::vector<double>, 6> kernels_;
};

}  // namespace seastrip::memory
