#pragma once
// What every subcommand shares: errors become one line each on stderr and a documented exit code;
// progress on stderr with the elapsed time and an estimate of the time left; output names.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/scenario/common.hpp"

namespace seastrip::apps {

/// The stage the command is in ("reading the input", then the library's progress stages), for
/// the message of an out-of-memory failure.
inline std::string& current_stage() {
  static std::string stage = "reading the input";
  return stage;
}

/// Runs `command` and maps failures to exit codes: 2 invalid input (every issue, one line each),
/// 3 the computation failed (numerical trouble, or out of memory: with the stage), 4 anything
/// else (I/O).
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
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "error: out of memory during {}: make the case smaller (frequencies, stations, wave components, "
                       "duration over time step) or run it on a machine with more memory\n",
               current_stage());
    return 3;
  } catch (const std::exception& error) {
    fmt::print(stderr, "error: {}\n", error.what());
    return 4;
  }
}

/// Output paths from the command line (or, when none was given, the case file's list), each
/// checked to end in one of `extensions`; `fallback` when both are empty.
inline std::vector<std::filesystem::path> checked_outputs(const std::vector<std::string>& command_line,
                                                          const std::vector<std::string>& from_case,
                                                          const std::string& case_source, const char* fallback,
                                                          IssueList& issues,
                                                          const std::vector<std::string>& extensions = {".csv", ".nc"}) {
  std::vector<std::filesystem::path> outputs;
  for (const auto& out : command_line.empty() ? from_case : command_line) {
    const auto extension = std::filesystem::path(out).extension().string();
    if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end()) {
      std::string list;
      for (const auto& e : extensions) list += (list.empty() ? "" : " or ") + e;
      issues.add({command_line.empty() ? case_source : "--out", 0, "output file", out, "output files must end in " + list});
    }
    outputs.emplace_back(out);
  }
  if (outputs.empty()) outputs.emplace_back(fallback);
  return outputs;
}

inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
}

/// Progress of the library's stages on one stderr line, with the elapsed time and, once a tenth
/// of a stage is done, the estimated time left; on a terminal one line rewritten at most five
/// times a second, in a log a line every 5 s. Shown with --progress, or on a terminal unless --quiet.
class ProgressLine {
 public:
  ProgressLine(const char* command, bool progress_flag, bool quiet)
      : command_(command), terminal_(::isatty(STDERR_FILENO) != 0), show_(progress_flag || (!quiet && terminal_)) {}

  [[nodiscard]] scenario::Progress callback() {
    return [this](const scenario::ProgressReport& report) {
      if (current_stage() != report.stage) current_stage() = report.stage;
      if (show_) update(report);
    };
  }

 private:
  using Clock = std::chrono::steady_clock;

  void update(const scenario::ProgressReport& report) {
    const auto now = Clock::now();
    if (stage_ != report.stage) {
      stage_ = report.stage;
      stage_start_ = now;
      last_ = {};
    }
    const bool finished = report.done >= report.total;
    const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
    if (!finished && last_ != Clock::time_point{} && now - last_ < interval) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
    const double fraction = report.total > 0.0 ? report.done / report.total : 0.0;
    std::string eta;
    if (!finished && fraction >= 0.1) eta = fmt::format(", about {:.0f} s left", elapsed * (1.0 - fraction) / fraction);
    // On a terminal the line is rewritten in place (\x1b[K clears its old end); in a log, one line each.
    fmt::print(stderr, "{}{}: {} {:g}/{:g} {}, {:.1f} s{}{}", terminal_ ? "\r" : "", command_, report.stage, report.done,
               report.total, report.unit, elapsed, eta, terminal_ ? "\x1b[K" : "\n");
    if (finished && terminal_) fmt::print(stderr, "\n");
  }

  const char* command_;
  bool terminal_;
  bool show_;
  std::string stage_;
  Clock::time_point stage_start_{}, last_{};
};

}  // namespace seastrip::apps
