#pragma once
/// \file
/// A ship as a scenario: its hydrostatics and GZ curve (`hydrostatics`, `seastrip
/// hydrostatics`), strip-theory RAOs over speeds, headings and wave frequencies (`raos`,
/// `seastrip rao`), statistics in irregular seas (`sea_statistics`, `seastrip sea`) and its
/// time-domain motions and loads (`prepare_simulation` / `simulate`, `seastrip simulate`). The
/// members are the ship case's tables and keys (docs/user-guide.md, "Ship cases").
///
/// ```cpp
/// seastrip::scenario::ShipScenario s;
/// s.hull.offsets = seastrip::io::read_seaway_hull("s175.seaway");
/// s.loading.draft = 9.5;
/// s.loading.gm = 1.0;
/// s.conditions.froude_numbers = {0.2};
/// s.conditions.headings_deg = {180.0, 90.0};
/// const auto result = seastrip::scenario::raos(s);
/// ```

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/geometry/hull.hpp"
#include "seastrip/hydrodb/database.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/memory/strip_memory.hpp"
#include "seastrip/scenario/common.hpp"
#include "seastrip/strip/hull_pressure.hpp"
#include "seastrip/strip/hydrodynamics_store.hpp"
#include "seastrip/strip/irregular.hpp"
#include "seastrip/strip/loads.hpp"
#include "seastrip/strip/seakeeping.hpp"
#include "seastrip/timedomain/forces/linear_excitation.hpp"
#include "seastrip/timedomain/rigid_body.hpp"
#include "seastrip/timedomain/ship_simulation.hpp"

namespace seastrip::scenario {

/// [hull]: the offsets (read from a file or generated) and the deck they are extended to.
struct ShipHull {
  geometry::HullInput offsets;
  /// [m above base]: stations whose offsets stop lower are extended wall-sided to it.
  std::optional<double> deck_height;
};

/// [loading]: waterline and mass distribution; empty optionals take the documented defaults.
struct ShipLoading {
  double draft = 0.0;                   ///< at midship [m above base]
  double trim = 0.0;                    ///< aft minus forward draft [m]
  std::optional<double> kg;             ///< [m above base]; or
  std::optional<double> gm;             ///< [m]
  std::optional<double> lcg;            ///< [m from midship, + forward]; default LCB
  std::optional<double> mass;           ///< [kg]; default the displacement
  std::optional<double> roll_gyradius;  ///< [m]; default 0.35 B
  std::optional<double> pitch_gyradius; ///< [m]; default 0.25 Lpp
  std::optional<double> yaw_gyradius;   ///< [m]; default 0.25 Lpp
};

/// [conditions] of `raos`: speeds (as Froude numbers or in m/s), headings and wave frequencies.
struct ShipConditions {
  std::vector<double> froude_numbers;      ///< U / sqrt(g Lpp); or
  std::vector<double> speeds;              ///< [m/s]; neither: [0]
  std::vector<double> headings_deg;        ///< 180 = head seas; default [180]
  std::vector<double> omegas;              ///< wave frequencies [rad/s]; or
  std::vector<double> wave_length_ratios;  ///< lambda / Lpp; neither: 40 from 0.3 to 3
};

/// [roll_damping] of a ship (Ikeda's components, docs/theory/roll-damping.md).
struct ShipRollDamping {
  strip::ShipRollDampingModel::Kind model = strip::ShipRollDampingModel::Kind::ikeda;
  double roll_amplitude_deg = 5.0;  ///< linearisation amplitude when not iterating
  double wave_amplitude = 0.0;      ///< > 0: iterate the roll amplitude in waves of this amplitude [m]
  double bilge_keel_breadth = 0.0;  ///< [m]; 0 = none
  double bilge_keel_x_aft = 0.0;    ///< [m from midship]
  double bilge_keel_x_fore = 0.0;
  bool friction = true, eddy = true, lift = true, wave_speed_correction = true;
  double linear = 0.0;              ///< extra linear B44 [N m s/rad]
  double kinematic_viscosity = roll::default_kinematic_viscosity;  ///< [m^2/s]
};

/// [numerics] of the strip method.
struct ShipNumerics {
  int panels = 24;  ///< per half-section
  bool lid = true;
  bool transom_terms = false;
  strip::StripOptions::Excitation excitation = strip::StripOptions::Excitation::haskind;
  bool surge = true;
  double surge_added_mass_fraction = 0.05;
  int frequency_grid = 64;
};

/// One [[sea_states]] entry.
struct ShipSeaState {
  std::string name;
  waves::SeaSpectrum::Kind spectrum = waves::SeaSpectrum::Kind::jonswap;
  double hs = 0.0;                       ///< [m]
  std::optional<double> tp, tz;          ///< [s], one of them
  std::optional<double> gamma;           ///< JONSWAP peak enhancement; default 3.3 (1 otherwise)
  double heading_deg = 180.0;
  double spreading = 0.0;                ///< s of cos^2s; 0 long-crested
  int directions = 15;
  double duration_h = 3.0;               ///< exposure of the extremes [h]
  std::optional<double> froude_number, speed;  ///< default the first speed of [conditions]
};

/// [loads]: vertical shear force and bending moment at cuts.
struct ShipLoads {
  std::vector<strip::LoadCut> cuts;
  /// Mass per length; empty: shaped like the displacement with the loading's mass, LCG and
  /// pitch gyradius (strip::MassDistribution::matching).
  std::optional<strip::MassDistribution> distribution;
};

/// [simulation] of `simulate`; empty optionals are automatic.
struct ShipSimulation {
  std::optional<double> froude_number, speed;  ///< default the first speed of [conditions]
  timedomain::ShipForceModel force_model = timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  timedomain::RadiationEngine engine = timedomain::RadiationEngine::convolution;
  timedomain::Integrator integrator = timedomain::Integrator::abm4;
  bool diffraction_elevation = false;
  double duration = 0.0;                 ///< [s], required
  std::optional<double> time_step;       ///< [s]; default T_e / 100 of the wave or spectral peak
  std::optional<double> ramp_time;       ///< [s]; default 3 (regular) or 5 (irregular) encounter periods
  double initial_roll_deg = 0.0;
  std::optional<bool> course_keeping;    ///< yaw spring and damper; default on when U > 0
  WaveKind wave = WaveKind::regular;
  double wave_amplitude = 0.0;           ///< regular [m]
  std::optional<double> wave_omega, wave_length_ratio;  ///< regular: one of them
  double heading_deg = 180.0;            ///< regular
  std::string sea_state;                 ///< irregular: name of a [[sea_states]] entry
  int components = 100;                  ///< irregular: per direction
  long seed = 1;
  int memory_frequencies = 200;          ///< BEM frequencies per section for the memory
  std::optional<double> memory_window;   ///< [s]; default 25 sqrt(Lpp / g)
};

/// [body]: the mass properties of a body given by a hydrodynamic database alone (no hull).
struct ShipBody {
  double mass = 0.0;                                     ///< [kg]
  strip::Vector3 centre_of_gravity = strip::Vector3::Zero();  ///< G [m] from the origin O (the database's reference point)
  std::optional<strip::Vector3> radii_of_gyration;       ///< k_xx, k_yy, k_zz about G [m]; or
  std::optional<Eigen::Matrix3d> inertia;                ///< inertia tensor about G [kg m^2]
  /// Reference length [m] for lambda / L and Froude numbers; default the database's (WAMIT ulen),
  /// else 1 m.
  std::optional<double> length;
  /// The 6x6 rigid-body mass matrix about O (Fossen 2011, eq. 3.44 with r_G from O and the
  /// inertia tensor moved from G to O by the parallel-axis theorem).
  [[nodiscard]] strip::Matrix6 mass_matrix() const;
};

/// [hydrodynamics]: a hydrodynamic database (a 3D panel code's, or seastrip's own export) in
/// place of the strips, at zero speed.
struct ShipHydrodynamics {
  /// The file as the case gives it: NAME.1 (WAMIT; NAME.3, .3fk, .3sc and .hst are read when
  /// present) or NAME.nc (Capytaine's or seastrip's netCDF).
  std::string database;
  double wamit_ulen = 1.0;  ///< ulen [m] the WAMIT files were made non-dimensional with
  /// The database read from `database` (io::read_hydrodynamic_database, which the case reader
  /// calls); a program may also fill it directly.
  std::shared_ptr<const hydrodb::HydrodynamicDatabase> data;
};

/// The analysis a ship scenario is checked for.
enum class ShipAnalysis { hydrostatics, raos, sea_statistics, simulation };

struct ShipScenario {
  std::string source = "ship scenario";  ///< names the scenario in messages (the case file)
  ShipHull hull;
  ShipLoading loading;
  Environment environment;
  ShipConditions conditions;
  ShipRollDamping roll_damping;
  ShipNumerics numerics;
  std::vector<strip::MotionPoint> points;   ///< [[points]]: vertical motion, acceleration, relative motion
  /// [[pressure_points]]: hull points for pressure transfer functions (strip theory only).
  std::vector<strip::PressurePoint> pressure_points;
  strip::ExternalTerms external;            ///< [external] 6x6 damping and stiffness about O
  std::vector<ShipSeaState> sea_states;
  std::optional<ShipLoads> loads;
  std::optional<ShipSimulation> simulation;
  std::optional<ShipHydrodynamics> hydrodynamics;  ///< a database instead of the strips
  std::optional<ShipBody> body;                    ///< mass properties without a hull

  /// True when the case has hull offsets (a database case may have none).
  [[nodiscard]] bool has_hull() const { return !hull.offsets.stations.empty(); }
  /// The database of [hydrodynamics], or null for strip theory.
  [[nodiscard]] const hydrodb::HydrodynamicDatabase* database() const {
    return hydrodynamics ? hydrodynamics->data.get() : nullptr;
  }
  /// Lpp of the hull, else [body] length, else the database's reference length, else 1 m.
  [[nodiscard]] double reference_length() const;

  /// Throws InputError with every problem found in the tables present (the hull offsets, the
  /// loading against the hull, ...) and, given an analysis, with what that analysis needs besides
  /// ([[sea_states]] for sea statistics, [simulation] for simulate). The analyses call it.
  void validate(std::optional<ShipAnalysis> analysis = std::nullopt) const;

  /// The validated hull with the deck extension applied.
  [[nodiscard]] geometry::Hull built_hull() const;
  [[nodiscard]] strip::StripOptions strip_options() const;
  [[nodiscard]] strip::ShipRollDampingModel roll_damping_model() const;
  [[nodiscard]] strip::RollLinearisation roll_linearisation() const;
  /// Ship speeds of [conditions] [m/s] (default [0]) and headings (default [180], with a
  /// database its headings).
  [[nodiscard]] std::vector<double> speeds() const;
  [[nodiscard]] std::vector<double> headings_deg() const;
  /// Sorted wave frequencies of [conditions] [rad/s] (default 40 wave lengths from 0.3 to 3 Lpp;
  /// with a database its frequencies).
  [[nodiscard]] std::vector<double> wave_frequencies() const;
  /// The sea states as the strip module takes them (Tp from Tz, speeds from Froude numbers).
  [[nodiscard]] std::vector<strip::SeaState> strip_sea_states() const;
};

/// Bytes a ship simulation stores per time step (record, history, loads), for the run-size limit.
[[nodiscard]] double ship_bytes_per_step(const ShipScenario& scenario);

/// The ship model of a scenario: hydrostatics with the KG given or from GM, and (on request) the
/// strip-theory model with the loading's mass properties.
struct PreparedShip {
  std::optional<strip::ShipModel> model;  ///< only when asked for (hydrostatics alone need none)
  geometry::Hydrostatics hydrostatics;
  double kg = 0.0;  ///< [m] above the keel, given or from GM
};
/// Validates the hull and loading, then builds the hydrostatics and (with `build_model`) the ship.
[[nodiscard]] PreparedShip prepare_ship(const ShipScenario& scenario, bool build_model = true);

/// What `hydrostatics` computed (`seastrip hydrostatics`).
struct ShipHydrostaticsResult {
  PreparedShip ship;
  std::vector<geometry::RightingArm> righting_arms;  ///< free trim and sinkage, deck watertight
};
/// Hydrostatics and the GZ curve at `heels_deg` (default 0 to 80 deg in steps of 5).
[[nodiscard]] ShipHydrostaticsResult hydrostatics(const ShipScenario& scenario, std::vector<double> heels_deg = {});

/// What `raos` computed (`seastrip rao`).
struct ShipRaoResult {
  std::string case_source;
  std::string hull_title;
  double length = 0.0;
  double gravity = default_gravity;
  double water_density = default_water_density;
  double water_depth = waves::deep_water;  ///< h [m] (infinite: deep water)
  PreparedShip ship;
  strip::MassProperties mass;
  std::vector<double> speeds, headings_deg, omegas;
  std::vector<strip::MotionPoint> points;
  std::vector<strip::ConditionResult> results;  ///< index (speed * n_heading + heading) * n_omega + omega
  std::vector<strip::LoadCut> load_cuts;         ///< empty without [loads]
  std::vector<strip::VerticalLoadResponse> loads;  ///< per result, when load_cuts is not empty
  /// Per result (strip theory; empty from a database): the added resistance R_aw [N per m^2 of
  /// wave amplitude], Gerritsma & Beukelman's radiated energy plus the short-wave reflection at
  /// the bow (its part given apart), and sigma_aw = R_aw / (rho g B^2 / L)
  /// (strip/added_resistance.hpp).
  std::vector<double> added_resistance, added_resistance_reflection, added_resistance_coefficient;
  /// Per result (strip theory): the short-wave reflection's transverse drift force [N/m^2] and yaw
  /// drift moment about O [N m/m^2] (strip::short_wave_drift).
  std::vector<double> drift_sway_reflection, drift_yaw_reflection;
  /// Per result: zero speed in beam seas (90 or 270 deg), the sum of the sections' 2D far-field
  /// drift forces (motions included) [N/m^2] and its yaw moment about O [N m/m^2]
  /// (strip::beam_sea_drift); NaN for other conditions; empty from a database.
  std::vector<double> drift_sway_beam_sea, drift_yaw_beam_sea;
  /// [[pressure_points]] and where they lie on the stations (strip/hull_pressure.hpp).
  std::vector<strip::PressurePoint> pressure_points;
  std::vector<strip::PressurePointLocation> pressure_locations;
  /// Per result: the pressures at the points and (RaoOptions::hull_panel_pressures) at every hull
  /// panel of every station [Pa per m of wave amplitude]; empty without either.
  std::vector<strip::ConditionPressures> pressures;
  /// The equations' rigid-body mass matrix and linear restoring about O.
  strip::Matrix6 mass_matrix = strip::Matrix6::Zero(), restoring = strip::Matrix6::Zero();
  /// A(infinity) about O (strip theory: the sections' limit with the surge model's added mass).
  std::optional<strip::Matrix6> infinite_added_mass;
  /// Where the hydrodynamics came from: "strip theory (Salvesen-Tuck-Faltinsen)" or the database.
  std::string hydrodynamics_source;
  std::string options_summary;
  std::vector<std::string> warnings;
  /// The condition index (speed, heading, omega).
  [[nodiscard]] std::size_t index(std::size_t speed, std::size_t heading, std::size_t omega) const {
    return (speed * headings_deg.size() + heading) * omegas.size() + omega;
  }
};
/// What `raos` computes besides the RAOs, loads and added resistance.
struct RaoOptions {
  /// The pressure transfer functions at every hull panel of every station (ShipRaoResult::pressures;
  /// strip theory only): costs one more solve of the sections.
  bool hull_panel_pressures = false;
  /// Keeps the strip hydrodynamics between runs (strip/hydrodynamics_store.hpp; `--cache DIR`):
  /// a case solved before with the same hull, loading, options and conditions reads them from it.
  /// Null: solved every time.
  std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store;
};
/// RAOs of every speed x heading x wave frequency of [conditions], loads at the [loads] cuts, the
/// pressures at the [[pressure_points]] (and with `options` at every panel).
/// With [hydrodynamics] the equations take A, B and X from the database (interpolated linearly
/// between its frequencies and headings; outside them an input error), the mass from [loading]
/// with a hull or from [body], the restoring from the hull or the database's, and the viscous roll
/// damping from Ikeda with a hull (else roll_damping.linear only); headings and frequencies
/// default to the database's.
[[nodiscard]] ShipRaoResult raos(const ShipScenario& scenario, const Progress& progress = {}, const RaoOptions& options = {});
/// The [hydrodynamics] branch of `raos` (called by it).
[[nodiscard]] ShipRaoResult database_raos(const ShipScenario& scenario);
/// The equations of motion of a database case: mass from [loading] (with the hull's model in
/// `ship`) or [body] or the database's inertia matrix; restoring from the hull or the database;
/// Ikeda's roll damping with a hull, else the user's linear B44. Warnings are appended.
[[nodiscard]] strip::MotionEquations database_motion_equations(const ShipScenario& scenario, const PreparedShip* ship,
                                                               std::vector<std::string>& warnings);

/// What `sea_statistics` computed (`seastrip sea`).
struct SeaStatisticsResult {
  PreparedShip ship;
  std::vector<double> omegas;  ///< the wave-frequency grid [rad/s]
  std::vector<strip::SeaStateResult> results;
  std::vector<std::string> warnings;
};
/// What `sea_statistics` may reuse.
struct SeaStatisticsOptions {
  /// As RaoOptions::hydrodynamics_store. The frequency grid follows the sea states' peak periods,
  /// so their heights and spectrum shapes may change and the hydrodynamics still be read.
  std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store;
};
/// Spectral statistics of every [[sea_states]] entry, on 100 wave frequencies from 0.3 to 5 times
/// the lowest and highest spectral peak frequency.
[[nodiscard]] SeaStatisticsResult sea_statistics(const ShipScenario& scenario, const Progress& progress = {},
                                                 const SeaStatisticsOptions& options = {});

/// A simulation ready to run: the ship, the waves, the sections' radiation memory, the options
/// with the defaults resolved (time step T_e/100, ramp, Ikeda roll damping as B1 + B2 |phi'|,
/// course keeping at speed) and the load model. Building the memory is the expensive part.
struct PreparedShipSimulation {
  std::string case_source;
  PreparedShip ship;
  std::vector<timedomain::ShipWave> waves;
  timedomain::ShipSimulationOptions options;
  std::unique_ptr<memory::StripMemory> memory;
  std::optional<strip::VerticalLoadModel> loads;
  std::vector<strip::LoadCut> load_cuts;
  WaveKind wave = WaveKind::regular;
  double speed = 0.0;                  ///< [m/s]
  double representative_period = 0.0;  ///< encounter period of the wave or of the spectral peak [s]
  double exposure = 0.0;               ///< [s] for the extreme-value estimates (0: regular wave)
  std::string wave_description;
  std::string description;             ///< speed, waves, models, time step, memory, roll damping
  std::string memory_quality;          ///< how well the memory reproduces its frequency-domain data
  std::vector<std::string> warnings;   ///< found while preparing (components outside a database, ...)
  /// With [hydrodynamics]: the simulator composed on the database (`memory` is then empty), and
  /// its excitation (the waves the record shows).
  std::shared_ptr<const timedomain::RigidBodySimulator> rigid_body;
  std::shared_ptr<const timedomain::LinearExcitation> excitation;
  /// Keeps the components' exciting forces between runs (`simulate --cache DIR`; strip theory
  /// only); null: simulate solves them.
  std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store;
};
/// The simulation of a case: strip theory, or with [hydrodynamics] the database's (zero speed):
/// K(t) and A(inf) from the database (memory/database_memory.hpp), the excitation interpolated
/// at each component (components outside the database's frequencies get none, with a warning
/// giving their share of the wave variance), linear restoring from the hull or the database, or
/// with a hull the non-linear hydrostatics and Froude-Krylov force over the exact wetted hull,
/// Ikeda's roll damping with a hull (else roll_damping.linear).
/// `sections` (optional) shares the sections' radiation data with other simulations of the same
/// hull and numerics (a sweep's cases): each section is then solved once.
[[nodiscard]] PreparedShipSimulation prepare_simulation(const ShipScenario& scenario, const Progress& progress = {},
                                                        std::shared_ptr<memory::SectionRadiationCache> sections = nullptr);
/// The [hydrodynamics] branch of prepare_simulation (called by it).
[[nodiscard]] PreparedShipSimulation prepare_database_simulation(const ShipScenario& scenario, const Progress& progress = {});

/// What `simulate` computed: the record, still-water loads and statistics.
struct ShipSimulationResult {
  std::string case_source;
  std::string description;
  timedomain::ShipTimeSeries series;
  std::vector<strip::LoadCut> load_cuts;
  struct Row {
    std::string quantity, unit;
    timedomain::PeakStatistics statistics;
  };
  std::vector<Row> summary;
  double statistics_from = 0.0;  ///< [s]: regular waves the last ten encounter periods, irregular after the ramp
  double exposure = 0.0;         ///< [s] of the extremes (0: regular wave, extremes = largest peaks)
  WaveKind wave = WaveKind::regular;
  std::vector<std::string> warnings;  ///< of the preparation and the run (deck under water, ...)
};
/// Runs a prepared simulation (may be called more than once).
[[nodiscard]] ShipSimulationResult simulate(const PreparedShipSimulation& prepared, const Progress& progress = {});
/// prepare_simulation and simulate.
[[nodiscard]] ShipSimulationResult simulate(const ShipScenario& scenario, const Progress& progress = {},
                                            std::shared_ptr<memory::SectionRadiationCache> sections = nullptr);

/// Statistics of the six motions and every load record after `start` [s].
[[nodiscard]] std::vector<ShipSimulationResult::Row> ship_simulation_summary(const timedomain::ShipTimeSeries& series,
                                                                             const std::vector<strip::LoadCut>& cuts,
                                                                             double start, double exposure);

}  // namespace seastrip::scenario
