#include "seastrip/hydrodb/database.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seastrip/core/error.hpp"

namespace seastrip::hydrodb {
namespace {

constexpr double relative_tolerance = 1e-9;

// The bracket [i, i + 1] of `x` in the ascending `nodes` and the weight of node i + 1; a
// single node (or x on the last one) gives weight 0 at its index.
std::pair<std::size_t, double> bracket(const std::vector<double>& nodes, double x) {
  if (nodes.size() == 1 || x >= nodes.back()) return {nodes.size() - 1, 0.0};
  if (x <= nodes.front()) return {0, 0.0};
  const auto upper = std::upper_bound(nodes.begin(), nodes.end(), x);
  const auto i = static_cast<std::size_t>(upper - nodes.begin()) - 1;
  return {i, (x - nodes[i]) / (nodes[i + 1] - nodes[i])};
}

bool in_range(const std::vector<double>& nodes, double x, double scale) {
  const double slack = relative_tolerance * scale;
  return !nodes.empty() && x >= nodes.front() - slack && x <= nodes.back() + slack;
}

// The heading as an angle in [first, first + 360) of the database's headings.
double wrapped_heading(const HydrodynamicDatabase& d, double heading_deg) {
  if (d.headings_deg.empty()) return heading_deg;
  double h = std::fmod(heading_deg - d.headings_deg.front(), 360.0);
  if (h < 0.0) h += 360.0;
  // 360 - epsilon is the first heading again.
  if (360.0 - h < 1e-9) h = 0.0;
  return d.headings_deg.front() + h;
}

void check_ascending(IssueList& issues, const std::string& source, const char* name, const std::vector<double>& values) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) {
      issues.add({source, 0, name, fmt::format("{:g} after {:g}", values[i], values[i - 1]), "must be strictly ascending"});
      return;
    }
  }
}

}  // namespace

void HydrodynamicDatabase::validate() const {
  IssueList issues;
  const std::string& s = source;
  if (!(water_density > 0.0) || !std::isfinite(water_density)) issues.add({s, 0, "rho", fmt::format("{}", water_density), "must be > 0"});
  if (!(gravity > 0.0) || !std::isfinite(gravity)) issues.add({s, 0, "g", fmt::format("{}", gravity), "must be > 0"});
  if (!(water_depth > 0.0)) issues.add({s, 0, "water_depth", fmt::format("{}", water_depth), "must be > 0 (infinite: deep water)"});
  if (omegas.empty()) issues.add({s, 0, "omega", "", "the database has no wave frequencies"});
  if (headings_deg.empty()) issues.add({s, 0, "wave_direction", "", "the database has no wave headings (no exciting forces)"});
  for (double w : omegas) {
    if (!(w > 0.0) || !std::isfinite(w)) issues.add({s, 0, "omega", fmt::format("{}", w), "frequencies must be finite and > 0"});
  }
  for (double h : headings_deg) {
    if (!std::isfinite(h)) issues.add({s, 0, "heading", fmt::format("{}", h), "headings must be finite"});
  }
  check_ascending(issues, s, "omega", omegas);
  check_ascending(issues, s, "heading", headings_deg);
  if (added_mass.size() != omegas.size() || damping.size() != omegas.size()) {
    issues.add({s, 0, "added_mass / damping", fmt::format("{} / {}", added_mass.size(), damping.size()),
                fmt::format("one matrix per frequency ({})", omegas.size())});
  }
  const std::size_t forces = omegas.size() * headings_deg.size();
  if (excitation.size() != forces) issues.add({s, 0, "excitation", std::to_string(excitation.size()), fmt::format("needs {} (frequencies x headings)", forces)});
  if (froude_krylov.size() != diffraction.size() || (!froude_krylov.empty() && froude_krylov.size() != forces)) {
    issues.add({s, 0, "Froude-Krylov / diffraction", fmt::format("{} / {}", froude_krylov.size(), diffraction.size()),
                fmt::format("give both parts for every frequency and heading ({}) or neither", forces)});
  }
  for (std::size_t i = 0; i < std::min(omegas.size(), std::min(added_mass.size(), damping.size())); ++i) {
    if (!added_mass[i].allFinite() || !damping[i].allFinite()) {
      issues.add({s, 0, "added_mass / damping", fmt::format("omega {:g} rad/s", omegas[i]), "values must be finite"});
    }
    for (int k = 0; k < 6; ++k) {
      if (damping[i](k, k) < -1e-9 * std::max(1.0, damping[i].cwiseAbs().maxCoeff())) {
        issues.add({s, 0, fmt::format("damping ({},{})", k + 1, k + 1), fmt::format("{:.6g} at omega {:g} rad/s", damping[i](k, k), omegas[i]),
                    "radiation damping cannot be negative (energy radiated away); check the file's sign convention"});
      }
    }
  }
  const auto finite_forces = [&](const std::vector<Vector6c>& values, const char* name) {
    for (const auto& x : values) {
      if (!x.allFinite()) {
        issues.add({s, 0, name, "", "values must be finite"});
        return;
      }
    }
  };
  finite_forces(excitation, "excitation");
  finite_forces(froude_krylov, "Froude-Krylov");
  finite_forces(diffraction, "diffraction");
  for (const auto* m : {&infinite_frequency_added_mass, &zero_frequency_added_mass, &hydrostatic_stiffness, &inertia_matrix}) {
    if (*m && !(*m)->allFinite()) issues.add({s, 0, "matrix", "", "values must be finite"});
  }
  issues.throw_if_any();
}

bool covers(const HydrodynamicDatabase& d, double omega, double heading_deg) {
  const double heading = wrapped_heading(d, heading_deg);
  return in_range(d.omegas, omega, d.omegas.empty() ? 1.0 : d.omegas.back()) && in_range(d.headings_deg, heading, 360.0);
}

std::pair<Matrix6, Matrix6> radiation_at(const HydrodynamicDatabase& d, double omega) {
  if (!in_range(d.omegas, omega, d.omegas.empty() ? 1.0 : d.omegas.back())) {
    throw InputError({{d.source, 0, "omega", fmt::format("{:g} rad/s", omega),
                       d.omegas.empty() ? std::string("the database has no frequencies")
                                        : fmt::format("outside the database's frequencies, {:g} to {:g} rad/s", d.omegas.front(), d.omegas.back())}});
  }
  const auto [i, w] = bracket(d.omegas, omega);
  if (w == 0.0) return {d.added_mass[i], d.damping[i]};
  return {(1.0 - w) * d.added_mass[i] + w * d.added_mass[i + 1], (1.0 - w) * d.damping[i] + w * d.damping[i + 1]};
}

Coefficients interpolate(const HydrodynamicDatabase& d, double omega, double heading_deg) {
  Coefficients c;
  std::tie(c.added_mass, c.damping) = radiation_at(d, omega);
  const double heading = wrapped_heading(d, heading_deg);
  if (!in_range(d.headings_deg, heading, 360.0)) {
    throw InputError({{d.source, 0, "heading", fmt::format("{:g} deg", heading_deg),
                       fmt::format("outside the database's headings, {:g} to {:g} deg", d.headings_deg.front(), d.headings_deg.back())}});
  }
  // (not structured bindings: the lambda below captures them)
  const auto omega_bracket = bracket(d.omegas, omega);
  const auto heading_bracket = bracket(d.headings_deg, heading);
  const std::size_t i = omega_bracket.first, j = heading_bracket.first;
  const double wi = omega_bracket.second, wj = heading_bracket.second;
  // Bilinear in (omega, heading) on the real and imaginary parts.
  const auto blend = [&](const std::vector<Vector6c>& values) {
    const auto at = [&](std::size_t a, std::size_t b) -> const Vector6c& { return values[d.index(a, b)]; };
    const std::size_t i1 = wi == 0.0 ? i : i + 1, j1 = wj == 0.0 ? j : j + 1;
    return Vector6c((1.0 - wi) * ((1.0 - wj) * at(i, j) + wj * at(i, j1)) + wi * ((1.0 - wj) * at(i1, j) + wj * at(i1, j1)));
  };
  c.excitation = blend(d.excitation);
  if (d.has_force_parts()) {
    c.froude_krylov = blend(d.froude_krylov);
    c.diffraction = blend(d.diffraction);
  }
  return c;
}

}  // namespace seastrip::hydrodb
