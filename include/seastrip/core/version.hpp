#pragma once
/// \file
/// The version of seastrip, written into `seastrip --version` and into every output file (CSV
/// header comment, netCDF global attributes `source` and `history`), so that a result can be
/// traced to the code that made it.

#include <string>

namespace seastrip {

/// The release version, MAJOR.MINOR.PATCH (CMake's project version).
[[nodiscard]] const char* version() noexcept;
/// `git describe --tags --always --dirty` of the checkout the library was built from ("unknown"
/// outside a git checkout); "-dirty" marks uncommitted changes.
[[nodiscard]] const char* git_describe() noexcept;
/// "seastrip 0.2.0 (git 62346b3)".
[[nodiscard]] inline std::string version_string() {
  return std::string("seastrip ") + version() + " (git " + git_describe() + ")";
}

}  // namespace seastrip
