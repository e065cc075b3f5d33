#pragma once
// Private to the io module: appending formatted text to a report.
#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <string>
#include <utility>

namespace seastrip::io::detail {

template <class... Args>
void put(std::string& out, fmt::format_string<Args...> format, Args&&... args) {
  fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
}

/// "deep water" or "water depth h = 12 m" for the reports.
inline std::string water_depth_text(double depth) {
  return std::isfinite(depth) ? fmt::format("water depth h = {:g} m", depth) : std::string("deep water");
}

}  // namespace seastrip::io::detail
