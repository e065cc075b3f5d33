#pragma once
// What every subcommand shares: errors become one line each on stderr and a documented exit code.
#include <fmt/format.h>

#include <exception>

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

}  // namespace seastrip::apps
