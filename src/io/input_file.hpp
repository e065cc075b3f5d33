#pragma once
// Private to the io module: every input file is read through here, so that a path to a
// directory, a device (/dev/zero), a pipe or a huge file is refused with a clear error instead
// of hanging or exhausting the memory.
#include <filesystem>
#include <optional>
#include <string>

namespace seastrip::io::detail {

/// Largest input file [bytes] (offsets, cases, databases: far below this).
inline constexpr std::uintmax_t input_file_bytes = 256u * 1024u * 1024u;

/// The whole text of `path`, described as `what` ("case file", "hull file") in messages.
/// Throws InputError when it is missing, not a regular file, larger than input_file_bytes or
/// unreadable.
std::string read_input_file(const std::filesystem::path& path, const std::string& what);

/// Checks that `path` exists, is a regular file and is at most input_file_bytes (for readers that
/// open the file themselves, netCDF); throws InputError otherwise.
void check_input_file(const std::filesystem::path& path, const std::string& what);

/// The same, or none when the file does not exist (optional siblings of a WAMIT .1 file).
std::optional<std::string> read_input_file_if_present(const std::filesystem::path& path, const std::string& what);

}  // namespace seastrip::io::detail
