#pragma once
// What every subcommand shares: errors become one line each on stderr and a documented exit code.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"

namespace seastrip::apps {

/// Runs `command` and maps failures to exit codes: 2 invalid input (every issue, one line each),
/// 3 numerical failure, 4 anything else (I/O).
template <class Command>
int run_reporting_errors(Command&& command) {
  try {
    return command();
  } catch (const InputError& error) {
    for (const auto& issue : error.issues()) fmt::print(stderr, "error: {}\n", issue.to_string());
    return 2;
  } catch (const NumericalError& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 3;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 4;
  }
}

/// Output paths from the command line (or, when none was given, the case file's list), each
/// checked to end in .csv or .nc; `fallback` when both are empty.
inline std::vector<std::filesystem::path> checked_outputs(const std::vector<std::string>& command_line,
                                                          const std::vector<std::string>& from_case,
                                                          const std::string& case_source, const char* fallback,
                                                          IssueList& issues) {
  std::vector<std::filesystem::path> outputs;
  for (const auto& out : command_line.empty() ? from_case : command_line) {
    const auto extension = std::filesystem::path(out).extension().string();
    if (extension != ".csv" && extension != ".nc") {
      issues.add({command_line.empty() ? case_source : "--out", 0, "output file", out,
                  "output files must end in .csv or .nc"});
    }
    outputs.emplace_back(out);
  }
  if (outputs.empty()) outputs.emplace_back(fallback);
  return outputs;
}

}  // namespace seastrip::apps
