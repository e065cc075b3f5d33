#include "input_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "seastrip/core/error.hpp"

namespace seastrip::io::detail {

namespace {

// False when the file does not exist; throws when it is not a regular file of a sensible size.
bool acceptable(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) return false;
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError({{path.string(), 0, "", "", fmt::format("the {} is not a regular file (a directory, device or pipe?)", what)}});
  }
  const auto size = std::filesystem::file_size(path, error);
  if (!error && size > input_file_bytes) {
    throw InputError({{path.string(), 0, "", fmt::format("{} bytes", size),
                       fmt::format("the {} is larger than {} MB: not an input of this program?", what, input_file_bytes >> 20)}});
  }
  return true;
}

}  // namespace

void check_input_file(const std::filesystem::path& path, const std::string& what) {
  if (!acceptable(path, what)) throw InputError({{path.string(), 0, "", "", fmt::format("cannot open the {} (does it exist?)", what)}});
}

std::optional<std::string> read_input_file_if_present(const std::filesystem::path& path, const std::string& what) {
  if (!acceptable(path, what)) return std::nullopt;
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError({{path.string(), 0, "", "", fmt::format("cannot open the {} (permissions?)", what)}});
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::string read_input_file(const std::filesystem::path& path, const std::string& what) {
  auto text = read_input_file_if_present(path, what);
  if (!text) throw InputError({{path.string(), 0, "", "", fmt::format("cannot open the {} (does it exist?)", what)}});
  return std::move(*text);
}

}  // namespace seastrip::io::detail
