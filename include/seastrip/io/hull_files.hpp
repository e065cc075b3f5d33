#pragma once
/// \file
/// Reading hull offsets: seastrip's native CSV and Journee's SEAWAY offsets format.
///
/// Both give half-breadth offsets of a port/starboard symmetric hull in the hull-definition
/// frame of geometry/hull.hpp: x forward from the aft perpendicular, y half-breadth, z above base.
///
/// Native CSV: header `station,x,y,z`, then one row per offset point; the rows of a station are
/// consecutive, run from the keel up to the deck and share the same x; `station` is a label.
/// Lines starting with '#' are comments.
///
/// SEAWAY (as read; Journee & Adegeest 2003; examples/s175/README.md): line 1 a format
/// number; line 2 the title; line 3 the depth of the offsets, an ignored value, Lpp and an ignored
/// value; then the number N of station intervals and their N widths [m]; a flag (ignored); then
/// N + 1 stations aft to forward, each `station_number n value` (value ignored) followed by n + 1
/// pairs (z above base, half-breadth y). Station x positions are the cumulative interval widths,
/// shifted so that they best match station_number * Lpp / 20 (the 0-20 station scale); a
/// station number more than 0.1 station away from its position is an error.

#include <filesystem>
#include <string>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/geometry/hull.hpp"

namespace seastrip::io {

/// Reads a native hull CSV; `length_between_perpendiculars` [m] > 0 (the CSV does not carry it).
[[nodiscard]] geometry::HullInput read_hull_csv(const std::filesystem::path& path, double length_between_perpendiculars);
[[nodiscard]] geometry::HullInput parse_hull_csv(const std::string& text, const std::string& source,
                                                 double length_between_perpendiculars);

/// Reads a SEAWAY offsets file.
[[nodiscard]] geometry::HullInput read_seaway_hull(const std::filesystem::path& path);
[[nodiscard]] geometry::HullInput parse_seaway_hull(const std::string& text, const std::string& source);

/// Writes a hull's offsets as native CSV (for checking a conversion).
[[nodiscard]] std::string format_hull_csv(const geometry::Hull& hull);

/// The hull file formats (`hull.format`; by default from the extension: .csv native, else SEAWAY).
enum class HullFormat { seaway, csv };

}  // namespace seastrip::io

template <>
struct seastrip::EnumNames<seastrip::io::HullFormat> {
  using E = io::HullFormat;
  static constexpr std::array<EnumName<E>, 2> table{{{E::seaway, "seaway"}, {E::csv, "csv"}}};
};
