#pragma once
/// \file
/// What every scenario shares: the environment, the kind of waves, progress reports and the
/// analyses a scenario can be validated for.
///
/// A scenario is a typed description of one case, the same tables and keys as a case file
/// (docs/user-guide.md), in SI units, with enums where a case file has a choice of names
/// (their spellings are the enum tables, core/enum_names.hpp). `validate()` reports every
/// problem at once as an InputError whose issues name the key (`simulation.duration`,
/// `sea_states[2].hs`: arrays of tables are numbered from 1) and the rule; the case-file reader
/// adds the file and line. The functions that run a scenario (scenario/section.hpp,
/// scenario/ship.hpp) hold the run policies (default frequency grids, time steps, ramps,
/// statistics windows) that used to live in the command-line program, so a C++ program, the
/// command line and the bindings run the same case the same way.

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "seastrip/core/constants.hpp"
#include "seastrip/core/enum_names.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/waves/finite_depth.hpp"

namespace seastrip::scenario {

/// [environment]: the water, its depth and gravity.
struct Environment {
  double water_density = default_water_density;  ///< rho [kg/m^3]
  double gravity = default_gravity;              ///< g [m/s^2]
  /// h [m] over a flat bottom (`water_depth`); infinite (the default, or `inf` in a case file) is
  /// deep water. Frequency-domain analyses only: the time domain is deep water.
  double water_depth = waves::deep_water;
  [[nodiscard]] bool finite_depth() const noexcept { return water_depth < waves::deep_water; }
};

/// Regular waves (one component) or an irregular sea (components from a spectrum).
enum class WaveKind { regular, irregular };

/// A stage of a long computation: `done` of `total` (section solves, frequencies, or seconds of
/// simulated time) finished. Reports arrive in order; the last one of a stage has done == total.
struct ProgressReport {
  const char* stage = "";  ///< "section hydrodynamics", "radiation memory", "time stepping", ...
  double done = 0.0;
  double total = 0.0;
  const char* unit = "";   ///< what done and total count: "section solves" (a station at a frequency), "frequencies", "s"
};
/// Never called concurrently; during the parallel section solves, from whichever of their threads
/// finished a task (a callback that needs its own thread must hand the report over). May be empty.
using Progress = std::function<void(const ProgressReport&)>;

/// Adds the issues of `check()` (an InputError) to `issues` with `prefix` in front of each
/// field, so that a component's own validation ("panels") reads as the case key
/// ("numerics.panels"); a field found in `rename` becomes the key given there instead. The
/// issues keep their source and line (a hull file's station keeps its file and line).
template <class Check>
void collect_prefixed(IssueList& issues, const std::string& prefix, Check&& check,
                      const std::vector<std::pair<std::string, std::string>>& rename = {}) {
  try {
    check();
  } catch (const InputError& error) {
    for (auto issue : error.issues()) {
      const auto renamed = std::find_if(rename.begin(), rename.end(), [&](const auto& r) { return r.first == issue.field; });
      issue.field = renamed != rename.end() ? renamed->second : prefix + issue.field;
      issues.add(std::move(issue));
    }
  }
}

}  // namespace seastrip::scenario

template <>
struct seastrip::EnumNames<seastrip::scenario::WaveKind> {
  using E = scenario::WaveKind;
  static constexpr std::array<EnumName<E>, 2> table{{{E::regular, "regular"}, {E::irregular, "irregular"}}};
};
