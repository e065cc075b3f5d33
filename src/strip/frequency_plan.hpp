#pragma once
// The encounter frequencies at which compute_hydrodynamics solves the sections of a ship for a set
// of conditions, and each condition's interpolation weights on them.
#include <cstddef>
#include <utility>
#include <vector>

namespace seastrip::strip::detail {

struct NodeWeight {
  std::size_t condition = 0;
  double weight = 0.0;
};

struct FrequencyPlan {
  std::vector<double> nodes;  ///< |omega_e| [rad/s] the sections are solved at, ascending
  std::vector<std::vector<NodeWeight>> node_conditions;  ///< per node: the conditions it serves
  /// Per condition: (node, weight) pairs summing to 1; empty for a rejected condition.
  std::vector<std::vector<std::pair<std::size_t, double>>> condition_nodes;
};

/// Every distinct |omega_e| when there are at most `grid_count` of them, else a geometric grid of
/// `grid_count` frequencies spanning them with linear weights in ln(omega_e).
/// `encounter_abs[c]` is |omega_e| of condition c; conditions with !valid[c] get no nodes.
[[nodiscard]] FrequencyPlan plan_section_frequencies(const std::vector<double>& encounter_abs, const std::vector<bool>& valid,
                                                     std::size_t grid_count);

}  // namespace seastrip::strip::detail
