#pragma once
/// \file
/// Evenly spaced values written as "START:STOP:COUNT" (both ends included), as the command line
/// (`--omega 0.2:2.0:46`, `--heel 0:80:17`) and the case files (`omega = "0.2:2.0:46"`) give them.

#include <string>
#include <vector>

namespace seastrip::io {

/// COUNT values from START to STOP inclusive; `positive` also requires START, STOP > 0 (for
/// frequencies). Throws InputError naming `source` (an option or a case key) and the field
/// (START, STOP, COUNT) for malformed text, COUNT < 1 or > 100000, or STOP < START.
[[nodiscard]] std::vector<double> parse_range(const std::string& text, const std::string& source, bool positive);

}  // namespace seastrip::io
