// Time-domain motions of a section (simulate2d): the waves, the roll-damping model, the
// simulator's options and the statistics of the record.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "seastrip/scenario/section.hpp"
#include "seastrip/waves/spectrum.hpp"

namespace seastrip::scenario {
namespace {

const char* const mode_names[] = {"sway", "heave", "roll"};
const char* const mode_units[] = {"m", "m", "rad"};

double record_value(const timedomain::TimeSeries& s, int quantity, std::size_t i) {
  return quantity < 0 ? s.wave_elevation[i] : s.motion[i](quantity);
}

// Mean of the highest third of the peaks (significant amplitude).
double highest_third_mean(std::vector<double>& peaks) {
  if (peaks.empty()) return 0.0;
  std::sort(peaks.begin(), peaks.end(), std::greater<>());
  const std::size_t n = std::max<std::size_t>(1, peaks.size() / 3);
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += peaks[i];
  return s / static_cast<double>(n);
}

// Irregular record after `skip` seconds: standard deviation, mean and the significant maxima and
// minima about the mean.
std::vector<AmplitudeRow> irregular_statistics(const timedomain::TimeSeries& series, double skip) {
  std::vector<AmplitudeRow> rows;
  for (int q = -1; q < 3; ++q) {
    AmplitudeRow row{std::string(q < 0 ? "zeta" : mode_names[q]), std::string(q < 0 ? "m" : mode_units[q])};
    double sum = 0.0, sum2 = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < series.time.size(); ++i) {
      if (series.time[i] < skip) continue;
      sum += record_value(series, q, i);
      sum2 += record_value(series, q, i) * record_value(series, q, i);
      ++count;
    }
    if (count < 3) {
      rows.push_back(row);
      continue;
    }
    row.mean = sum / static_cast<double>(count);
    row.standard_deviation = std::sqrt(std::max(0.0, sum2 / static_cast<double>(count) - row.mean * row.mean));
    std::vector<double> maxima, minima;
    for (std::size_t i = 1; i + 1 < series.time.size(); ++i) {
      if (series.time[i] < skip) continue;
      const double a = record_value(series, q, i - 1), b = record_value(series, q, i), c = record_value(series, q, i + 1);
      if (b > a && b >= c && b > row.mean) maxima.push_back(b - row.mean);
      if (b < a && b <= c && b < row.mean) minima.push_back(row.mean - b);
    }
    row.positive = highest_third_mean(maxima);
    row.negative = highest_third_mean(minima);
    rows.push_back(row);
  }
  return rows;
}

std::vector<AmplitudeRow> regular_statistics(const timedomain::TimeSeries& series, double period, int periods) {
  const auto steady = timedomain::steady_amplitudes(series, period, periods);
  std::vector<AmplitudeRow> rows;
  rows.push_back(AmplitudeRow{std::string("zeta"), std::string("m"), steady.wave_positive, steady.wave_negative});
  for (int k = 0; k < 3; ++k) {
    AmplitudeRow row{std::string(mode_names[k]), std::string(mode_units[k])};
    row.positive = steady.positive(k);
    row.negative = steady.negative(k);
    row.mean = steady.mean(k);
    row.first_harmonic = std::abs(steady.first_harmonic(k));
    row.first_harmonic_phase_deg = std::arg(steady.first_harmonic(k)) * 180.0 / pi;
    row.drift_velocity = steady.mean_velocity(k);
    rows.push_back(row);
  }
  return rows;
}

// Regular wave, or the spectrum discretised on [0.3, 3.5] omega_p by default (band-random
// frequencies, waves::discretise).
std::vector<waves::WaveComponent> wave_components(const SectionWaves& w, double& period) {
  if (w.type == WaveKind::regular) {
    period = 2.0 * pi / *w.omega;
    return {{w.amplitudes.front(), *w.omega, 0.0}};
  }
  const double hs = *w.hs, tp = *w.tp, gamma = w.gamma;
  const double wp = 2.0 * pi / tp;
  const double low = w.omega_min.value_or(0.3 * wp);
  const double high = w.omega_max.value_or(3.5 * wp);
  period = tp;
  if (w.spectrum == SectionSpectrum::jonswap) {
    return waves::discretise([&](double omega) { return waves::jonswap(omega, hs, tp, gamma); }, low, high, w.components,
                             w.seed);
  }
  return waves::discretise([&](double omega) { return waves::pierson_moskowitz(omega, hs, tp); }, low, high, w.components,
                           w.seed);
}

}  // namespace

timedomain::SimulationOptions simulation_options(const SectionScenario& scenario) {
  const SectionSimulation& m = *scenario.simulation;
  timedomain::SimulationOptions o;
  // Left out: the simulator's automatic values (40 periods, T_min / 60, every step, 4 periods, the draught).
  o.duration = m.duration;
  o.time_step = m.time_step;
  o.output_interval = m.output_interval;
  o.ramp_time = m.ramp_time;
  o.freeboard = m.freeboard;
  o.engine = m.engine;
  o.integrator = m.integrator;
  o.restoring = m.restoring;
  o.free_surface = m.free_surface;
  o.nonlinear_froude_krylov = m.nonlinear_froude_krylov;
  o.start = m.start;
  o.roll_damping = section_roll_damping(scenario);
  o.sway_stiffness = scenario.sway_stiffness / scenario.body->length;
  switch (scenario.roll_damping.model) {
    case SectionRollDampingModel::none:
      o.viscous_roll = timedomain::ViscousRollModel::none;
      break;
    case SectionRollDampingModel::linear_quadratic:
      o.viscous_roll = timedomain::ViscousRollModel::quadratic;
      o.roll_linear_damping = o.roll_damping.linear;
      o.roll_quadratic_damping = o.roll_damping.quadratic;
      break;
    case SectionRollDampingModel::ikeda:
      o.viscous_roll = timedomain::ViscousRollModel::amplitude_dependent;
      break;
    case SectionRollDampingModel::ikeda_quadratic:
      o.viscous_roll = timedomain::ViscousRollModel::quadratic;
      break;
  }
  return o;
}

namespace {

// Ikeda's components as B1 + B2 |phi'| at the roll natural frequency (about G).
std::string fit_ikeda_quadratic(const SectionScenario& scenario, const geometry::Section& section,
                                const motions2d::SectionBody& body, timedomain::SimulationOptions& options) {
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  const auto bilge_radius = scenario.roll_damping.bilge_radius;
  const auto roll_section = roll::SectionParticulars::from_section(section, body.centre_of_gravity, bilge_radius);
  bem2d::SolverOptions at_g = scenario.solver_options();
  at_g.reference_point = body.centre_of_gravity;
  const auto model = motions2d::SectionMotionModel::build(section, body, rho, g, body.centre_of_gravity, bilge_radius);
  const auto natural = motions2d::natural_frequencies(bem2d::SectionSolver(section, at_g), model, Eigen::Matrix3d::Zero());
  const auto q = timedomain::quadratic_roll_damping(options.roll_damping, roll_section, natural.roll, rho);
  options.roll_linear_damping = q.linear;
  options.roll_quadratic_damping = q.quadratic;
  return fmt::format("Ikeda roll damping as B1 = {:.4g} N m s/rad/m, B2 = {:.4g} N m s^2/rad^2/m (fitted at "
                     "the roll natural frequency {:.4g} rad/s)",
                     q.linear, q.quadratic, natural.roll);
}

// The Kramers-Kronig report of every memory entry (made with the memory,
// SectionHydrodynamics::kramers_kronig) and its state-space fit.
std::vector<MemoryQuality> memory_quality(const timedomain::SectionHydrodynamics& hydro) {
  std::vector<MemoryQuality> quality;
  for (const auto& e : hydro.kramers_kronig) {
    MemoryQuality q;
    q.k = static_cast<int>(e.k);
    q.j = static_cast<int>(e.j);
    q.added_mass_error = e.added_mass;
    q.damping_error = e.damping;
    if (hydro.has_state_space) {
      const auto& ss = hydro.state_space.entry(e.k, e.j);
      q.has_state_space = true;
      q.state_space_order = ss.order();
      q.state_space_fit_error = ss.fit_error;
      q.state_space_stable = ss.stable;
    }
    quality.push_back(q);
  }
  return quality;
}

}  // namespace

SectionSimulationResult simulate(const SectionScenario& scenario, const Progress& progress) {
  scenario.validate(SectionAnalysis::simulation);
  const geometry::Section section(scenario.section);
  const double rho = scenario.environment.water_density;
  const double g = scenario.environment.gravity;
  SectionSimulationResult result;
  result.case_source = scenario.source;
  const motions2d::SectionBody body = section_body(scenario, section, result.warnings);
  auto options = simulation_options(scenario);
  result.irregular = scenario.waves.type == WaveKind::irregular;
  const auto components = wave_components(scenario.waves, result.period);

  const auto hydro = timedomain::prepare_hydrodynamics(
      section, body.centre_of_gravity, scenario.solver_options(), scenario.waves.heading_deg,
      options.engine == timedomain::RadiationEngine::state_space,
      memory::section_state_space_options(scenario.environment.water_depth), [&](std::size_t done, std::size_t total) {
        if (progress) progress({"section hydrodynamics", static_cast<double>(done), static_cast<double>(total), "frequencies"});
      });
  if (scenario.roll_damping.model == SectionRollDampingModel::ikeda_quadratic) {
    result.notes.push_back(fit_ikeda_quadratic(scenario, section, body, options));
  }
  // The simulator resolves the automatic time step and duration and checks the run's size:
  // its issues are reported under the case's keys.
  auto simulator = [&] {
    try {
      return timedomain::Simulator(section, body, hydro, components, options, rho, g);
    } catch (const InputError& error) {
      std::vector<InputIssue> issues;
      for (auto issue : error.issues()) {
        if (issue.source == "simulation") {
          issue.source = scenario.source;
          issue.field = "simulation." + issue.field;
        }
        issues.push_back(std::move(issue));
      }
      throw InputError(std::move(issues));
    }
  }();
  result.series = simulator.run([&](double t, double duration) {
    if (progress) progress({"time stepping", t, duration, "s"});
  });
  result.time_step = simulator.time_step();
  result.duration = simulator.duration();
  result.options = options;
  result.memory_cutoff = hydro.kernels.cutoff_time();
  result.water_depth = hydro.data.water_depth;
  result.memory_frequencies = hydro.data.omegas.size();
  result.memory_highest_frequency = hydro.data.omegas.back();
  result.memory_quality = memory_quality(hydro);

  // Statistics after the ramp and two more periods (at most half the record).
  const double period = result.period;
  const double skip = std::min(0.5 * result.duration, std::max(options.ramp_time.value_or(0.0), 4.0 * period) + 2.0 * period);
  result.statistics_from = skip;
  if (result.irregular) {
    result.summary = irregular_statistics(result.series, skip);
  } else {
    const int periods = std::max(1, std::min(scenario.simulation->summary_periods,
                                             static_cast<int>((result.duration - skip) / period)));
    result.summary = regular_statistics(result.series, period, periods);
  }
  for (const auto& line : result.series.diagnostics.lines()) result.warnings.push_back(line);
  return result;
}

}  // namespace seastrip::scenario
