#pragma once
/// \file
/// A 2D section (a long cylinder) as a scenario: its hydrodynamic coefficients
/// (`hydrodynamics`, `seastrip hydro2d`), its sway, heave and roll in regular waves
/// (`motions`, `seastrip motions2d`) and its time-domain motions (`simulate`,
/// `seastrip simulate2d`). The members are the case file's tables and keys (docs/user-guide.md,
/// "Section cases"); whole-body values are for `body.length` metres of cylinder, as a model is
/// measured, and converted to per metre here.
///
/// ```cpp
/// seastrip::scenario::SectionScenario s;
/// s.section = {{{0.1465, 0.0}, {0.0, -0.1465}}, {}, "triangle", true};  // half-section WL -> keel
/// s.omegas = {4.0, 6.0, 8.0};
/// const auto coefficients = seastrip::scenario::hydrodynamics(s);
/// ```

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/bem2d/section_solver.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/motions2d/beam_sea_motions.hpp"
#include "seastrip/motions2d/section_body.hpp"
#include "seastrip/scenario/common.hpp"
#include "seastrip/timedomain/simulation.hpp"

namespace seastrip::scenario {

/// [numerics] of a section: the panels of the 2D solver and the equivalent linearisation of the
/// roll damping (motions).
struct SectionNumerics {
  int panels = 0;          ///< hull panels on the given contour, rounded up to even; 0 = default
  bool lid = true;         ///< interior-waterline lid: removes the irregular frequencies
  int lid_panels = 0;      ///< 0 = twice the mean hull panel
  bool richardson = true;  ///< 2 R(N) - R(N/2)
  int max_iterations = 100;  ///< equivalent linearisation of the roll damping
  double tolerance = 1e-9;   ///< relative, on the roll amplitude
};

/// [body]: the floating cylinder, whole-body values for `length` metres.
struct SectionBody {
  double length = 1.0;                         ///< [m]
  std::optional<double> mass;                  ///< [kg]; default the displaced mass
  std::optional<double> z_g;                   ///< G above the waterline [m]; or
  std::optional<double> kg;                    ///< G above the keel [m]
  std::optional<double> roll_inertia;          ///< I_xx about G [kg m^2]; or
  std::optional<double> roll_radius_of_gyration;  ///< [m]
};

/// How the viscous roll damping is modelled. `ikeda`: Ikeda's components, in the frequency
/// domain linearised at the computed roll amplitude, in the time domain evaluated at the roll
/// amplitude of the last period (regular waves); `ikeda_quadratic`: Ikeda's components fitted
/// as B1 + B2 |phi'| at the roll natural frequency (time domain, any sea); `linear_quadratic`:
/// the user's B1, B2; `none`.
enum class SectionRollDampingModel { ikeda, ikeda_quadratic, linear_quadratic, none };

/// [roll_damping] (whole-body values for body.length metres).
struct SectionRollDamping {
  SectionRollDampingModel model = SectionRollDampingModel::ikeda;
  std::optional<double> bilge_radius;         ///< [m]; default estimated from the area coefficient
  double bilge_keel_breadth = 0.0;            ///< [m]; 0 = no bilge keels
  std::optional<double> bilge_keel_length;    ///< [m] along the body; default body.length
  bool friction = true;                       ///< Kato skin friction
  bool eddy = true;                           ///< Ikeda eddy making
  double kinematic_viscosity = roll::default_kinematic_viscosity;  ///< [m^2/s]
  double linear = 0.0;                        ///< B1 [N m s/rad] (linear_quadratic)
  double quadratic = 0.0;                     ///< B2 [N m s^2/rad^2] (linear_quadratic)
};

/// Spectra of an irregular sea for a section.
enum class SectionSpectrum { jonswap, pierson_moskowitz };

/// [waves] of a section: heading for every command, amplitudes for the frequency-domain motions,
/// and the regular wave or spectrum of a simulation.
struct SectionWaves {
  double heading_deg = 90.0;        ///< relative to the section; 90 = beam waves towards +y
  /// motions: the wave amplitudes [m] (default 0.01 m); simulate, regular: exactly one.
  std::vector<double> amplitudes;
  WaveKind type = WaveKind::regular;  ///< simulate
  std::optional<double> omega;        ///< simulate, regular [rad/s]
  SectionSpectrum spectrum = SectionSpectrum::jonswap;  ///< simulate, irregular
  std::optional<double> hs, tp;       ///< [m], [s]
  double gamma = 3.3;
  int components = 200;
  std::optional<double> omega_min, omega_max;  ///< [rad/s]; default 0.3 and 3.5 omega_p
  std::uint64_t seed = 1;
};

/// [simulation] of a section (`simulate`); empty optionals are automatic.
struct SectionSimulation {
  std::optional<double> duration;         ///< [s]; default 40 wave (peak) periods
  std::optional<double> time_step;        ///< [s]; default the shortest wave period / 60
  std::optional<double> output_interval;  ///< [s]; default every step
  timedomain::RadiationEngine engine = timedomain::RadiationEngine::convolution;
  timedomain::Integrator integrator = timedomain::Integrator::rk4;
  timedomain::RestoringModel restoring = timedomain::RestoringModel::linear;
  timedomain::FreeSurfaceModel free_surface = timedomain::FreeSurfaceModel::full;
  bool nonlinear_froude_krylov = false;   ///< froude_krylov = "nonlinear"
  timedomain::Start start = timedomain::Start::rest;
  std::optional<double> ramp_time;        ///< [s]; default 4 wave periods; 0 = no ramp
  std::optional<double> freeboard;        ///< [m] above the waterline; default the draught
  int summary_periods = 10;               ///< regular waves: periods of the steady amplitudes
};

/// The analysis a section scenario is checked for (each needs different tables).
enum class SectionAnalysis { hydrodynamics, motions, simulation };

struct SectionScenario {
  std::string source = "section scenario";  ///< names the scenario in messages (the case file)
  geometry::SectionInput section;           ///< [section] offsets
  Environment environment;
  Point2 reference_point{0.0, 0.0};         ///< [m] roll axis and moment reference (y, z)
  SectionNumerics numerics;
  /// [frequencies] wave frequencies [rad/s]; empty: 46 from 0.2 to 2.0 (hydrodynamics), 60 from
  /// k B = 0.05 to 4 (motions).
  std::vector<double> omegas;
  std::vector<double> elevation_points_y;   ///< hydrodynamics: free-surface points y [m]
  SectionWaves waves;
  std::optional<SectionBody> body;          ///< motions, simulate
  SectionRollDamping roll_damping;
  double sway_stiffness = 0.0;              ///< [mooring] [N/m] for body.length metres
  std::optional<SectionSimulation> simulation;  ///< simulate

  /// Throws InputError with every problem found in the tables present and, given an analysis,
  /// with what that analysis needs besides (a [body] for motions, [simulation] and [body] for
  /// simulate). The analyses call it themselves.
  void validate(std::optional<SectionAnalysis> analysis = std::nullopt) const;
  /// The 2D solver's options (numerics, environment, reference point).
  [[nodiscard]] bem2d::SolverOptions solver_options() const;
};

/// What `hydrodynamics` computed (`seastrip hydro2d`): coefficients per unit length about the
/// reference point, e^{+i omega t} (docs/conventions.md).
struct SectionHydrodynamicsResult {
  std::string section_source;
  bool symmetric = false;
  int hull_panels = 0;   ///< panels on the stored contour (half for symmetric)
  int lid_panels = 0;    ///< lid panels on the stored contour (0: lid off)
  int coarse_hull_panels = 0;  ///< Richardson's coarse mesh (0: no extrapolation)
  double water_density = 0.0;
  double gravity = 0.0;
  double water_depth = waves::deep_water;  ///< h [m] (infinite: deep water)
  Point2 reference_point;
  double heading_deg = 90.0;
  geometry::SectionProperties properties;
  bem2d::Matrix3 infinite_frequency_added_mass = bem2d::Matrix3::Zero();
  std::vector<double> irregular_frequencies;  ///< estimated, rad/s
  std::vector<double> elevation_points_y;     ///< free-surface points of the elevation output [m]
  std::vector<bem2d::FrequencyResult> results;
  std::vector<std::string> warnings;          ///< physics warnings of the frequencies
};

/// What `motions` computed (`seastrip motions2d`).
struct SectionMotionsResult {
  std::string case_source;
  std::string section_source;
  geometry::SectionProperties properties;
  motions2d::SectionBody body;           ///< per metre
  double body_length = 1.0;              ///< [m] (inputs were for this length)
  double metacentric_height = 0.0;       ///< GM [m]
  motions2d::NaturalFrequencies natural; ///< undamped, with the mooring
  double water_density = 0.0;
  double gravity = 0.0;
  double water_depth = waves::deep_water;  ///< h [m] (infinite: deep water)
  Point2 reference_point;                ///< hydrodynamic reference point
  double heading_deg = 90.0;
  roll::RollDampingModel::Kind roll_damping_model = roll::RollDampingModel::Kind::ikeda;
  std::vector<double> wave_amplitudes;   ///< [m]
  std::vector<double> omegas;            ///< [rad/s]
  /// results[a][f] for wave amplitude a and frequency f (RAO about the reference point).
  std::vector<std::vector<motions2d::MotionResult>> results;
  std::vector<std::string> warnings;
};

/// One row of a section simulation's summary: a mode (or the wave) and its amplitudes.
struct AmplitudeRow {
  std::string quantity;      ///< "zeta", "sway", "heave", "roll"
  std::string unit;          ///< "m" or "rad"
  double positive = 0.0;     ///< regular: mean positive peak; irregular: mean of the highest third of the maxima
  double negative = 0.0;     ///< same for the minima, as a positive number
  double mean = 0.0;
  double standard_deviation = 0.0;
  double first_harmonic = 0.0;        ///< regular: |X| of the first harmonic (0 for irregular)
  double first_harmonic_phase_deg = 0.0;
  double drift_velocity = 0.0;        ///< regular: fitted mean velocity [unit/s]
};

/// Kramers-Kronig quality of one radiation-memory entry (and of its state-space fit).
struct MemoryQuality {
  int k = 0, j = 0;                   ///< modes 0..2 (sway, heave, roll)
  double added_mass_error = 0.0;      ///< relative error of a(omega) rebuilt from K(t)
  double damping_error = 0.0;         ///< relative error of b(omega)
  bool has_state_space = false;
  int state_space_order = 0;
  double state_space_fit_error = 0.0;
  bool state_space_stable = true;
};

/// What `simulate` computed (`seastrip simulate2d`).
struct SectionSimulationResult {
  std::string case_source;
  timedomain::TimeSeries series;
  std::vector<AmplitudeRow> summary;
  bool irregular = false;
  double statistics_from = 0.0;   ///< [s] start of the irregular statistics
  double period = 0.0;            ///< [s] wave period (regular) or peak period
  double time_step = 0.0, duration = 0.0;  ///< [s] as run
  double memory_cutoff = 0.0;     ///< [s] of K(t)
  std::size_t memory_frequencies = 0;
  double memory_highest_frequency = 0.0;  ///< [rad/s]
  double water_depth = waves::deep_water;  ///< h [m] of the memory and the waves (infinite: deep water)
  timedomain::SimulationOptions options;  ///< as run (defaults resolved)
  std::vector<MemoryQuality> memory_quality;
  std::vector<std::string> notes;     ///< e.g. the fitted roll damping
  std::vector<std::string> warnings;
};

/// Added mass, damping and exciting forces of the section at `scenario.omegas` and heading.
[[nodiscard]] SectionHydrodynamicsResult hydrodynamics(const SectionScenario& scenario, const Progress& progress = {});
/// Sway, heave and roll RAOs with the roll damping linearised at the computed amplitude, for
/// every wave amplitude. Throws InputError for an unstable body (GM <= 0).
[[nodiscard]] SectionMotionsResult motions(const SectionScenario& scenario, const Progress& progress = {});
/// Time-domain motions (Cummins equations, radiation memory) in the scenario's waves.
[[nodiscard]] SectionSimulationResult simulate(const SectionScenario& scenario, const Progress& progress = {});

/// The body per metre from the scenario's whole-body values: mass (default the displaced mass),
/// G = (centroid y, z_G or KG - draught), roll inertia about G; appends a warning when the mass
/// is more than 1 % off the displacement. Throws InputError when GM <= 0.
[[nodiscard]] motions2d::SectionBody section_body(const SectionScenario& scenario, const geometry::Section& section,
                                                  std::vector<std::string>& warnings);
/// Ikeda's (or the user's) roll damping per metre from the scenario's whole-body values.
[[nodiscard]] roll::RollDampingModel section_roll_damping(const SectionScenario& scenario);
/// The time-domain simulator's options of a scenario with a [simulation] table and a [body]
/// (roll-damping model and mooring per metre; automatic values left 0 or negative, which the
/// simulator resolves from the waves). SectionScenario::validate(SectionAnalysis::simulation)
/// checks them.
[[nodiscard]] timedomain::SimulationOptions simulation_options(const SectionScenario& scenario);

}  // namespace seastrip::scenario

template <>
struct seastrip::EnumNames<seastrip::scenario::SectionRollDampingModel> {
  using E = scenario::SectionRollDampingModel;
  static constexpr std::array<EnumName<E>, 4> table{{{E::ikeda, "ikeda"},
                                                     {E::ikeda_quadratic, "ikeda-quadratic"},
                                                     {E::linear_quadratic, "linear-quadratic"},
                                                     {E::none, "none"}}};
};
template <>
struct seastrip::EnumNames<seastrip::scenario::SectionSpectrum> {
  using E = scenario::SectionSpectrum;
  static constexpr std::array<EnumName<E>, 2> table{{{E::jonswap, "jonswap"}, {E::pierson_moskowitz, "pierson-moskowitz"}}};
};
