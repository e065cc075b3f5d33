#pragma once
/// \file
/// A sweep: a ship over every sea state of a scatter diagram x headings x speeds (x seeds in the
/// time domain), its short-term statistics per case, the long-term exceedance of each response
/// and the operability against criteria (`seastrip sweep`, docs/sweep.md).
///
/// Short term: in the frequency domain the response of case i is Gaussian with variance m0_i
/// and up-crossing rate nu_i = sqrt(m2_i / m0_i) / (2 pi) (strip::ResponseStatistics), its peaks
/// Rayleigh; in the time domain (non-linear simulations) a two-parameter Weibull is fitted to the
/// positive and to the negative peaks of each record (sagging and hogging apart). Long term
/// (Nordenstrom 1973; DNV-RP-C205 3.6.4; Faltinsen 1990 ch. 2): the probability that a response
/// peak exceeds x,
///
///   Q(x) = sum_i p_i nu_i Q_i(x) / sum_i p_i nu_i,
///
/// p_i the case's probability (scatter cell x heading x speed, seeds sharing it), Q_i its
/// short-term peak exceedance; the level at a probability per cycle q solves Q(x) = q, at a
/// return period R years q = 1 / (R 365.25 86400 sum_i p_i nu_i). Operability: the probability
/// of the sea states in which every criterion holds, per heading and speed.
///
/// Execution: the work units (frequency domain: one per speed and period class, all its sea
/// states and headings, on the hydrodynamics of its speed computed once per process and shared;
/// time domain: one per case) run on a thread pool, or on MPI ranks (`mpirun -np N seastrip
/// sweep ...`, rank 0 handing out the units on request), their results kept in a `SweepStore`
/// as they finish; a restarted sweep takes the units the store has. Each case's seed follows from the sweep seed
/// and the case key alone, so the table is the same whatever the rank count or order.

#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/scenario/ship.hpp"

namespace seastrip::scenario {

/// Which period a scatter diagram's columns give.
enum class ScatterPeriod { peak, zero_crossing, mean };  ///< Tp, Tz, T1 = m0 / m1

/// Hs x period cells with their probabilities (sum 1), row-major in Hs.
struct ScatterDiagram {
  std::string source;                   ///< the file (or model) for messages and outputs
  ScatterPeriod period = ScatterPeriod::zero_crossing;
  std::vector<double> hs;               ///< class centres [m], ascending
  std::vector<double> periods;          ///< class centres [s], ascending
  std::vector<double> probability;      ///< [hs * periods.size() + period]
  [[nodiscard]] double at(std::size_t h, std::size_t t) const { return probability[h * periods.size() + t]; }
};

/// The parametric joint model of DNV-RP-C205 (2010) 3.6.3: Hs three-parameter Weibull
/// F(h) = 1 - exp(-((h - gamma) / alpha)^beta), Tp given Hs lognormal with mean of ln Tp
/// mu = a0 + a1 h^a2 and standard deviation sigma = b0 + b1 exp(b2 h), discretised on the given
/// class centres (cell probabilities by the midpoints between centres).
struct JointWaveModel {
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, b0 = 0.0, b1 = 0.0, b2 = 0.0;
  std::vector<double> hs, periods;  ///< class centres [m], [s] (Tp)
  [[nodiscard]] ScatterDiagram discretised() const;
  void validate(IssueList& issues, const std::string& source) const;
};

enum class SweepMode { frequency_domain, time_domain };

/// A criterion of operability: the response's statistic must stay at or below `limit`.
struct OperabilityCriterion {
  enum class Statistic { rms, significant, exceedance_probability };
  std::string response;   ///< a response name of `seastrip sea` ("roll", "bow_vertical_acceleration", ...)
  Statistic statistic = Statistic::rms;
  double limit = 0.0;     ///< [response unit], or a probability per cycle
  double threshold = 0.0; ///< exceedance_probability: the level whose exceedance counts (slamming: the draught at the point) [unit]
};

/// [sweep] of a ship case.
struct SweepSpec {
  SweepMode mode = SweepMode::frequency_domain;
  ScatterDiagram scatter;
  std::vector<double> headings_deg{180.0};
  std::vector<double> heading_probabilities;  ///< empty: uniform
  std::vector<double> froude_numbers;         ///< or speeds; neither: [conditions]' first speed
  std::vector<double> speeds;                 ///< [m/s]
  waves::SeaSpectrum::Kind spectrum = waves::SeaSpectrum::Kind::jonswap;
  std::optional<double> gamma;                ///< default 3.3 (JONSWAP)
  double spreading = 0.0;                     ///< s of cos^2s
  int directions = 15;
  double minimum_probability = 0.0;           ///< cells below it are left out (their share reported)
  // Time domain.
  int seeds = 1;                              ///< simulations per sea state, heading and speed
  double duration = 3.0 * 3600.0;             ///< simulated time per case [s]
  long seed = 1;                              ///< the sweep seed the cases' seeds derive from
  /// The simulations' models (as in [simulation]); time step T_p,e / 100, ramp 5 periods.
  timedomain::ShipForceModel force_model = timedomain::ShipForceModel::nonlinear_hydrostatics_fk;
  timedomain::RadiationEngine engine = timedomain::RadiationEngine::convolution;
  timedomain::Integrator integrator = timedomain::Integrator::abm4;
  int components = 100;                       ///< wave components per direction
  // Results.
  std::vector<std::string> long_term;         ///< responses for the long-term levels; empty: all
  std::vector<double> exceedance_probabilities{1e-8};  ///< per cycle
  std::vector<double> return_periods_years{20.0};
  std::vector<OperabilityCriterion> criteria;
  void validate(IssueList& issues, const std::string& source) const;
};

/// One case: indices into the speeds, headings, Hs and period classes, and the seed number.
struct SweepCaseKey {
  std::size_t speed = 0, heading = 0, hs = 0, period = 0, seed = 0;
  auto operator<=>(const SweepCaseKey&) const = default;
};

/// The short-term statistics of one response in one case.
struct SweepResponse {
  std::string quantity, unit;
  double sigma = 0.0;             ///< standard deviation (frequency domain: sqrt(m0)) [unit]
  double upcrossing_rate = 0.0;   ///< zero up-crossings per second [1/s]
  double mean = 0.0;              ///< time domain: the record's mean [unit]
  /// Time domain: Weibull fits P(peak > x) = exp(-(x / scale)^shape) of the positive peaks above
  /// the mean and of the magnitudes of the negative ones (hogging, trough), and their extremes.
  double positive_scale = 0.0, positive_shape = 2.0, negative_scale = 0.0, negative_shape = 2.0;
  double maximum = 0.0, minimum = 0.0;
  std::vector<double> positive_peaks, negative_peaks;  ///< time domain, for the empirical distribution (sorted once assembled)
};

/// The mean second-order wave loads of a sea state, as `seastrip sea` gives them
/// (strip::SeaStateResult): the added resistance (Gerritsma & Beukelman's radiated energy plus
/// the short-wave reflection, strip/added_resistance.hpp) [N], and the reflection's mean
/// transverse drift force [N] and yaw drift moment about O [N m].
struct SweepMeanLoads {
  double added_resistance = 0.0;
  double drift_force_y_reflection = 0.0;
  double drift_moment_z_reflection = 0.0;
};

struct SweepCaseResult {
  SweepCaseKey key;
  double hs = 0.0, period = 0.0, peak_period = 0.0, heading_deg = 0.0, speed = 0.0;
  double probability = 0.0;  ///< of the case (cell x heading x speed / seeds)
  std::uint64_t seed = 0;    ///< time domain: the simulation's seed
  std::vector<SweepResponse> responses;
  std::optional<SweepMeanLoads> mean_loads;  ///< frequency domain only
};

/// A work unit and the cases it computes.
struct SweepUnit {
  std::string name;                 ///< unique, file-name safe ("U0_T3", "U0_H1_Hs2_T3_S0")
  std::vector<SweepCaseKey> cases;
};

/// The sweep of a ship scenario with a [sweep] table: its speeds, cases, units.
struct SweepPlan {
  std::vector<double> speeds;       ///< [m/s]
  std::vector<double> heading_probabilities;
  std::vector<SweepUnit> units;
  double left_out_probability = 0.0;  ///< of the cells below minimum_probability
  /// Frequency domain: the one wave-frequency grid every sea state is evaluated on [rad/s],
  /// geometric (steps of at most 2 %, at least 100 frequencies) from 0.3 times the lowest to 5
  /// times the highest spectral peak frequency of the cases, so that each sea state has at least
  /// the resolution of `seastrip sea`'s own grid (100 frequencies over 0.3-5 omega_p) near and
  /// below its peak.
  std::vector<double> wave_frequencies;
};
[[nodiscard]] SweepPlan plan_sweep(const ShipScenario& scenario, const SweepSpec& spec);

/// Tp [s] of a scatter period class (Tp, Tz or T1) for the sweep's spectrum shape.
[[nodiscard]] double sweep_peak_period(const SweepSpec& spec, double period);

/// What the units of one process share, each part built by the first unit that needs it while
/// the others wait (thread-safe): the ship model; per speed, the hydrodynamics of every heading
/// and spreading direction on the plan's wave-frequency grid (frequency domain: the hull's
/// sections are solved once per speed, whatever the sea states); the sections' radiation data
/// (time domain: solved once, whatever the speeds, sea states and seeds). One per scenario,
/// spec and plan.
class SweepShared {
 public:
  /// `threads`: the OpenMP threads a shared computation may take while the units needing it
  /// wait (0: the calling thread's setting).
  /// `hydrodynamics_store` and `radiation_store` as in SweepExecution (null: none).
  explicit SweepShared(int threads = 0, std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store = nullptr,
                       std::shared_ptr<memory::SectionRadiationStore> radiation_store = nullptr)
      : threads_(threads),
        hydrodynamics_store_(std::move(hydrodynamics_store)),
        sections_(std::make_shared<memory::SectionRadiationCache>(std::move(radiation_store))) {}
  [[nodiscard]] const strip::ShipModel& ship(const ShipScenario& scenario);
  [[nodiscard]] const strip::SeaHydrodynamics& hydrodynamics(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                                             std::size_t speed);
  [[nodiscard]] const std::shared_ptr<memory::SectionRadiationCache>& sections() const { return sections_; }

 private:
  int threads_;
  std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store_;
  std::mutex mutex_;
  std::shared_future<std::shared_ptr<const PreparedShip>> ship_;
  std::map<std::size_t, std::shared_future<std::shared_ptr<const strip::SeaHydrodynamics>>> speeds_;
  std::shared_ptr<memory::SectionRadiationCache> sections_;
};

/// Computes one unit (thread-safe). `shared` holds what the units of a process share (run_sweep
/// passes one per process); null: the unit builds its own.
[[nodiscard]] std::vector<SweepCaseResult> run_sweep_unit(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                                          const SweepUnit& unit, SweepShared* shared = nullptr);

/// Maximum-likelihood two-parameter Weibull P(peak > x) = exp(-(x / scale)^shape) of the positive
/// peaks (others left out): shape from sum x^k ln x / sum x^k - 1/k = mean ln x (Newton), scale
/// = (mean x^k)^(1/k). Fewer than 3 peaks: the largest as scale, shape 2 (Rayleigh).
[[nodiscard]] std::pair<double, double> fit_weibull(std::vector<double> peaks);

/// The seed of a case: SplitMix64 of the sweep seed and the key's indices, the same on every
/// platform and whatever the order the cases run in.
[[nodiscard]] std::uint64_t sweep_case_seed(long sweep_seed, const SweepCaseKey& key);

/// Where finished units are kept, so that a restarted sweep skips them (io::DirectorySweepStore
/// writes one file per unit atomically). Called from one thread at a time.
class SweepStore {
 public:
  virtual ~SweepStore() = default;
  [[nodiscard]] virtual std::optional<std::vector<SweepCaseResult>> load(const SweepUnit& unit) const = 0;
  virtual void save(const SweepUnit& unit, const std::vector<SweepCaseResult>& results) = 0;
};

/// The text form of a unit's results (the store's files, the MPI transfers): one line per case,
/// response and peak list, every double in its shortest exact decimal form, so results read back
/// bit for bit. parse throws InputError naming `source` and the line on a malformed text.
[[nodiscard]] std::string serialize_sweep_results(const std::vector<SweepCaseResult>& results);
[[nodiscard]] std::vector<SweepCaseResult> parse_sweep_results(const std::string& text, const std::string& source);

/// Long-term level of a response at a probability per cycle or a return period.
struct LongTermLevel {
  std::string quantity, unit, branch;  ///< branch: "amplitude" (Rayleigh, frequency domain), "positive", "negative"
  std::string basis;                   ///< "rayleigh", "weibull" or "empirical"
  double probability = 0.0;            ///< per cycle
  double return_period_years = 0.0;    ///< 0 when given as a probability
  double level = 0.0;                  ///< [unit]; NaN when the data cannot reach the probability
};

/// The long-term exceedance curve Q(x) of a response: 41 levels from 0 to 1.25 times its level
/// at the smallest probability asked for.
struct LongTermCurve {
  std::string quantity, unit, branch, basis;
  std::vector<double> level, probability;  ///< [unit], per cycle
};

/// Operability of one heading and speed: the probability of the sea states where every
/// criterion holds (of the cells the sweep took).
struct Operability {
  double heading_deg = 0.0, speed = 0.0;
  double operable = 0.0;                ///< [0, 1]
  std::vector<double> criterion_failed;  ///< per criterion: the probability it fails
};

/// The mean loads of one heading and speed over the scatter diagram (frequency domain): each
/// load's expected value sum_i p_i L_i / sum_i p_i over the cells taken (p_i the cell's
/// probability): the mean added resistance a ship meets in its long-term service at that heading
/// and speed, for its sea margin.
struct ExpectedMeanLoads {
  double heading_deg = 0.0, speed = 0.0;
  SweepMeanLoads expected;
  double probability = 0.0;  ///< of the cells taken (1 less the left-out share)
};

struct SweepResult {
  std::string case_source;
  SweepMode mode = SweepMode::frequency_domain;
  SweepPlan plan;
  std::vector<SweepCaseResult> cases;  ///< ordered by key
  std::vector<LongTermLevel> long_term;
  std::vector<LongTermCurve> exceedance_curves;
  std::vector<Operability> operability;
  std::vector<ExpectedMeanLoads> expected_mean_loads;  ///< per speed and heading (frequency domain)
  std::size_t units_computed = 0, units_reused = 0;
  std::vector<std::string> warnings;
};

/// P(peak > x) over the sweep for one response and branch ("amplitude", "positive",
/// "negative"), the fitted short-term distributions or (empirical = true) the recorded peaks,
/// which must then be sorted ascending (assemble_sweep sorts them).
[[nodiscard]] double long_term_exceedance(const std::vector<SweepCaseResult>& cases, const std::string& quantity,
                                          const std::string& branch, double x, bool empirical = false);

/// How the units run: threads on this process, or MPI ranks.
struct SweepExecution {
  int threads = 0;  ///< 0: the hardware's (1 per rank under MPI)
  bool mpi = false; ///< distribute over the ranks of MPI_COMM_WORLD (built with MPI only)
  /// Where the hydrodynamics of each speed (frequency domain) and the sections' radiation data
  /// (time domain) are kept between runs (`seastrip sweep`: DIR/hydrodynamics unless --cache or
  /// --no-cache), so that a restarted sweep, or another sweep of the same ship given the same
  /// directory (another scatter diagram, spectrum or set of seeds), solves no section solved
  /// before; null: computed once per process.
  std::shared_ptr<strip::HydrodynamicsStore> hydrodynamics_store;
  std::shared_ptr<memory::SectionRadiationStore> radiation_store;
};

/// Plans, runs the units the store lacks, and assembles the results. Progress reports the units
/// computed of those to compute (stage "sweep"), from the calling thread. Under MPI every rank calls it; the
/// result is complete on every rank (rank 0 writes the files).
[[nodiscard]] SweepResult run_sweep(const ShipScenario& scenario, const SweepSpec& spec, SweepStore& store,
                                    const SweepExecution& execution = {}, const Progress& progress = {});

/// The long-term levels and operability of finished cases (run_sweep calls it).
void assemble_sweep(const SweepSpec& spec, SweepResult& result);

/// True when seastrip was built with MPI (CMake found it).
[[nodiscard]] bool sweep_has_mpi();
/// Initialises MPI (once; finalised at exit) so that the rank is known before run_sweep; a
/// no-op without MPI.
void sweep_initialise_mpi();
/// This process's MPI rank and the rank count (0 and 1 without MPI or outside mpirun).
[[nodiscard]] std::pair<int, int> sweep_mpi_rank();

}  // namespace seastrip::scenario

template <>
struct seastrip::EnumNames<seastrip::scenario::ScatterPeriod> {
  using E = scenario::ScatterPeriod;
  static constexpr std::array<EnumName<E>, 3> table{{{E::peak, "tp"}, {E::zero_crossing, "tz"}, {E::mean, "t1"}}};
};
template <>
struct seastrip::EnumNames<seastrip::scenario::SweepMode> {
  using E = scenario::SweepMode;
  static constexpr std::array<EnumName<E>, 2> table{{{E::frequency_domain, "frequency-domain"}, {E::time_domain, "time-domain"}}};
};
template <>
struct seastrip::EnumNames<seastrip::scenario::OperabilityCriterion::Statistic> {
  using E = scenario::OperabilityCriterion::Statistic;
  static constexpr std::array<EnumName<E>, 3> table{
      {{E::rms, "rms"}, {E::significant, "significant"}, {E::exceedance_probability, "exceedance_probability"}}};
};
