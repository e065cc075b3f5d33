#include "seastrip/memory/database_memory.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "seastrip/core/error.hpp"
#include "seastrip/memory/ship_memory.hpp"

namespace seastrip::memory {
namespace {

ShipRadiationData radiation_data(const hydrodb::HydrodynamicDatabase& d, const strip::Matrix6& infinite_added_mass, double length) {
  ShipRadiationData data;
  data.omegas = d.omegas;
  data.added_mass = d.added_mass;
  data.damping = d.damping;
  data.infinite.added_mass = infinite_added_mass;
  data.length = length;
  return data;
}

// Ogilvie (1964): A(inf) = A(omega) - [A_model(omega) with A(inf) = 0], averaged over omega.
strip::Matrix6 ogilvie_infinite_added_mass(const hydrodb::HydrodynamicDatabase& d, const ShipRetardation& without, double& residual) {
  std::vector<strip::Matrix6> estimates;
  strip::Matrix6 mean = strip::Matrix6::Zero();
  for (std::size_t i = 0; i < d.omegas.size(); ++i) {
    estimates.push_back(d.added_mass[i] - without.rebuilt_added_mass(d.omegas[i]));
    mean += estimates.back() / static_cast<double>(d.omegas.size());
  }
  residual = 0.0;
  for (int k = 0; k < 6; ++k) {
    double scale = 0.0;
    for (const auto& a : d.added_mass) scale = std::max(scale, std::abs(a(k, k)));
    if (scale == 0.0) continue;
    for (const auto& e : estimates) residual = std::max(residual, std::abs(e(k, k) - mean(k, k)) / scale);
  }
  return mean;
}

// Entries whose damping has not started to decay at the database's last frequencies: |B| larger
// at the last frequency than at the start of the last 15 % of the grid and still above 5 % of
// the entry's peak. Their tail beyond the grid is a guess, and so are their K(t) and the A(omega)
// the time domain rebuilds from it (with A(inf) from the file, a constant offset).
std::vector<std::string> undecayed_damping(const hydrodb::HydrodynamicDatabase& d, double length) {
  static const char* const mode[] = {"1", "2", "3", "4", "5", "6"};
  const std::size_t n = d.omegas.size();
  const std::size_t window_start = n - std::max<std::size_t>(3, (n * 15 + 99) / 100);
  double overall = 0.0;
  const auto unit = [&](int k, int j) { return (k >= 3 ? length : 1.0) * (j >= 3 ? length : 1.0); };
  for (const auto& b : d.damping) {
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) overall = std::max(overall, std::abs(b(k, j)) / unit(k, j));
    }
  }
  std::vector<std::string> entries;
  for (int k = 0; k < 6; ++k) {
    for (int j = k; j < 6; ++j) {
      double peak = 0.0;
      for (const auto& b : d.damping) peak = std::max(peak, std::abs(b(k, j)));
      const double last = std::abs(d.damping.back()(k, j));
      if (peak / unit(k, j) < 1e-3 * overall || last < 0.05 * peak) continue;
      if (last > std::abs(d.damping[window_start](k, j))) entries.push_back(fmt::format("B{}{}", mode[k], mode[j]));
    }
  }
  return entries;
}

}  // namespace

void DatabaseMemoryOptions::validate(const std::string& source) const {
  IssueList issues;
  if (!(time_step > 0.0) || !std::isfinite(time_step)) issues.add({source, 0, "time_step", fmt::format("{}", time_step), "must be > 0"});
  if (!(relative_cutoff > 0.0 && relative_cutoff < 0.5)) issues.add({source, 0, "relative_cutoff", fmt::format("{}", relative_cutoff), "must be in (0, 0.5)"});
  if (!(window >= 0.0)) issues.add({source, 0, "window", fmt::format("{}", window), "must be >= 0"});
  if (!(length > 0.0)) issues.add({source, 0, "length", fmt::format("{}", length), "must be > 0"});
  issues.throw_if_any();
}

DatabaseMemory database_memory(const hydrodb::HydrodynamicDatabase& d, const DatabaseMemoryOptions& options) {
  options.validate();
  if (d.omegas.size() < 8) {
    throw InputError({{d.source, 0, "omega", std::to_string(d.omegas.size()),
                       "the radiation memory needs the damping at 8 or more frequencies"}});
  }
  RetardationOptions retardation;
  retardation.time_step = options.time_step;
  retardation.relative_cutoff = options.relative_cutoff;
  retardation.maximum_time = options.window;
  DatabaseMemory out;
  strip::Matrix6 infinite = strip::Matrix6::Zero();
  if (d.infinite_frequency_added_mass) {
    infinite = *d.infinite_frequency_added_mass;
    out.infinite_from_database = true;
  } else {
    const ShipRetardation without(radiation_data(d, strip::Matrix6::Zero(), options.length), retardation);
    infinite = ogilvie_infinite_added_mass(d, without, out.ogilvie_residual);
    if (out.ogilvie_residual > 0.05) {
      out.warnings.push_back(fmt::format("A(inf) from Ogilvie's relation varies by {:.1f} % over the database's frequencies "
                                         "(too few frequencies, or too low a highest one?); give the PER = 0 rows",
                                         100.0 * out.ogilvie_residual));
    }
  }
  if (const auto entries = undecayed_damping(d, options.length); !entries.empty()) {
    out.warnings.push_back(fmt::format("{} still grow at the database's last frequency ({:g} rad/s): the memory's tail beyond it is a "
                                       "guess, and the A(omega) the time domain rebuilds from B and A(inf) may differ from the file's "
                                       "(see the Kramers-Kronig error); give the database up to where the damping decays",
                                       fmt::join(entries, ", "), d.omegas.back()));
  }
  const auto data = radiation_data(d, infinite, options.length);
  const ShipRetardation memory(data, retardation);
  for (const auto& e : memory.kramers_kronig(data, d.omegas.front())) {
    if (e.k != e.j) continue;
    out.kramers_kronig_damping = std::max(out.kramers_kronig_damping, e.damping);
    out.kramers_kronig_added_mass = std::max(out.kramers_kronig_added_mass, e.added_mass);
  }
  out.kernels.time_step = memory.time_step();
  out.kernels.infinite.added_mass = infinite;
  out.kernels.velocity.assign(memory.samples(), strip::Matrix6::Zero());
  for (std::size_t n = 0; n < memory.samples(); ++n) {
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) {
        if (memory.active(k, j)) out.kernels.velocity[n](k, j) = memory.sample(k, j, n);
      }
    }
  }
  return out;
}

}  // namespace seastrip::memory
