// The sweep's long-term levels (short-term distributions weighted by probability and cycle rate)
// and operability (the probability of the sea states in which every criterion holds).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "seastrip/scenario/sweep.hpp"

namespace seastrip::scenario {
namespace {

const SweepResponse* find_response(const SweepCaseResult& c, const std::string& quantity) {
  for (const auto& r : c.responses) {
    if (r.quantity == quantity) return &r;
  }
  return nullptr;
}

// Short-term P(peak > x) of one case: Rayleigh in sigma, or the branch's Weibull fit or recorded
// peaks, the level x measured from zero (positive) or below zero (negative, as a magnitude).
double short_term_exceedance(const SweepResponse& r, const std::string& branch, double x, bool empirical) {
  if (branch == "amplitude") return r.sigma > 0.0 ? std::exp(-0.5 * x * x / (r.sigma * r.sigma)) : 0.0;
  const bool positive = branch == "positive";
  const double y = positive ? x - r.mean : x + r.mean;  // above (below) the record's mean
  if (empirical) {
    // Sorted ascending (assemble_sweep): a binary search, as the level search asks ~200 times.
    const auto& peaks = positive ? r.positive_peaks : r.negative_peaks;
    if (peaks.empty()) return 0.0;
    const auto above = peaks.end() - std::upper_bound(peaks.begin(), peaks.end(), y);
    return static_cast<double>(above) / static_cast<double>(peaks.size());
  }
  const double scale = positive ? r.positive_scale : r.negative_scale, shape = positive ? r.positive_shape : r.negative_shape;
  if (y <= 0.0) return 1.0;
  return scale > 0.0 ? std::exp(-std::pow(y / scale, shape)) : 0.0;
}

// x with long_term_exceedance(x) = q by bisection (Q falls with x); NaN when q lies below what
// the data resolve (an empirical distribution's smallest step).
double level_at(const std::vector<SweepCaseResult>& cases, const std::string& quantity, const std::string& branch, double q,
                bool empirical) {
  double hi = 0.0, smallest_step = std::numeric_limits<double>::infinity(), rate_total = 0.0;
  for (const auto& c : cases) {
    const auto* r = find_response(c, quantity);
    if (r == nullptr) continue;
    hi = std::max({hi, std::abs(r->mean) + 10.0 * r->sigma, std::abs(r->maximum), std::abs(r->minimum)});
    const double w = c.probability * r->upcrossing_rate;
    rate_total += w;
    const auto& peaks = branch == "positive" ? r->positive_peaks : r->negative_peaks;
    if (empirical && w > 0.0 && !peaks.empty()) smallest_step = std::min(smallest_step, w / static_cast<double>(peaks.size()));
  }
  if (!(hi > 0.0) || !(rate_total > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (empirical && q < smallest_step / rate_total) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 200 && long_term_exceedance(cases, quantity, branch, hi, empirical) > q; ++i) hi *= 2.0;
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (long_term_exceedance(cases, quantity, branch, mid, empirical) > q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Mean up-crossing rate of a response over the sweep, sum p nu / sum p.
double mean_rate(const std::vector<SweepCaseResult>& cases, const std::string& quantity) {
  double rate = 0.0, probability = 0.0;
  for (const auto& c : cases) {
    if (const auto* r = find_response(c, quantity)) {
      rate += c.probability * r->upcrossing_rate;
      probability += c.probability;
    }
  }
  return probability > 0.0 ? rate / probability : 0.0;
}

void long_term_levels(const SweepSpec& spec, SweepResult& result) {
  std::vector<std::string> names = spec.long_term;
  if (names.empty()) {
    for (const auto& r : result.cases.front().responses) names.push_back(r.quantity);
  }
  const bool fd = spec.mode == SweepMode::frequency_domain;
  const std::vector<std::string> branches = fd ? std::vector<std::string>{"amplitude"} : std::vector<std::string>{"positive", "negative"};
  for (const auto& name : names) {
    const auto* first = find_response(result.cases.front(), name);
    const double rate = mean_rate(result.cases, name);
    for (const auto& branch : branches) {
      for (int basis = 0; basis < (fd ? 1 : 2); ++basis) {
        const bool empirical = basis == 1;
        const std::string basis_name = fd ? "rayleigh" : (empirical ? "empirical" : "weibull");
        for (double q : spec.exceedance_probabilities) {
          result.long_term.push_back({name, first->unit, branch, basis_name, q, 0.0, level_at(result.cases, name, branch, q, empirical)});
        }
        double smallest = 1.0;
        for (double years : spec.return_periods_years) {
          const double q = rate > 0.0 ? 1.0 / (years * 365.25 * 86400.0 * rate) : 0.0;
          result.long_term.push_back({name, first->unit, branch, basis_name, q, years, level_at(result.cases, name, branch, q, empirical)});
          if (q > 0.0) smallest = std::min(smallest, q);
        }
        for (double q : spec.exceedance_probabilities) smallest = std::min(smallest, q);
        // The curve up to 1.25 times the level of the smallest probability (the largest fitted
        // level when the recorded peaks do not reach it).
        double top = level_at(result.cases, name, branch, smallest, false);
        if (!(top > 0.0)) top = level_at(result.cases, name, branch, 1e-3, empirical);
        LongTermCurve curve{name, first->unit, branch, basis_name, {}, {}};
        for (int i = 0; i <= 40 && top > 0.0; ++i) {
          curve.level.push_back(1.25 * top * i / 40.0);
          curve.probability.push_back(long_term_exceedance(result.cases, name, branch, curve.level.back(), empirical));
        }
        result.exceedance_curves.push_back(std::move(curve));
      }
    }
  }
}

// The criterion's statistic of one case's response.
double criterion_value(const OperabilityCriterion& k, const SweepResponse& r, bool frequency_domain) {
  using S = OperabilityCriterion::Statistic;
  switch (k.statistic) {
    case S::rms: return r.sigma;
    case S::significant: return 2.0 * r.sigma;
    case S::exceedance_probability:
      return frequency_domain ? short_term_exceedance(r, "amplitude", k.threshold, false) : short_term_exceedance(r, "positive", k.threshold, false);
  }
  return 0.0;
}

void operability(const SweepSpec& spec, SweepResult& result) {
  if (spec.criteria.empty()) return;
  const bool fd = spec.mode == SweepMode::frequency_domain;
  // Per (speed, heading) and cell: each criterion's statistic averaged over the seeds.
  std::map<std::array<std::size_t, 4>, std::pair<std::vector<double>, int>> cells;
  for (const auto& c : result.cases) {
    auto& cell = cells[{c.key.speed, c.key.heading, c.key.hs, c.key.period}];
    cell.first.resize(spec.criteria.size(), 0.0);
    ++cell.second;
    for (std::size_t k = 0; k < spec.criteria.size(); ++k) {
      const auto* r = find_response(c, spec.criteria[k].response);
      cell.first[k] += criterion_value(spec.criteria[k], *r, fd);
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, Operability> table;
  std::map<std::pair<std::size_t, std::size_t>, double> taken;
  for (const auto& [key, cell] : cells) {
    auto& o = table[{key[0], key[1]}];
    o.speed = result.plan.speeds[key[0]];
    o.heading_deg = spec.headings_deg[key[1]];
    o.criterion_failed.resize(spec.criteria.size(), 0.0);
    const double p = spec.scatter.at(key[2], key[3]);
    taken[{key[0], key[1]}] += p;
    bool ok = true;
    for (std::size_t k = 0; k < spec.criteria.size(); ++k) {
      const bool fails = cell.first[k] / cell.second > spec.criteria[k].limit;
      if (fails) o.criterion_failed[k] += p;
      ok = ok && !fails;
    }
    if (ok) o.operable += p;
  }
  for (auto& [key, o] : table) {
    o.operable /= taken[key];
    for (auto& f : o.criterion_failed) f /= taken[key];
    result.operability.push_back(o);
  }
}

// Expected mean loads per (speed, heading): sum_i p_i L_i / sum_i p_i over the cells.
void expected_mean_loads(SweepResult& result) {
  std::map<std::pair<std::size_t, std::size_t>, ExpectedMeanLoads> table;
  for (const auto& c : result.cases) {
    if (!c.mean_loads) continue;
    auto& e = table[{c.key.speed, c.key.heading}];
    e.speed = c.speed;
    e.heading_deg = c.heading_deg;
    e.probability += c.probability;
    e.expected.added_resistance += c.probability * c.mean_loads->added_resistance;
    e.expected.drift_force_y_reflection += c.probability * c.mean_loads->drift_force_y_reflection;
    e.expected.drift_moment_z_reflection += c.probability * c.mean_loads->drift_moment_z_reflection;
  }
  for (auto& [key, e] : table) {
    if (!(e.probability > 0.0)) continue;
    e.expected.added_resistance /= e.probability;
    e.expected.drift_force_y_reflection /= e.probability;
    e.expected.drift_moment_z_reflection /= e.probability;
    // The cells' share of the scatter diagram: the cases carry the heading's and speed's shares too.
    e.probability *= static_cast<double>(result.plan.speeds.size()) / result.plan.heading_probabilities[key.second];
    result.expected_mean_loads.push_back(e);
  }
}

void check_response_names(const SweepSpec& spec, const SweepResult& result) {
  std::set<std::string> available;
  for (const auto& r : result.cases.front().responses) available.insert(r.quantity);
  IssueList issues;
  const std::string names = fmt::format("{}", fmt::join(available, ", "));
  for (std::size_t k = 0; k < spec.criteria.size(); ++k) {
    if (!available.count(spec.criteria[k].response)) {
      issues.add({result.case_source, 0, fmt::format("sweep.criteria[{}].response", k + 1), spec.criteria[k].response, "not a response of this case: " + names});
    }
  }
  for (const auto& name : spec.long_term) {
    if (!available.count(name)) issues.add({result.case_source, 0, "sweep.long_term", name, "not a response of this case: " + names});
  }
  issues.throw_if_any();
}

}  // namespace

double long_term_exceedance(const std::vector<SweepCaseResult>& cases, const std::string& quantity, const std::string& branch, double x,
                            bool empirical) {
  double weighted = 0.0, total = 0.0;
  for (const auto& c : cases) {
    const auto* r = find_response(c, quantity);
    if (r == nullptr) continue;
    const double w = c.probability * r->upcrossing_rate;
    if (!(w > 0.0)) continue;
    total += w;
    weighted += w * short_term_exceedance(*r, branch, x, empirical);
  }
  return total > 0.0 ? weighted / total : 0.0;
}

void assemble_sweep(const SweepSpec& spec, SweepResult& result) {
  std::sort(result.cases.begin(), result.cases.end(), [](const auto& a, const auto& b) { return a.key < b.key; });
  for (auto& c : result.cases) {
    for (auto& r : c.responses) {
      std::sort(r.positive_peaks.begin(), r.positive_peaks.end());
      std::sort(r.negative_peaks.begin(), r.negative_peaks.end());
    }
  }
  result.long_term.clear();
  result.exceedance_curves.clear();
  result.operability.clear();
  result.expected_mean_loads.clear();
  if (result.cases.empty()) return;
  check_response_names(spec, result);
  long_term_levels(spec, result);
  operability(spec, result);
  expected_mean_loads(result);
  if (result.plan.left_out_probability > 0.0) {
    result.warnings.push_back(fmt::format("cells below minimum_probability ({:g}) were left out: {:.3g} % of the scatter diagram",
                                          spec.minimum_probability, 100.0 * result.plan.left_out_probability));
  }
}

}  // namespace seastrip::scenario
