#pragma once
/// \file
/// Error types shared by every module.
///
/// Input errors are collected, not thrown one at a time: a reader or validator gathers every
/// problem it finds into an `InputIssue` list and throws one `InputError`, so the user sees all of
/// them at once. Each issue names where it came from (file, line, field), the offending value and
/// the rule it broke.

#include <stdexcept>
#include <string>
#include <vector>

namespace seastrip {

/// One problem with the user's input.
struct InputIssue {
  std::string source;  ///< file name, or the command-line option / case key ("--omega")
  int line = 0;        ///< 1-based line number in `source`, 0 when not applicable
  std::string field;   ///< column, key or quantity ("z", "point 4", "COUNT")
  std::string value;   ///< the offending value as the user wrote it (may be empty)
  std::string rule;    ///< the rule broken, phrased so the user knows what to change

  /// "file.csv:12: field 'z' = '0.3': points must lie on or below the waterline (z <= 0)"
  [[nodiscard]] std::string to_string() const;
};

/// Thrown when input is invalid; carries every issue found.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  [[nodiscard]] const std::vector<InputIssue>& issues() const noexcept { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

/// Collects issues and throws them together.
class IssueList {
 public:
  void add(InputIssue issue) { issues_.push_back(std::move(issue)); }
  [[nodiscard]] bool empty() const noexcept { return issues_.empty(); }
  [[nodiscard]] const std::vector<InputIssue>& issues() const noexcept { return issues_; }
  /// Throws `InputError` if any issue was added.
  void throw_if_any() const;
  /// Runs `check` and adds the issues of any InputError it throws, so that one validator's
  /// problems are reported together with the caller's.
  template <class Check>
  void collect(Check&& check) {
    try {
      check();
    } catch (const InputError& error) {
      for (const auto& issue : error.issues()) add(issue);
    }
  }

 private:
  std::vector<InputIssue> issues_;
};

/// Numerical trouble (singular system, non-convergence) with the frequency/time and a hint.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace seastrip
