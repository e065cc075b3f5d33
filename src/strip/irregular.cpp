#include "seastrip/strip/irregular.hpp"

#include <fmt/format.h>

#include <boost/math/tools/toms748_solve.hpp>
#include <algorithm>
#include <cmath>

#include "seastrip/bem2d/drift.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/strip/added_resistance.hpp"
#include "seastrip/strip/beam_sea_drift.hpp"

namespace seastrip::strip {

double ResponseStatistics::significant_amplitude() const { return 2.0 * std::sqrt(m0); }

double ResponseStatistics::zero_crossing_period() const {
  return m2 > 0.0 ? 2.0 * pi * std::sqrt(m0 / m2) : 0.0;
}

double ResponseStatistics::most_probable_maximum(double duration) const {
  const double tz = zero_crossing_period();
  if (!(m0 > 0.0) || !(tz > 0.0)) return 0.0;
  const double cycles = std::max(duration / tz, 2.0);
  return std::sqrt(2.0 * m0 * std::log(cycles));
}

namespace {

struct ResponseDefinition {
  std::string name;
  std::string unit;
  std::function<std::complex<double>(const ConditionResult&)> transfer;
};

std::vector<ResponseDefinition> response_definitions(const std::vector<MotionPoint>& points) {
  std::vector<ResponseDefinition> d;
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int m = 0; m < 6; ++m) {
    d.push_back({names[m], m < 3 ? "m" : "rad", [m](const ConditionResult& r) { return r.motions_at_g(m); }});
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    d.push_back({points[p].name + "_vertical_motion", "m", [p](const ConditionResult& r) { return r.point_vertical_motion[p]; }});
    d.push_back({points[p].name + "_vertical_acceleration", "m/s^2",
                 [p](const ConditionResult& r) { return r.point_vertical_acceleration[p]; }});
    d.push_back({points[p].name + "_relative_motion", "m", [p](const ConditionResult& r) { return r.point_relative_motion[p]; }});
  }
  return d;
}

void validate_seas(const std::vector<SeaState>& seas, IssueList& issues) {
  for (const auto& s : seas) {
    if (!(s.spectrum.significant_height > 0.0)) issues.add({s.name, 0, "hs", fmt::format("{}", s.spectrum.significant_height), "must be > 0"});
    if (!(s.spectrum.peak_period > 0.0)) issues.add({s.name, 0, "tp", fmt::format("{}", s.spectrum.peak_period), "must be > 0"});
    if (!(s.spectrum.gamma >= 1.0)) issues.add({s.name, 0, "gamma", fmt::format("{}", s.spectrum.gamma), "must be >= 1"});
    if (!(s.spectrum.spreading_exponent >= 0.0)) issues.add({s.name, 0, "spreading", fmt::format("{}", s.spectrum.spreading_exponent), "must be >= 0"});
    if (!(s.duration > 0.0)) issues.add({s.name, 0, "duration", fmt::format("{}", s.duration), "must be > 0"});
    if (!(s.speed >= 0.0)) issues.add({s.name, 0, "speed", fmt::format("{}", s.speed), "must be >= 0"});
  }
}

void validate_grid(const std::vector<double>& omegas, IssueList& issues) {
  if (omegas.size() < 3) issues.add({"sea states", 0, "omega", std::to_string(omegas.size()), "need at least 3 wave frequencies"});
  for (std::size_t i = 1; i < omegas.size(); ++i) {
    if (!(omegas[i] > omegas[i - 1])) {
      issues.add({"sea states", 0, "omega", fmt::format("{:g}", omegas[i]), "wave frequencies must increase"});
      break;
    }
  }
}

// Trapezoidal weights over the wave frequencies.
std::vector<double> trapezoid_weights(const std::vector<double>& omegas) {
  std::vector<double> dw(omegas.size(), 0.0);
  for (std::size_t i = 1; i < omegas.size(); ++i) {
    dw[i - 1] += 0.5 * (omegas[i] - omegas[i - 1]);
    dw[i] += 0.5 * (omegas[i] - omegas[i - 1]);
  }
  return dw;
}

// One sea state on its directions' hydrodynamics `subset` ([direction * omegas + omega], the
// motions solved here): the spectral roll-damping iteration, then the moments and spectra.
SeaStateResult sea_state_result(const ShipModel& ship, const SeaState& sea, const std::vector<waves::DirectionShare>& directions,
                                std::vector<ConditionResult> subset, const std::vector<double>& omegas,
                                const ShipRollDampingModel& roll_model, const ExternalTerms& external,
                                const std::vector<MotionPoint>& points, bool beam_sea_drift_wanted) {
  const auto definitions = response_definitions(points);
  const auto dw = trapezoid_weights(omegas);
  // m_n of a response over directions and wave frequencies.
  const auto moment = [&](const std::vector<ConditionResult>& r, const ResponseDefinition& def, int n) {
    double m = 0.0;
    for (std::size_t d = 0; d < directions.size(); ++d) {
      for (std::size_t i = 0; i < omegas.size(); ++i) {
        const auto& c = r[d * omegas.size() + i];
        if (!c.valid) continue;
        m += directions[d].weight * dw[i] * std::norm(def.transfer(c)) * sea.spectrum(omegas[i]) * std::pow(std::abs(c.encounter_frequency), n);
      }
    }
    return m;
  };
  const ResponseDefinition& roll = definitions[3];
  const auto roll_velocity_std = [&](double sigma, int& iterations) {
    RollLinearisation lin;
    for (const auto& c : subset) {
      const double we = std::max(std::abs(c.encounter_frequency), 1e-6);
      lin.roll_amplitudes.push_back(std::clamp((3.0 * pi / 8.0) * std::sqrt(8.0 / pi) * sigma / we, 1e-5, 0.7));
    }
    solve_motions(ship, subset, roll_model, lin, external, points);
    ++iterations;
    return std::sqrt(moment(subset, roll, 2));
  };
  SeaStateResult result;
  result.sea = sea;
  int iterations = 0;
  double sigma = 0.0;
  if (roll_model.kind == ShipRollDampingModel::Kind::ikeda) {
    const double floor = 1e-7;
    const double upper = roll_velocity_std(floor, iterations);
    if (upper > floor) {
      std::uintmax_t max_iterations = 60;
      const auto tolerance = [](double lo, double hi) { return std::abs(hi - lo) <= 1e-6 * hi; };
      const auto bracket = boost::math::tools::toms748_solve(
          [&](double x) { return roll_velocity_std(x, iterations) - x; }, floor, upper, tolerance, max_iterations);
      sigma = 0.5 * (bracket.first + bracket.second);
      if (!tolerance(bracket.first, bracket.second)) {
        throw NumericalError(fmt::format("sea state '{}': the spectral roll-damping iteration did not converge "
                                         "(roll-rate sigma between {:.4g} and {:.4g} rad/s)",
                                         sea.name, bracket.first, bracket.second));
      }
    }
    (void)roll_velocity_std(sigma, iterations);
  } else {
    (void)roll_velocity_std(0.0, iterations);
  }
  result.roll_velocity_std = sigma;
  result.roll_iterations = iterations;
  // zeta_a^2 = 2 S d omega per component: the mean of a force quadratic in the amplitude.
  for (std::size_t d = 0; d < directions.size(); ++d) {
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const auto& c = subset[d * omegas.size() + i];
      if (!c.valid) continue;
      const double squared_amplitude = directions[d].weight * 2.0 * sea.spectrum(omegas[i]) * dw[i];
      const auto loads = mean_wave_loads(ship, c);
      result.mean_added_resistance += squared_amplitude * loads.added_resistance;
      result.mean_drift_sway_reflection += squared_amplitude * loads.reflection.sway;
      result.mean_drift_yaw_reflection += squared_amplitude * loads.reflection.yaw;
    }
  }
  if (beam_sea_drift_wanted && directions.size() == 1 && sea.speed == 0.0 && bem2d::is_beam_sea_heading(directions.front().heading_deg)) {
    const auto drift = beam_sea_drift(ship, subset);
    double sway = 0.0, yaw = 0.0;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      if (!drift[i]) continue;
      const double squared_amplitude = 2.0 * sea.spectrum(omegas[i]) * dw[i];
      sway += squared_amplitude * drift[i]->sway;
      yaw += squared_amplitude * drift[i]->yaw;
    }
    result.mean_drift_sway_beam_sea = sway;
    result.mean_drift_yaw_beam_sea = yaw;
  }
  double wave_m0 = 0.0;
  for (std::size_t i = 0; i < omegas.size(); ++i) wave_m0 += dw[i] * sea.spectrum(omegas[i]);
  result.wave_significant_height = 4.0 * std::sqrt(wave_m0);
  for (const auto& def : definitions) {
    ResponseStatistics stats;
    stats.quantity = def.name;
    stats.unit = def.unit;
    stats.m0 = moment(subset, def, 0);
    stats.m2 = moment(subset, def, 2);
    stats.m4 = moment(subset, def, 4);
    result.responses.push_back(stats);
  }
  result.omegas = omegas;
  result.wave_spectrum.resize(omegas.size());
  result.encounter_frequencies.resize(omegas.size());
  result.response_spectra.assign(definitions.size(), std::vector<double>(omegas.size(), 0.0));
  const auto mean = directions.size() / 2;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    result.wave_spectrum[i] = sea.spectrum(omegas[i]);
    result.encounter_frequencies[i] = subset[mean * omegas.size() + i].encounter_frequency;
    for (std::size_t q = 0; q < definitions.size(); ++q) {
      for (std::size_t d = 0; d < directions.size(); ++d) {
        const auto& c = subset[d * omegas.size() + i];
        if (c.valid) result.response_spectra[q][i] += directions[d].weight * std::norm(definitions[q].transfer(c)) * result.wave_spectrum[i];
      }
    }
  }
  return result;
}

// Headings equal to within rounding (the same spreading computed twice gives the same bits; a
// tolerance keeps a caller's own arithmetic from missing them).
bool same_direction(const std::pair<double, double>& a, double speed, double heading_deg) {
  return a.first == speed && std::abs(a.second - heading_deg) <= 1e-9;
}

}  // namespace

const ConditionResult* SeaHydrodynamics::find(double speed, double heading_deg) const {
  for (std::size_t d = 0; d < directions.size(); ++d) {
    if (same_direction(directions[d], speed, heading_deg)) return &conditions[d * omegas.size()];
  }
  return nullptr;
}

SeaHydrodynamics compute_sea_hydrodynamics(const ShipModel& ship, const std::vector<SeaState>& seas, const std::vector<double>& omegas,
                                           const std::function<void(std::size_t, std::size_t)>& progress, HydrodynamicsStore* store) {
  {
    IssueList issues;
    validate_grid(omegas, issues);
    validate_seas(seas, issues);
    issues.throw_if_any();
  }
  SeaHydrodynamics out;
  out.omegas = omegas;
  for (const auto& s : seas) {
    for (const auto& d : waves::spreading_directions(s.spectrum)) {
      const bool known = std::any_of(out.directions.begin(), out.directions.end(),
                                     [&](const auto& k) { return same_direction(k, s.speed, d.heading_deg); });
      if (!known) out.directions.emplace_back(s.speed, d.heading_deg);
    }
  }
  std::vector<WaveCondition> conditions;
  for (const auto& [speed, heading] : out.directions) {
    for (double w : omegas) conditions.push_back({speed, heading, w});
  }
  out.conditions = compute_hydrodynamics(ship, conditions, progress, {}, store);
  return out;
}

std::vector<SeaStateResult> evaluate_sea_states(const ShipModel& ship, const std::vector<SeaState>& seas, const SeaHydrodynamics& hydrodynamics,
                                                const ShipRollDampingModel& roll_model, const ExternalTerms& external,
                                                const std::vector<MotionPoint>& points, bool beam_sea_drift) {
  IssueList issues;
  validate_seas(seas, issues);
  const std::size_t n = hydrodynamics.omegas.size();
  std::vector<std::vector<ConditionResult>> subsets;
  for (const auto& s : seas) {
    subsets.emplace_back();
    for (const auto& d : waves::spreading_directions(s.spectrum)) {
      const ConditionResult* first = hydrodynamics.find(s.speed, d.heading_deg);
      if (first == nullptr) {
        issues.add({s.name, 0, "heading", fmt::format("{:g} deg at {:g} m/s", d.heading_deg, s.speed), "not among the hydrodynamics computed"});
        break;
      }
      subsets.back().insert(subsets.back().end(), first, first + static_cast<long>(n));
    }
  }
  issues.throw_if_any();
  std::vector<SeaStateResult> out;
  for (std::size_t s = 0; s < seas.size(); ++s) {
    out.push_back(sea_state_result(ship, seas[s], waves::spreading_directions(seas[s].spectrum), std::move(subsets[s]), hydrodynamics.omegas,
                                   roll_model, external, points, beam_sea_drift));
  }
  return out;
}

std::vector<SeaStateResult> evaluate_sea_states(const ShipModel& ship, const std::vector<SeaState>& seas, const std::vector<double>& omegas,
                                                const ShipRollDampingModel& roll_model, const ExternalTerms& external,
                                                const std::vector<MotionPoint>& points,
                                                const std::function<void(std::size_t, std::size_t)>& progress) {
  return evaluate_sea_states(ship, seas, compute_sea_hydrodynamics(ship, seas, omegas, progress), roll_model, external, points);
}

}  // namespace seastrip::strip
