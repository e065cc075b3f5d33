#pragma once
/// \file
/// Time-domain motions of a floating section (Cummins 1962; seed thesis chapter 5):
///
///   (M + A_inf) x'' + int_0^t K(t - tau) x'(tau) d tau + F_restoring(x, t) = F_exc(t) + F_FK,nl + F_visc + F_moor
///
/// for sway and heave of G and roll about G. The force models are independent and chosen by
/// options: linear or non-linear restoring (hydrostatic pressure over the exact wetted section
/// under the free surface at the body: incident + diffracted + radiated elevations), the
/// incident-wave (Froude-Krylov) pressure optionally over the exact wetted section too (then the
/// linear FK part is taken out of the excitation, so nothing is counted twice), viscous roll
/// damping, soft sway mooring. The radiation memory is a direct convolution over the stored
/// velocity history or a state-space system (memory/state_space.hpp).
///
/// Time stepping (timedomain/integrator.hpp): fixed-step RK4 (the default, the thesis' choice;
/// the convolution is evaluated inside each sub-step with the velocity history interpolated
/// linearly, so results do not depend on the step beyond the RK4 error), ABM4 (two evaluations a
/// step), or Boost.Odeint's adaptive Dormand-Prince 5(4) with the state-space engine. Start from rest with a raised-cosine ramp of the wave amplitude
/// r(t) = (1 - cos(pi t / T_ramp)) / 2, or from the frequency-domain solution (regular waves).

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/memory/retardation.hpp"
#include "seastrip/memory/state_space.hpp"
#include "seastrip/motions2d/section_body.hpp"
#include "seastrip/roll/ikeda.hpp"
#include "seastrip/timedomain/diagnostics.hpp"
#include "seastrip/timedomain/integrator.hpp"
#include "seastrip/timedomain/wetted_section.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::timedomain {

enum class RadiationEngine { convolution, state_space };
enum class RestoringModel { linear, nonlinear };
/// The free surface the non-linear restoring is clipped by.
enum class FreeSurfaceModel { still_water, incident, full };  ///< full: incident + diffracted + radiated
enum class Start { rest, frequency_domain };
/// none; quadratic: -(B1 + B2 |phi'|) phi'; amplitude_dependent: -B(phi_a, omega) phi' with phi_a
/// from the last wave period's roll extremes (thesis 6.1, regular waves only).
enum class ViscousRollModel { none, quadratic, amplitude_dependent };

}  // namespace seastrip::timedomain

// Names as case files and outputs spell them (core/enum_names.hpp).
template <>
struct seastrip::EnumNames<seastrip::timedomain::RadiationEngine> {
  using E = timedomain::RadiationEngine;
  static constexpr std::array<EnumName<E>, 2> table{{{E::convolution, "convolution"}, {E::state_space, "state-space"}}};
};
template <>
struct seastrip::EnumNames<seastrip::timedomain::RestoringModel> {
  using E = timedomain::RestoringModel;
  static constexpr std::array<EnumName<E>, 2> table{{{E::linear, "linear"}, {E::nonlinear, "nonlinear"}}};
};
template <>
struct seastrip::EnumNames<seastrip::timedomain::FreeSurfaceModel> {
  using E = timedomain::FreeSurfaceModel;
  static constexpr std::array<EnumName<E>, 3> table{{{E::still_water, "still"}, {E::incident, "incident"}, {E::full, "full"}}};
};
template <>
struct seastrip::EnumNames<seastrip::timedomain::Start> {
  using E = timedomain::Start;
  static constexpr std::array<EnumName<E>, 2> table{{{E::rest, "rest"}, {E::frequency_domain, "frequency-domain"}}};
};
template <>
struct seastrip::EnumNames<seastrip::timedomain::ViscousRollModel> {
  using E = timedomain::ViscousRollModel;
  static constexpr std::array<EnumName<E>, 3> table{
      {{E::none, "none"}, {E::quadratic, "quadratic"}, {E::amplitude_dependent, "amplitude-dependent"}}};
};

namespace seastrip::timedomain {

struct SimulationOptions {
  // Left empty, a value is automatic; given, it must be > 0 (ramp_time >= 0, 0 = no ramp), as
  // the ship's options.
  std::optional<double> time_step;        ///< [s]; automatic: T_min / 60, T_min the shortest wave period
  std::optional<double> duration;         ///< [s]; automatic: 40 periods of the (peak) wave
  std::optional<double> output_interval;  ///< [s]; automatic: every step
  RadiationEngine engine = RadiationEngine::convolution;
  Integrator integrator = Integrator::rk4;
  RestoringModel restoring = RestoringModel::linear;
  FreeSurfaceModel free_surface = FreeSurfaceModel::full;
  bool nonlinear_froude_krylov = false;
  Start start = Start::rest;
  /// Initial displacement (sway, heave of G [m], roll [rad]) at rest, for decay tests.
  Eigen::Vector3d initial_offset = Eigen::Vector3d::Zero();
  std::optional<double> ramp_time;  ///< [s]; automatic: 4 periods of the (peak) wave; 0 = no ramp
  ViscousRollModel viscous_roll = ViscousRollModel::none;
  double roll_linear_damping = 0.0;     ///< B1 [N m s/rad per m] (quadratic model)
  double roll_quadratic_damping = 0.0;  ///< B2 [N m s^2/rad^2 per m] (quadratic model)
  roll::RollDampingModel roll_damping{};  ///< Ikeda components (amplitude-dependent model)
  double sway_stiffness = 0.0;   ///< [N/m per m] soft mooring
  std::optional<double> freeboard;  ///< [m] hull above the waterline for the non-linear forces; automatic: the draught
  double relative_tolerance = 1e-7;  ///< adaptive integrator
  /// Throws InputError listing every invalid or incompatible option.
  void validate(const std::string& source = "simulation options") const;
};

/// The frequency-domain data and memory functions of a section, prepared once (about G).
struct SectionHydrodynamics {
  memory::RadiationData data;
  memory::RetardationFunctions kernels;
  memory::ElevationResponses elevation;
  memory::StateSpaceRadiation state_space;
  bool has_state_space = false;
  /// The kernels' Kramers-Kronig report per entry, the check's low end at a tenth of the
  /// frequency of the largest damping: how well K(t) rebuilds a(omega), b(omega). Made once with
  /// the kernels; the simulator warns when a damping error passes 2 % (physics_checks.hpp).
  std::vector<memory::KramersKronigError> kramers_kronig;
  /// The largest damping error of that report.
  [[nodiscard]] double worst_kramers_kronig_damping() const;
};

/// Solves the BEM over an automatic frequency grid with the reference point at G (heading
/// `heading_deg`) and builds K(t), the elevation responses and (optionally) the state space.
[[nodiscard]] SectionHydrodynamics prepare_hydrodynamics(
    const geometry::Section& section, Point2 centre_of_gravity, bem2d::SolverOptions options, double heading_deg,
    bool with_state_space, const memory::StateSpaceOptions& state_space = {},
    const std::function<void(std::size_t, std::size_t)>& progress = {});

struct TimeSeries {
  std::vector<double> time;                  ///< [s]
  std::vector<double> wave_elevation;        ///< incident zeta at the origin (with the ramp) [m]
  std::vector<Eigen::Vector3d> motion;       ///< sway, heave of G [m], roll [rad]
  std::vector<Eigen::Vector3d> velocity;
  Diagnostics diagnostics;                   ///< of the set-up and the run (timedomain/physics_checks.hpp)
  long steps = 0;                            ///< RK4 steps or accepted adaptive steps
};

template <int Dofs>
class BodySimulator;
template <int Dofs>
class BodyForceModel;
template <int Dofs>
class LinearWaveExcitation;
template <int Dofs>
struct WaveForceComponent;

/// The section's time domain as a composition of force models on the rigid-body core
/// (timedomain/rigid_body.hpp, 3 degrees of freedom): the linear excitation (without its
/// Froude-Krylov part when the wetted section integrates it), the linear restoring or the exact
/// wetted section, the radiation memory (convolution or state space), the viscous roll damping
/// (quadratic or amplitude-dependent) and the sway mooring. `section` and `hydro` are kept by
/// reference.
class Simulator {
 public:
  /// Resolves the automatic step, duration and ramp and composes the models. Throws InputError
  /// listing every invalid or incompatible option (and an ABM4 step beyond its stability limit).
  Simulator(const geometry::Section& section, const motions2d::SectionBody& body, const SectionHydrodynamics& hydro,
            std::vector<waves::WaveComponent> waves, const SimulationOptions& options, double water_density,
            double gravity);
  /// Integrates the equations of motion; `progress(t, duration)` every 1 % of the run. Throws
  /// NumericalError (with the time and a hint) on divergence or capsize. Const: two runs give the
  /// same record.
  [[nodiscard]] TimeSeries run(const std::function<void(double, double)>& progress = {}) const;
  [[nodiscard]] double time_step() const noexcept { return dt_; }
  [[nodiscard]] double duration() const noexcept { return duration_; }
  /// The raised-cosine ramp of the wave amplitude [s] (0 from the frequency-domain start).
  [[nodiscard]] double ramp_time() const noexcept { return ramp_time_; }

 private:
  /// The regular wave's frequency-domain motions X zeta [m, rad] at omega, and the roll amplitude.
  struct FrequencyDomainState {
    Eigen::Vector3cd motion = Eigen::Vector3cd::Zero();
    double omega = 0.0;
    double roll_amplitude = 0.0;
  };
  void resolve_scales();
  void compose_models();
  [[nodiscard]] FrequencyDomainState frequency_domain_state() const;
  [[nodiscard]] std::vector<WaveForceComponent<3>> excitation_components();
  [[nodiscard]] std::shared_ptr<const BodyForceModel<3>> wetted_section_model(
      const Eigen::Matrix3d& linear_restoring, const std::function<Eigen::Vector3d(double)>& past_velocity,
      std::size_t memory_length) const;

  const geometry::Section& section_;
  motions2d::SectionBody body_;
  const SectionHydrodynamics& hydro_;
  std::vector<waves::WaveComponent> waves_;
  SimulationOptions options_;
  double rho_ = 0.0, g_ = 0.0;
  double dt_ = 0.0, duration_ = 0.0, ramp_time_ = 0.0;
  std::shared_ptr<const LinearWaveExcitation<3>> excitation_;
  std::shared_ptr<const BodySimulator<3>> core_;
  Diagnostics setup_;  ///< of the set-up (components outside the BEM grid)
};

/// The whole least-squares fit x(t) = mean + drift (t - t_mid) + Re[X e^{i omega t}] over the
/// last `periods` periods (t_mid the window's middle), for the section and the ship alike.
struct HarmonicFit {
  std::complex<double> amplitude = 0.0;  ///< X
  double mean = 0.0;                     ///< at the window's middle
  double drift = 0.0;                    ///< d/dt of the slow part [unit/s]
};
[[nodiscard]] HarmonicFit harmonic_fit(const std::vector<double>& time, const std::vector<double>& values, double omega,
                                       int periods);

/// Steady amplitudes over the last `periods` periods of `period`: per mode the mean of the
/// positive peaks (maxima per period) and of the negative peaks (|minima|); and from a
/// least-squares fit x = mean + drift (t - t_mid) + Re[X e^{i omega t}] the mean value, the drift
/// velocity and the first-harmonic complex amplitude X (phase relative to cos(omega t) of the wave
/// at the origin).
struct SteadyAmplitudes {
  Eigen::Vector3d positive = Eigen::Vector3d::Zero();
  Eigen::Vector3d negative = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_velocity = Eigen::Vector3d::Zero();  ///< drift velocity of the fit
  Eigen::Vector3cd first_harmonic = Eigen::Vector3cd::Zero();
  double wave_positive = 0.0;
  double wave_negative = 0.0;
};
[[nodiscard]] SteadyAmplitudes steady_amplitudes(const TimeSeries& series, double period, int periods);

/// Equivalent quadratic roll damping B1 + B2 |phi'| from Ikeda's components at frequency
/// `omega`: B_eq(phi_a) = B1 + 8/(3 pi) omega phi_a B2 fitted through phi_a = 0.05 and 0.15 rad.
struct QuadraticRollDamping {
  double linear = 0.0;
  double quadratic = 0.0;
};
/// B1, B2 through two equivalent-linear values B_eq(phi_a) at phi_a = 0.05 and 0.15 rad
/// (B_eq = B1 + 8/(3 pi) omega phi_a B2), both clipped at 0.
[[nodiscard]] QuadraticRollDamping fit_quadratic_roll_damping(const std::function<double(double)>& equivalent_linear,
                                                              double omega);
[[nodiscard]] QuadraticRollDamping quadratic_roll_damping(const roll::RollDampingModel& model,
                                                          const roll::SectionParticulars& section, double omega,
                                                          double water_density);

}  // namespace seastrip::timedomain
