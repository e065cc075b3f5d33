#pragma once
/// \file
/// Time-domain strip theory of a ship advancing at constant speed (docs/theory/strip-theory.md
/// sections 9-10): the Cummins equations with the sectional radiation memory of
/// memory/strip_memory.hpp,
///
///   (M + A_inf) eta'' + B_inf(U) eta' + (C + C'(U)) eta + int K_v eta' + int K_d eta = F_exc(t),
///
/// about the ship origin O, with the linear exciting forces (Froude-Krylov + diffraction, STF) of
/// each regular wave component, in the frame moving with the ship (encounter frequency exact).
/// Integrated by ABM4 (default), RK4 or the adaptive Dormand-Prince method (Integrator); the memory integrals by product
/// integration over the stored history plus the current stage (motions linear over a step,
/// kernels linear between their samples at half the time step, for RK4's half-step stages;
/// timedomain/forces/radiation_convolution.hpp), or by the state-space realisation of the kernels
/// (memory::ShipStateSpace) integrated with the motions. Optionally the vertical
/// shear force and bending moment at cuts (strip/loads.hpp) are recorded.
///
/// Force models (`ShipForceModel`): `linear` (C eta and the linear excitation);
/// `nonlinear_hydrostatics` (C eta replaced by buoyancy minus weight over the exact wetted hull,
/// timedomain/ship_wetted_hull.hpp); `nonlinear_hydrostatics_fk` (also the Froude-Krylov force
/// integrated over the exact wetted hull under the incident wave, the linear Froude-Krylov force
/// then removed from the excitation except in surge, which the strips do not carry). Diffraction
/// and radiation stay linear in every model; no force is counted twice.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/memory/strip_memory.hpp"
#include "seastrip/strip/seakeeping.hpp"
#include "seastrip/timedomain/ship_wetted_hull.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace seastrip::timedomain {

/// One regular wave component in the earth frame: elevation at the ship origin
/// zeta(t) = amplitude cos(omega_e t + phase), travelling towards heading_deg.
struct ShipWave {
  double amplitude = 0.0;    ///< [m]
  double omega = 1.0;        ///< wave frequency [rad/s]
  double heading_deg = 180;  ///< [deg], 180 head seas
  double phase = 0.0;        ///< [rad]
};

enum class ShipForceModel { linear, nonlinear_hydrostatics, nonlinear_hydrostatics_fk };

// The integrators (rk4, abm4, adaptive) are timedomain::Integrator (timedomain/integrator.hpp).
// ABM4's corrector evaluation takes the predictor's surge for the incident-wave phases on the
// wetted hull (it differs from the corrected surge by the corrector's change, O(h^5)), so it
// reuses the predictor's depth profiles.

}  // namespace seastrip::timedomain

template <>
struct seastrip::EnumNames<seastrip::timedomain::ShipForceModel> {
  using E = timedomain::ShipForceModel;
  static constexpr std::array<EnumName<E>, 3> table{{{E::linear, "linear"},
                                                     {E::nonlinear_hydrostatics, "nonlinear-hydrostatics"},
                                                     {E::nonlinear_hydrostatics_fk, "nonlinear-hydrostatics+fk"}}};
};

namespace seastrip::timedomain {

struct ShipSimulationOptions {
  ShipForceModel force_model = ShipForceModel::linear;
  /// Radiation memory: the convolution over the stored history (cost per step grows with the
  /// window) or the state-space realisation of K_v, K_d (memory::ShipStateSpace; cost per step
  /// independent of the window; the vertical loads' memory stays a convolution).
  RadiationEngine engine = RadiationEngine::convolution;
  memory::StateSpaceOptions state_space{0.01, 40};
  Integrator integrator = Integrator::abm4;  ///< time integration (timedomain/integrator.hpp)
  double relative_tolerance = 1e-7;          ///< of the adaptive integrator, in (0, 0.01)
  /// Non-linear models: clip the stations by the incident plus the linear diffracted wave
  /// elevation beside them (ShipWettedHull::set_side_diffraction) instead of the incident wave
  /// alone. Needs omega_e > 0 for every component (head to beam seas, or waves not overtaking).
  bool diffraction_elevation = false;
  double time_step = 0.0;   ///< [s]; must be twice the memory's kernel step
  double duration = 0.0;    ///< [s]
  double ramp_time = 0.0;   ///< raised-cosine ramp of the excitation [s]
  int record_every = 1;     ///< store every n-th step
  /// Viscous roll moment -(B1 phi' + B2 |phi'| phi') [N m s/rad, N m s^2/rad^2], e.g. from
  /// ship_quadratic_roll_damping; a pure couple added to the roll equation.
  double roll_linear_damping = 0.0;
  double roll_quadratic_damping = 0.0;
  /// Linear external damping and stiffness about O (mooring, course keeping). At speed the
  /// Munk term C'66 = -U^2 A22_inf makes yaw statically unstable, so long runs at U > 0 need a
  /// course-keeping yaw stiffness and damping here (an autopilot), as a real ship has.
  strip::ExternalTerms external;
  /// Motions of O at t = 0 (from rest otherwise), e.g. a small heel to seed parametric roll.
  strip::Vector6 initial_motions = strip::Vector6::Zero();
  void validate(const std::string& source = "ship simulation options") const;
};

struct ShipTimeSeries {
  std::vector<double> time;
  std::vector<double> wave;           ///< incident elevation at O with the ramp (what the forces see) [m]
  std::vector<strip::Vector6> motions;  ///< surge..yaw of O [m, rad]
  /// With a load model: wave-induced vertical shear force [N] and bending moment [N m] (M > 0
  /// hogging) per record and cut, i.e. the total minus the still-water value of the same force
  /// model at rest, which is given separately.
  std::vector<std::vector<double>> shear, moment;
  std::vector<double> still_water_shear, still_water_moment;
  /// What the run noticed, with the time and a hint (the deck edge under water, ...).
  Diagnostics diagnostics;
};

/// Least-squares first harmonic at `omega` (with a constant and a linear drift) of one motion over
/// the last `periods` periods: returns X with x(t) ~ Re[X e^{i omega t}].
[[nodiscard]] std::complex<double> first_harmonic(const ShipTimeSeries& series, int mode, double omega, int periods);
/// The same for any record `values` sampled at `time`.
[[nodiscard]] std::complex<double> first_harmonic(const std::vector<double>& time, const std::vector<double>& values,
                                                  double omega, int periods);

/// Ikeda's ship roll damping (strip::ship_roll_damping, viscous components incl. the wave speed
/// correction) as B1 + B2 |phi'| at encounter frequency omega_e and speed U, fitted through
/// phi_a = 0.05 and 0.15 rad; `wave_damping_about_g` is the zero-speed potential B44 about G.
[[nodiscard]] QuadraticRollDamping ship_quadratic_roll_damping(const strip::ShipModel& ship,
                                                               const strip::ShipRollDampingModel& model,
                                                               double omega_e, double speed,
                                                               double wave_damping_about_g);

/// Positive (crest) and negative (trough) amplitudes of one record after `start` [s], measured
/// from the record's mean: per cycle between successive zero up-crossings of (x - mean) its
/// largest and smallest value. Regular waves: the mean over the cycles is the steady amplitude;
/// irregular seas: also the significant values (mean of the highest third) and the most probable
/// largest peak in `exposure` seconds from a Rayleigh fit of each side's peaks,
/// sigma^2 = mean(peak^2) / 2, x_max = sigma sqrt(2 ln(exposure / T_z)) (so sagging and hogging,
/// or crest and trough, get their own extremes); with exposure <= T_z the extremes are the
/// largest peaks of the record.
struct PeakStatistics {
  double mean = 0.0;
  double positive_mean = 0.0, negative_mean = 0.0;
  double positive_max = 0.0, negative_max = 0.0;
  double positive_significant = 0.0, negative_significant = 0.0;
  double positive_extreme = 0.0, negative_extreme = 0.0;
  double zero_crossing_period = 0.0;  ///< record length / cycles [s]
  double exposure = 0.0;              ///< [s] of the extreme estimate
  int cycles = 0;
  /// Per cycle, in time order: its largest value above and its deepest below the mean (both >= 0
  /// unless the cycle stays on one side), for peak distributions.
  std::vector<double> positive_peaks, negative_peaks;
};
[[nodiscard]] PeakStatistics peak_statistics(const ShipTimeSeries& series, int mode, double start,
                                             double exposure = 3.0 * 3600.0);
/// The same for any record `values` sampled at `time`.
[[nodiscard]] PeakStatistics peak_statistics(const std::vector<double>& time, const std::vector<double>& values, double start,
                                             double exposure = 3.0 * 3600.0);

template <int Dofs>
class BodySimulator;
template <int Dofs>
class LinearWaveExcitation;

/// The ship's time domain as a composition of force models on the rigid-body core
/// (timedomain/rigid_body.hpp): the linear excitation (without its Froude-Krylov part when the
/// exact wetted hull integrates it), the linear restoring or the exact wetted hull, the radiation
/// memory (convolution or state space), the viscous roll damping and the external terms; the
/// vertical loads are an observer of the run.
class ShipSimulator {
 public:
  /// Computes the exciting forces of every component (strip::compute_hydrodynamics at the
  /// memory's speed) and composes the models. Throws InputError for inconsistent options (and
  /// for an ABM4 step beyond its stability limit).
  ///
  /// With `loads` (kept by reference) the vertical shear force and bending moment at its cuts
  /// are recorded too: inertia of the mass distribution minus the sectional forces of the same
  /// force model (exact wetted hull or linear restoring and Froude-Krylov, linear diffraction
  /// with STF's speed terms, radiation from the sections' memory with the momentum flux through
  /// the cut; strip/loads.hpp, memory::LoadRadiation). `memory` is kept by reference too.
  /// `hydrodynamics_store` (not kept) may hold the exciting forces of the components from an
  /// earlier run (strip/hydrodynamics_store.hpp); null: they are solved.
  ShipSimulator(const strip::ShipModel& ship, const memory::StripMemory& memory, std::vector<ShipWave> waves,
                const ShipSimulationOptions& options, const strip::VerticalLoadModel* loads = nullptr,
                strip::HydrodynamicsStore* hydrodynamics_store = nullptr);

  /// Runs from rest (or the initial motions); `progress(t, duration)` is called every 1 % of the
  /// run. Const: two runs give the same record. Throws NumericalError with the time if the
  /// motions diverge or the ship capsizes.
  [[nodiscard]] ShipTimeSeries run(const std::function<void(double, double)>& progress = {}) const;

 private:
  void compose_models(const std::vector<strip::ConditionResult>& hydrodynamics);
  void prepare_loads(const std::vector<strip::ConditionResult>& hydrodynamics);

  const strip::ShipModel& ship_;
  const memory::StripMemory& memory_;
  std::vector<ShipWave> waves_;
  ShipSimulationOptions options_;
  std::shared_ptr<ShipWettedHull> wetted_hull_;  ///< the non-linear models' hull (shared with its force model)
  std::shared_ptr<const LinearWaveExcitation<6>> excitation_;
  std::shared_ptr<const BodySimulator<6>> core_;
  std::size_t wetted_hull_model_ = 0;  ///< index of the wetted hull among the models (with wetted_hull_)
  const strip::VerticalLoadModel* loads_ = nullptr;
  memory::LoadRadiation load_radiation_;
  /// [component][cut]: complex shear and moment of the linear wave forces per unit amplitude.
  std::vector<std::vector<std::complex<double>>> wave_shear_, wave_moment_;
  std::vector<double> encounter_;  ///< omega_e per component [rad/s]
  Diagnostics setup_;              ///< of the set-up (the memory's Kramers-Kronig quality)
};

}  // namespace seastrip::timedomain
