#pragma once
/// \file
/// What a time-domain run noticed and the user should know, each with when it happened and what
/// to do (the Diagnostics every time-domain result carries). The checks that produce them live
/// in timedomain/physics_checks.hpp, as Capytaine keeps its problem checks apart from its solver.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace seastrip::timedomain {

struct Warning {
  /// First time it happened [s]; NaN for the set-up (before t = 0).
  double time = std::numeric_limits<double>::quiet_NaN();
  std::string what;  ///< what happened ("the deck edge went under water")
  std::string hint;  ///< what to do about it
  long count = 1;    ///< how often (force evaluations, stations, components)
  /// "t = 4.943 s: what (hint)", or "what (hint)" for the set-up.
  [[nodiscard]] std::string line() const;
};

struct Diagnostics {
  std::vector<Warning> warnings;
  void warn(double time, std::string what, std::string hint, long count = 1) {
    warnings.push_back({time, std::move(what), std::move(hint), count});
  }
  void append(const Diagnostics& other) { warnings.insert(warnings.end(), other.warnings.begin(), other.warnings.end()); }
  [[nodiscard]] bool empty() const noexcept { return warnings.empty(); }
  /// One line per warning (Warning::line), for a console or a file.
  [[nodiscard]] std::vector<std::string> lines() const;
  bool operator==(const Diagnostics&) const = default;
};

inline bool operator==(const Warning& a, const Warning& b) {
  const bool same_time = (std::isnan(a.time) && std::isnan(b.time)) || a.time == b.time;
  return same_time && a.what == b.what && a.hint == b.hint && a.count == b.count;
}

}  // namespace seastrip::timedomain
