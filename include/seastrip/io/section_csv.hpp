#pragma once
/// \file
/// Reading section offsets from a two-column text file.
///
/// Format: one point per line, `y,z` in metres (comma, semicolon, tab or spaces between the
/// columns). Blank lines and lines starting with '#' are ignored; one header line of non-numeric
/// names (e.g. `y,z`) is allowed before the first point. Every malformed line is reported, with
/// its number, in a single seastrip::InputError.

#include <filesystem>
#include <string>

#include "seastrip/geometry/section.hpp"

namespace seastrip::io {

/// Reads the offsets of `path`; `symmetric_half` selects a half-section (see geometry::Section).
[[nodiscard]] geometry::SectionInput read_section_csv(const std::filesystem::path& path,
                                                      bool symmetric_half);

/// Parses offsets from text (`source` names it in messages).
[[nodiscard]] geometry::SectionInput parse_section_csv(const std::string& text, const std::string& source,
                                                       bool symmetric_half);

}  // namespace seastrip::io
