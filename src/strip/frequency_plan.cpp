#include "frequency_plan.hpp"

#include <algorithm>
#include <cmath>

namespace seastrip::strip::detail {

FrequencyPlan plan_section_frequencies(const std::vector<double>& encounter_abs, const std::vector<bool>& valid,
                                       std::size_t grid_count) {
  const std::size_t n_conditions = encounter_abs.size();
  std::vector<double> needed;
  for (std::size_t c = 0; c < n_conditions; ++c) {
    if (valid[c]) needed.push_back(encounter_abs[c]);
  }
  std::sort(needed.begin(), needed.end());
  needed.erase(std::unique(needed.begin(), needed.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }),
               needed.end());
  FrequencyPlan plan;
  plan.condition_nodes.resize(n_conditions);
  if (needed.size() <= grid_count) {
    plan.nodes = needed;
    for (std::size_t c = 0; c < n_conditions; ++c) {
      if (!valid[c]) continue;
      const auto it = std::lower_bound(plan.nodes.begin(), plan.nodes.end(), encounter_abs[c] * (1.0 - 1e-12));
      plan.condition_nodes[c].push_back({static_cast<std::size_t>(it - plan.nodes.begin()), 1.0});
    }
  } else {
    const double lo = std::log(needed.front());
    const double hi = std::log(needed.back());
    const double steps = static_cast<double>(grid_count - 1);
    for (std::size_t j = 0; j < grid_count; ++j) plan.nodes.push_back(std::exp(lo + (hi - lo) * static_cast<double>(j) / steps));
    plan.nodes.front() = needed.front();
    plan.nodes.back() = needed.back();
    for (std::size_t c = 0; c < n_conditions; ++c) {
      if (!valid[c]) continue;
      // Linear interpolation in ln(omega_e) between the two nodes either side (the grid step is
      // a few per cent, over which a(omega), b(omega) and the forces are smooth; tested against
      // exact solves in tests/unit/strip).
      const double u = (std::log(encounter_abs[c]) - lo) / (hi - lo) * steps;
      const auto first = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, steps - 1.0));
      const double t = u - double(first);
      plan.condition_nodes[c].push_back({first, 1.0 - t});
      plan.condition_nodes[c].push_back({first + 1, t});
    }
  }
  plan.node_conditions.resize(plan.nodes.size());
  for (std::size_t c = 0; c < n_conditions; ++c) {
    for (const auto& [node, w] : plan.condition_nodes[c]) plan.node_conditions[node].push_back({c, w});
  }
  return plan;
}

}  // namespace seastrip::strip::detail
