#pragma once
// Private to the io module: appending formatted text to a report.
#include <fmt/format.h>

#include <iterator>
#include <string>
#include <utility>

namespace seastrip::io::detail {

template <class... Args>
void put(std::string& out, fmt::format_string<Args...> format, Args&&... args) {
  fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
}

}  // namespace seastrip::io::detail
