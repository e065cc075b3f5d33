#pragma once
/// \file
/// Ship responses in irregular seas from the strip-theory RAOs: response spectra, significant
/// amplitudes, zero-crossing periods and most probable maxima, with the roll damping linearised
/// spectrally (iterated on the roll-velocity standard deviation).
///
/// Moments are integrated over the *wave* frequency, m_n = sum_dirs D int |H(omega)|^2 S(omega)
/// |omega_e(omega)|^n d omega, so the multiple-valued mapping omega -> omega_e of following seas
/// and its turning point (d omega_e / d omega = 0) need no special treatment. Narrow-band
/// (Rayleigh) statistics: significant amplitude 2 sqrt(m0), Tz = 2 pi sqrt(m0/m2), most probable
/// largest of N = duration / Tz amplitudes sqrt(2 m0 ln N) (Ochi 1998).

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seastrip/strip/seakeeping.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::strip {

/// A sea state to evaluate.
struct SeaState {
  std::string name;
  waves::SeaSpectrum spectrum;
  double speed = 0.0;            ///< ship speed [m/s]
  double duration = 3.0 * 3600;  ///< exposure for the most probable maximum [s]
};

/// Statistics of one response.
struct ResponseStatistics {
  std::string quantity;   ///< "heave", "roll", ..., or "<point>_vertical_acceleration"
  std::string unit;       ///< of the amplitude ("m", "rad", "m/s^2")
  double m0 = 0.0, m2 = 0.0, m4 = 0.0;  ///< spectral moments in encounter frequency
  [[nodiscard]] double significant_amplitude() const;   ///< 2 sqrt(m0)
  [[nodiscard]] double zero_crossing_period() const;    ///< 2 pi sqrt(m0/m2) [s]
  [[nodiscard]] double most_probable_maximum(double duration) const;  ///< sqrt(2 m0 ln(duration/Tz))
};

/// Result for one sea state.
struct SeaStateResult {
  SeaState sea;
  std::vector<ResponseStatistics> responses;
  double wave_significant_height = 0.0;  ///< 4 sqrt(m0) of the discretised spectrum (check) [m]
  double roll_velocity_std = 0.0;        ///< sigma of the roll rate used for the damping [rad/s]
  /// Mean added resistance in the sea state, 2 sum_dirs D int S(omega) R_aw(omega) d omega with
  /// R_aw per unit squared amplitude of Gerritsma & Beukelman plus the short-wave reflection
  /// (mean_wave_loads, strip/added_resistance.hpp) [N].
  double mean_added_resistance = 0.0;
  /// Long-crested beam seas at zero speed: the mean sway drift force [N] and yaw drift moment about
  /// O [N m] with the motions, 2 int S(omega) F(omega) d omega of the sections' far-field drift
  /// (strip/beam_sea_drift.hpp); nullopt for every other sea state.
  std::optional<double> mean_drift_sway_beam_sea, mean_drift_yaw_beam_sea;
  /// Mean transverse drift force [N] and yaw drift moment about O [N m] of the short waves the
  /// waterline reflects (short_wave_drift, strip/added_resistance.hpp), integrated alike.
  double mean_drift_sway_reflection = 0.0, mean_drift_yaw_reflection = 0.0;
  int roll_iterations = 0;
  /// Long-crested response spectra per unit wave frequency (rows = omegas), for plotting.
  std::vector<double> omegas, encounter_frequencies, wave_spectrum;
  std::vector<std::vector<double>> response_spectra;  ///< [response][omega] [unit^2 s/rad]
};

/// The hydrodynamics (A, B, exciting forces; motions left zero) of every (speed, direction) the
/// spread of some sea states needs, on one wave-frequency grid: the expensive part of the
/// statistics (the 2D sections, solved once for all of them), shared by every sea state of those
/// speeds and directions whatever its Hs, Tp or spectrum shape (a sweep evaluates a scatter
/// diagram on one per speed).
struct SeaHydrodynamics {
  std::vector<double> omegas;                         ///< wave frequencies [rad/s], increasing
  std::vector<std::pair<double, double>> directions;  ///< (speed [m/s], heading [deg]) pairs
  std::vector<ConditionResult> conditions;            ///< [direction * omegas.size() + omega]
  /// The first of the omegas.size() conditions of a (speed, heading), or nullptr.
  [[nodiscard]] const ConditionResult* find(double speed, double heading_deg) const;
};

/// Solves the sections once for every speed and spreading direction of `seas` at the wave
/// frequencies `omegas` (rad/s, increasing, at least 3). With a `store`, as compute_hydrodynamics:
/// the same speeds, directions and frequencies solved before are read from it.
[[nodiscard]] SeaHydrodynamics compute_sea_hydrodynamics(const ShipModel& ship, const std::vector<SeaState>& seas,
                                                         const std::vector<double>& omegas,
                                                         const std::function<void(std::size_t, std::size_t)>& progress = {},
                                                         HydrodynamicsStore* store = nullptr);

/// Evaluates sea states on the hydrodynamics computed for them (their speeds and directions must
/// be among `hydrodynamics.directions`, else InputError), on its wave-frequency grid. The Ikeda
/// roll damping is linearised at phi_a(omega_e) = (3 pi / 8) sqrt(8 / pi) sigma_phidot / |omega_e|,
/// which makes its quadratic parts the stochastic linearisation sqrt(8/pi) sigma B2.
/// `beam_sea_drift` = false leaves out SeaStateResult::mean_drift_sway_beam_sea (it solves every
/// section again at each wave frequency, per beam sea state: a sweep that does not report it).
[[nodiscard]] std::vector<SeaStateResult> evaluate_sea_states(
    const ShipModel& ship, const std::vector<SeaState>& seas, const SeaHydrodynamics& hydrodynamics,
    const ShipRollDampingModel& roll_model, const ExternalTerms& external = {},
    const std::vector<MotionPoint>& points = {}, bool beam_sea_drift = true);

/// Evaluates sea states on the wave-frequency grid `omegas` (rad/s, increasing): the two steps
/// above, the RAOs of each speed and direction the sea states need in one hydrodynamic pass.
[[nodiscard]] std::vector<SeaStateResult> evaluate_sea_states(
    const ShipModel& ship, const std::vector<SeaState>& seas, const std::vector<double>& omegas,
    const ShipRollDampingModel& roll_model, const ExternalTerms& external = {},
    const std::vector<MotionPoint>& points = {},
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace seastrip::strip
