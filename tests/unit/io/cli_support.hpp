#pragma once
// Running the seastrip program from tests: its output, exit status and scratch files.
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace seastrip::testing {

struct Run {
  int status = 0;
  std::string output;  ///< stdout and stderr together
};

/// Runs `seastrip ARGUMENTS` (the binary built with the tests).
inline Run run(const std::string& arguments) {
  const std::string command = std::string(SEASTRIP_BINARY) + " " + arguments + " 2>&1";
  Run result;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline std::string read(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

/// The contents of an output CSV after its provenance comment ("# seastrip VERSION (git ...)"),
/// which must be its first line.
inline std::string read_csv(const std::filesystem::path& path) {
  const std::string text = read(path);
  if (text.rfind("# seastrip ", 0) != 0) return "(no provenance line) " + text;
  return text.substr(text.find('\n') + 1);
}

/// A path in a per-process scratch directory (ctest runs every test in its own process).
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("seastrip_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// scratch(name) emptied: a directory that does not exist yet (a cache's first run).
inline std::filesystem::path fresh_scratch(const std::string& name) {
  const auto path = scratch(name);
  std::filesystem::remove_all(path);
  return path;
}

}  // namespace seastrip::testing
