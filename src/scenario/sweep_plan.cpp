// The sweep's inputs and plan: the joint wave model's discretisation, the [sweep] rules, the
// speeds, the cells taken, the work units and the cases' seeds.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "seastrip/scenario/sweep.hpp"

namespace seastrip::scenario {
namespace {

// Class boundaries: midpoints between centres, the outer ones half a class beyond.
std::vector<double> class_edges(const std::vector<double>& centres) {
  std::vector<double> edges;
  const std::size_t n = centres.size();
  if (n == 1) return {0.5 * centres[0], 1.5 * centres[0]};
  edges.push_back(centres[0] - 0.5 * (centres[1] - centres[0]));
  for (std::size_t i = 0; i + 1 < n; ++i) edges.push_back(0.5 * (centres[i] + centres[i + 1]));
  edges.push_back(centres[n - 1] + 0.5 * (centres[n - 1] - centres[n - 2]));
  return edges;
}

bool ascending(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) return false;
  }
  return !v.empty() && std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && x > 0.0; });
}

// SplitMix64 (Steele, Lea & Flood 2014): a portable, well-mixed 64-bit step.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The plan's one wave-frequency grid (SweepPlan::wave_frequencies): geometric, so that its
// resolution relative to every sea state's peak is the same.
std::vector<double> sweep_wave_frequencies(const SweepSpec& spec, const SweepPlan& plan) {
  double longest = 0.0, shortest = std::numeric_limits<double>::infinity();
  for (const auto& unit : plan.units) {
    for (const auto& key : unit.cases) {
      const double tp = sweep_peak_period(spec, spec.scatter.periods[key.period]);
      longest = std::max(longest, tp), shortest = std::min(shortest, tp);
    }
  }
  const double lo = 0.3 * 2.0 * pi / longest, hi = 5.0 * 2.0 * pi / shortest;
  const auto steps = std::max<std::size_t>(99, static_cast<std::size_t>(std::ceil(std::log(hi / lo) / std::log(1.02))));
  std::vector<double> omegas;
  for (std::size_t i = 0; i <= steps; ++i) omegas.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / static_cast<double>(steps)));
  return omegas;
}

}  // namespace

double sweep_peak_period(const SweepSpec& spec, double period) {
  waves::SeaSpectrum shape;
  shape.kind = spec.spectrum;
  shape.gamma = spec.gamma.value_or(spec.spectrum == waves::SeaSpectrum::Kind::jonswap ? 3.3 : 1.0);
  switch (spec.scatter.period) {
    case ScatterPeriod::peak: return period;
    case ScatterPeriod::zero_crossing:
      return shape.kind == waves::SeaSpectrum::Kind::jonswap ? period / waves::jonswap_zero_crossing_over_peak(shape.gamma)
                                                             : period * waves::pierson_moskowitz_peak_to_zero_crossing();
    case ScatterPeriod::mean: return period / waves::mean_period_over_peak(shape);
  }
  return period;
}

ScatterDiagram JointWaveModel::discretised() const {
  // DNV-RP-C205 eqs. 3.6.3-3.6.5: F_Hs Weibull, ln Tp | Hs normal (mu, sigma) at the class's Hs.
  ScatterDiagram d;
  d.source = "joint wave model (DNV-RP-C205 3.6.3)";
  d.period = ScatterPeriod::peak;
  d.hs = hs;
  d.periods = periods;
  const auto h_edges = class_edges(hs), t_edges = class_edges(periods);
  const auto weibull = [&](double h) { return h <= gamma ? 0.0 : 1.0 - std::exp(-std::pow((h - gamma) / alpha, beta)); };
  const auto normal = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  double total = 0.0;
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const double p_h = weibull(h_edges[i + 1]) - weibull(std::max(h_edges[i], 0.0));
    const double mu = a0 + a1 * std::pow(hs[i], a2), sigma = b0 + b1 * std::exp(b2 * hs[i]);
    for (std::size_t j = 0; j < periods.size(); ++j) {
      const double lo = t_edges[j] > 0.0 ? normal((std::log(t_edges[j]) - mu) / sigma) : 0.0;
      d.probability.push_back(p_h * (normal((std::log(t_edges[j + 1]) - mu) / sigma) - lo));
      total += d.probability.back();
    }
  }
  for (auto& p : d.probability) p /= total;
  return d;
}

void JointWaveModel::validate(IssueList& issues, const std::string& source) const {
  const auto add = [&](const char* key, double v, const char* rule) { issues.add({source, 0, std::string("sweep.joint_model.") + key, fmt::format("{}", v), rule}); };
  if (!(alpha > 0.0)) add("alpha", alpha, "the Weibull scale must be > 0 m");
  if (!(beta > 0.0)) add("beta", beta, "the Weibull shape must be > 0");
  if (!(gamma >= 0.0)) add("gamma", gamma, "the Weibull location must be >= 0 m");
  if (!ascending(hs)) issues.add({source, 0, "sweep.joint_model.hs", "", "class centres must be positive and strictly ascending"});
  if (!ascending(periods)) issues.add({source, 0, "sweep.joint_model.tp", "", "class centres must be positive and strictly ascending"});
  for (double h : hs) {
    if (!(b0 + b1 * std::exp(b2 * h) > 0.0)) {
      issues.add({source, 0, "sweep.joint_model.b0", fmt::format("{}", b0), fmt::format("sigma = b0 + b1 exp(b2 Hs) must be > 0 (at Hs = {:g} m)", h)});
      break;
    }
  }
}

void SweepSpec::validate(IssueList& issues, const std::string& source) const {
  const auto add = [&](const std::string& key, const std::string& value, const std::string& rule) { issues.add({source, 0, "sweep." + key, value, rule}); };
  const auto& s = scatter;
  if (!ascending(s.hs) || !ascending(s.periods)) add("scatter", s.source, "Hs and period classes must be positive and strictly ascending");
  if (s.probability.size() != s.hs.size() * s.periods.size()) {
    add("scatter", s.source, "needs a probability for every Hs x period cell");
  } else {
    double total = 0.0;
    for (double p : s.probability) {
      if (!(p >= 0.0) || !std::isfinite(p)) {
        add("scatter", fmt::format("{}", p), "probabilities must be finite and >= 0");
        break;
      }
      total += p;
    }
    if (std::abs(total - 1.0) > 1e-9) add("scatter", fmt::format("{}", total), "probabilities must sum to 1 (the reader normalises counts)");
  }
  if (headings_deg.empty()) add("headings_deg", "", "give at least one heading");
  for (double h : headings_deg) {
    if (!std::isfinite(h) || h < -360.0 || h > 360.0) add("headings_deg", fmt::format("{}", h), "headings must be finite, within +-360 deg");
  }
  if (!heading_probabilities.empty()) {
    if (heading_probabilities.size() != headings_deg.size()) add("heading_probabilities", std::to_string(heading_probabilities.size()), "needs one per heading");
    double total = 0.0;
    for (double p : heading_probabilities) total += p;
    if (!std::all_of(heading_probabilities.begin(), heading_probabilities.end(), [](double p) { return p >= 0.0 && std::isfinite(p); }) || !(total > 0.0)) {
      add("heading_probabilities", "", "must be >= 0 with a positive sum (they are normalised)");
    }
  }
  if (!froude_numbers.empty() && !speeds.empty()) add("speeds", "", "give froude_numbers or speeds, not both");
  for (double v : froude_numbers) {
    if (!(v >= 0.0 && v < 1.0)) add("froude_numbers", fmt::format("{}", v), "must be in [0, 1)");
  }
  for (double v : speeds) {
    if (!(v >= 0.0 && std::isfinite(v))) add("speeds", fmt::format("{}", v), "must be >= 0 m/s");
  }
  if (gamma && !(*gamma >= 1.0 && *gamma <= 10.0)) add("gamma", fmt::format("{}", *gamma), "JONSWAP gamma must be in [1, 10]");
  if (!(spreading >= 0.0 && spreading <= 100.0)) add("spreading", fmt::format("{}", spreading), "must be in [0, 100]");
  if (directions < 1 || directions > 181) add("directions", std::to_string(directions), "must be in [1, 181]");
  if (!(minimum_probability >= 0.0 && minimum_probability < 1.0)) add("minimum_probability", fmt::format("{}", minimum_probability), "must be in [0, 1)");
  if (mode == SweepMode::time_domain) {
    if (seeds < 1 || seeds > 10000) add("seeds", std::to_string(seeds), "must be in [1, 10000]");
    if (!(duration > 0.0 && duration <= 30.0 * 86400.0)) add("duration", fmt::format("{}", duration), "must be in (0, 30 days] s");
    if (components < 10 || components > 100000) add("components", std::to_string(components), "must be in [10, 100000]");
  }
  for (double q : exceedance_probabilities) {
    if (!(q > 0.0 && q < 1.0)) add("exceedance_probabilities", fmt::format("{}", q), "must be in (0, 1)");
  }
  for (double r : return_periods_years) {
    if (!(r > 0.0 && r <= 1e4)) add("return_periods_years", fmt::format("{}", r), "must be in (0, 10000] years");
  }
  for (std::size_t i = 0; i < criteria.size(); ++i) {
    const auto& c = criteria[i];
    const std::string key = fmt::format("criteria[{}]", i + 1);
    if (c.response.empty()) add(key + ".response", "", "name the response (a quantity of `seastrip sea`)");
    if (c.statistic == OperabilityCriterion::Statistic::exceedance_probability) {
      if (!(c.limit > 0.0 && c.limit < 1.0)) add(key + ".limit", fmt::format("{}", c.limit), "a probability limit must be in (0, 1)");
      if (!(c.threshold > 0.0 && std::isfinite(c.threshold))) add(key + ".threshold", fmt::format("{}", c.threshold), "must be > 0");
    } else if (!(c.limit > 0.0 && std::isfinite(c.limit))) {
      add(key + ".limit", fmt::format("{}", c.limit), "must be > 0");
    }
  }
}

std::uint64_t sweep_case_seed(long sweep_seed, const SweepCaseKey& key) {
  std::uint64_t h = splitmix64(static_cast<std::uint64_t>(sweep_seed));
  for (std::size_t index : {key.speed, key.heading, key.hs, key.period, key.seed}) h = splitmix64(h ^ static_cast<std::uint64_t>(index));
  return h >> 1;  // a non-negative `long`
}

SweepPlan plan_sweep(const ShipScenario& scenario, const SweepSpec& spec) {
  IssueList issues;
  spec.validate(issues, scenario.source);
  issues.throw_if_any();
  SweepPlan plan;
  const double g = scenario.environment.gravity, length = scenario.reference_length();
  if (!spec.speeds.empty()) {
    plan.speeds = spec.speeds;
  } else if (!spec.froude_numbers.empty()) {
    for (double fn : spec.froude_numbers) plan.speeds.push_back(fn * std::sqrt(g * length));
  } else {
    plan.speeds = {scenario.speeds().front()};
  }
  plan.heading_probabilities = spec.heading_probabilities.empty() ? std::vector<double>(spec.headings_deg.size(), 1.0) : spec.heading_probabilities;
  const double heading_total = std::accumulate(plan.heading_probabilities.begin(), plan.heading_probabilities.end(), 0.0);
  for (auto& p : plan.heading_probabilities) p /= heading_total;
  const auto& s = spec.scatter;
  const bool per_case = spec.mode == SweepMode::time_domain;
  const std::size_t seeds = per_case ? static_cast<std::size_t>(spec.seeds) : 1;
  for (std::size_t u = 0; u < plan.speeds.size(); ++u) {
    for (std::size_t t = 0; t < s.periods.size(); ++t) {
      SweepUnit unit{fmt::format("U{}_T{}", u, t), {}};
      for (std::size_t h = 0; h < s.hs.size(); ++h) {
        const double p = s.at(h, t);
        if (p <= 0.0) continue;
        if (p < spec.minimum_probability) {
          if (u == 0) plan.left_out_probability += p;
          continue;
        }
        for (std::size_t b = 0; b < spec.headings_deg.size(); ++b) {
          if (plan.heading_probabilities[b] <= 0.0) continue;
          for (std::size_t k = 0; k < seeds; ++k) {
            const SweepCaseKey key{u, b, h, t, k};
            if (per_case) {
              plan.units.push_back({fmt::format("U{}_H{}_Hs{}_T{}_S{}", u, b, h, t, k), {key}});
            } else {
              unit.cases.push_back(key);
            }
          }
        }
      }
      if (!per_case && !unit.cases.empty()) plan.units.push_back(std::move(unit));
    }
  }
  if (plan.units.empty()) throw InputError({{scenario.source, 0, "sweep.scatter", s.source, "no sea state is left to run (all cells have zero probability or are below minimum_probability)"}});
  if (!per_case) plan.wave_frequencies = sweep_wave_frequencies(spec, plan);
  return plan;
}

}  // namespace seastrip::scenario
