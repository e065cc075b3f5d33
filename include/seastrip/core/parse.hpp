#pragma once
/// \file
/// Strict number parsing for input files and options.

#include <charconv>
#include <string_view>

namespace seastrip {

/// Parses the whole of `text` as a floating-point number (an optional leading '+' allowed; no
/// surrounding spaces). Returns false for empty text, trailing characters or out-of-range values.
/// "nan" and "inf" parse; callers that need finite values check std::isfinite.
[[nodiscard]] inline bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace seastrip
