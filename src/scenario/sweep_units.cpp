// One work unit of a sweep: the frequency domain's spectral statistics of every sea state and
// heading of a period class at one speed (one hydrodynamic pass), or one time-domain simulation.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seastrip/scenario/sweep.hpp"
#include "ship_simulation_setup.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace seastrip::scenario {
namespace {

SweepCaseResult describe(const SweepSpec& spec, const SweepPlan& plan, const SweepCaseKey& key) {
  SweepCaseResult c;
  c.key = key;
  c.hs = spec.scatter.hs[key.hs];
  c.period = spec.scatter.periods[key.period];
  c.peak_period = sweep_peak_period(spec, c.period);
  c.heading_deg = spec.headings_deg[key.heading];
  c.speed = plan.speeds[key.speed];
  const double seeds = spec.mode == SweepMode::time_domain ? spec.seeds : 1.0;
  c.probability = spec.scatter.at(key.hs, key.period) * plan.heading_probabilities[key.heading] / (static_cast<double>(plan.speeds.size()) * seeds);
  if (spec.mode == SweepMode::time_domain) c.seed = sweep_case_seed(spec.seed, key);
  return c;
}

ShipSeaState sea_state_of(const SweepSpec& spec, const SweepCaseResult& c) {
  ShipSeaState sea;
  sea.name = fmt::format("Hs {:g} m, T {:g} s, heading {:g} deg", c.hs, c.period, c.heading_deg);
  sea.spectrum = spec.spectrum;
  sea.hs = c.hs;
  sea.tp = c.peak_period;
  sea.gamma = spec.gamma;
  sea.heading_deg = c.heading_deg;
  sea.spreading = spec.spreading;
  sea.directions = spec.directions;
  sea.duration_h = spec.duration / 3600.0;
  sea.speed = c.speed;
  return sea;
}

// The cases of a frequency-domain unit as the sea states of a scenario `s`.
ShipScenario unit_scenario(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan, const SweepUnit& unit,
                           std::vector<SweepCaseResult>& cases) {
  ShipScenario s = scenario;
  s.sea_states.clear();
  s.simulation.reset();
  for (const auto& key : unit.cases) {
    cases.push_back(describe(spec, plan, key));
    s.sea_states.push_back(sea_state_of(spec, cases.back()));
  }
  return s;
}

std::vector<SweepCaseResult> frequency_domain_unit(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                                   const SweepUnit& unit, SweepShared& shared) {
  std::vector<SweepCaseResult> cases;
  std::vector<strip::SeaStateResult> statistics;
  try {
    const ShipScenario s = unit_scenario(scenario, spec, plan, unit, cases);
    s.validate(ShipAnalysis::sea_statistics);
    const auto& ship = shared.ship(scenario);
    // A sea whose spectral peak the stations cannot resolve is refused, as by `seastrip sea`.
    detail::refuse_unresolved(scenario, "sweep.scatter", cases.front().period,
                              detail::peak_encounter_frequency(scenario, cases.front().peak_period, cases.front().speed),
                              detail::highest_resolved_frequency(ship));
    statistics = strip::evaluate_sea_states(ship, s.strip_sea_states(), shared.hydrodynamics(scenario, spec, plan, unit.cases.front().speed),
                                            s.roll_damping_model(), s.external, s.points,
                                            /*beam_sea_drift=*/false);  // not reported; it would solve the sections per sea state
  } catch (const InputError& e) {
    throw InputError({{scenario.source, 0, "sweep.scatter", fmt::format("T = {:g} s", cases.front().period),
                       fmt::format("the period class cannot be evaluated ({})", e.issues().front().to_string())}});
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    for (const auto& r : statistics[i].responses) {
      SweepResponse out;
      out.quantity = r.quantity;
      out.unit = r.unit;
      out.sigma = std::sqrt(r.m0);
      out.upcrossing_rate = r.m0 > 0.0 ? std::sqrt(r.m2 / r.m0) / (2.0 * pi) : 0.0;
      cases[i].responses.push_back(std::move(out));
    }
    cases[i].mean_loads = SweepMeanLoads{statistics[i].mean_added_resistance, statistics[i].mean_drift_sway_reflection,
                                         statistics[i].mean_drift_yaw_reflection};
  }
  return cases;
}

// One record's values after `start`: mode m of the motions, or a cut's shear or moment.
std::vector<double> record(const ShipSimulationResult& r, std::size_t row, double start) {
  std::vector<double> values;
  const auto& s = r.series;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < start) continue;
    if (row < 6) {
      values.push_back(s.motions[i](static_cast<Eigen::Index>(row)));
    } else {
      const std::size_t cut = (row - 6) / 2;
      values.push_back((row - 6) % 2 == 0 ? s.shear[i][cut] : s.moment[i][cut]);
    }
  }
  return values;
}

std::vector<SweepCaseResult> time_domain_unit(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                              const SweepUnit& unit, SweepShared& shared) {
  auto c = describe(spec, plan, unit.cases.front());
  ShipScenario s = scenario;
  s.sea_states = {sea_state_of(spec, c)};
  ShipSimulation sim;
  sim.force_model = spec.force_model;
  sim.engine = spec.engine;
  sim.integrator = spec.integrator;
  sim.components = spec.components;
  sim.wave = WaveKind::irregular;
  sim.sea_state = s.sea_states.front().name;
  sim.duration = spec.duration;
  sim.seed = static_cast<long>(c.seed);
  sim.speed = c.speed;
  sim.froude_number.reset();
  s.simulation = sim;
  const auto run = simulate(s, {}, shared.sections());
  for (std::size_t row = 0; row < run.summary.size(); ++row) {
    const auto& st = run.summary[row].statistics;
    SweepResponse out;
    out.quantity = run.summary[row].quantity;
    out.unit = run.summary[row].unit;
    out.mean = st.mean;
    const auto values = record(run, row, run.statistics_from);
    double variance = 0.0;
    for (double v : values) variance += (v - st.mean) * (v - st.mean);
    out.sigma = values.empty() ? 0.0 : std::sqrt(variance / static_cast<double>(values.size()));
    out.upcrossing_rate = st.zero_crossing_period > 0.0 ? 1.0 / st.zero_crossing_period : 0.0;
    std::tie(out.positive_scale, out.positive_shape) = fit_weibull(st.positive_peaks);
    std::tie(out.negative_scale, out.negative_shape) = fit_weibull(st.negative_peaks);
    out.maximum = st.mean + st.positive_max;
    out.minimum = st.mean - st.negative_max;
    out.positive_peaks = st.positive_peaks;
    out.negative_peaks = st.negative_peaks;
    c.responses.push_back(std::move(out));
  }
  return {c};
}

}  // namespace

std::pair<double, double> fit_weibull(std::vector<double> peaks) {
  peaks.erase(std::remove_if(peaks.begin(), peaks.end(), [](double p) { return !(p > 0.0) || !std::isfinite(p); }), peaks.end());
  if (peaks.size() < 3) return {peaks.empty() ? 0.0 : *std::max_element(peaks.begin(), peaks.end()), 2.0};
  const double n = static_cast<double>(peaks.size());
  const double top = *std::max_element(peaks.begin(), peaks.end());
  double mean_log = 0.0;
  for (double p : peaks) mean_log += std::log(p / top) / n;  // scaled by the largest: no overflow of x^k
  // g(k) = sum y^k ln y / sum y^k - 1/k - mean ln y = 0 with y = x / top; g rises with k.
  const auto g = [&](double k, double& slope) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (double p : peaks) {
      const double l = std::log(p / top), y = std::exp(k * l);
      s0 += y, s1 += y * l, s2 += y * l * l;
    }
    slope = s2 / s0 - (s1 / s0) * (s1 / s0) + 1.0 / (k * k);
    return s1 / s0 - 1.0 / k - mean_log;
  };
  double k = 2.0;
  for (int i = 0; i < 100; ++i) {
    double slope = 0.0;
    const double step = g(k, slope) / slope;
    k = std::clamp(k - step, 0.5 * k, 2.0 * k);
    if (std::abs(step) < 1e-12 * k) break;
  }
  double mean_power = 0.0;
  for (double p : peaks) mean_power += std::pow(p / top, k) / n;
  return {top * std::pow(mean_power, 1.0 / k), k};
}

namespace {

// The first caller of `slot` computes its value with `make` (outside the lock); the others wait
// for it. A failure reaches every caller.
template <class T, class Make>
std::shared_ptr<const T> computed_once(std::mutex& mutex, std::shared_future<std::shared_ptr<const T>>& slot, Make make) {
  std::unique_lock lock(mutex);
  if (slot.valid()) {
    const auto ready = slot;
    lock.unlock();
    return ready.get();
  }
  std::promise<std::shared_ptr<const T>> promise;
  const auto result = promise.get_future().share();
  slot = result;
  lock.unlock();
  try {
    promise.set_value(std::make_shared<const T>(make()));
  } catch (...) {
    promise.set_exception(std::current_exception());
  }
  return result.get();
}

// Sets this thread's OpenMP team size for its lifetime (0: unchanged), restored even when the
// computation throws.
class OpenMpThreads {
 public:
  explicit OpenMpThreads(int threads) {
#ifdef _OPENMP
    before_ = omp_get_max_threads();
    if (threads > 0) omp_set_num_threads(threads);
#else
    (void)threads;
#endif
  }
  ~OpenMpThreads() {
#ifdef _OPENMP
    omp_set_num_threads(before_);
#endif
  }
  OpenMpThreads(const OpenMpThreads&) = delete;
  OpenMpThreads& operator=(const OpenMpThreads&) = delete;

 private:
  [[maybe_unused]] int before_ = 0;
};

}  // namespace

const strip::ShipModel& SweepShared::ship(const ShipScenario& scenario) {
  return *computed_once(mutex_, ship_, [&] { return prepare_ship(scenario, true); })->model;
}

const strip::SeaHydrodynamics& SweepShared::hydrodynamics(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                                          std::size_t speed) {
  const auto& model = ship(scenario);
  std::shared_future<std::shared_ptr<const strip::SeaHydrodynamics>>* slot = nullptr;
  {
    std::lock_guard lock(mutex_);
    slot = &speeds_[speed];  // std::map: the reference stays valid as others are added
  }
  return *computed_once(mutex_, *slot, [&] {
    // One sea state per heading stands for all of them: the spreading directions depend on the
    // heading and spreading alone.
    ShipScenario s = scenario;
    s.sea_states.clear();
    for (std::size_t b = 0; b < spec.headings_deg.size(); ++b) {
      SweepCaseResult c;
      c.hs = 1.0, c.period = 10.0, c.peak_period = 10.0, c.heading_deg = spec.headings_deg[b], c.speed = plan.speeds[speed];
      s.sea_states.push_back(sea_state_of(spec, c));
    }
    const OpenMpThreads widened(threads_);  // the units waiting for it leave their cores to it
    return strip::compute_sea_hydrodynamics(model, s.strip_sea_states(), plan.wave_frequencies, {}, hydrodynamics_store_.get());
  });
}

std::vector<SweepCaseResult> run_sweep_unit(const ShipScenario& scenario, const SweepSpec& spec, const SweepPlan& plan,
                                            const SweepUnit& unit, SweepShared* shared) {
  SweepShared own;
  SweepShared& use = shared != nullptr ? *shared : own;
  return spec.mode == SweepMode::frequency_domain ? frequency_domain_unit(scenario, spec, plan, unit, use)
                                                  : time_domain_unit(scenario, spec, plan, unit, use);
}

}  // namespace seastrip::scenario
