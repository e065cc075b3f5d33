#include "seastrip/core/error.hpp"

#include <fmt/format.h>

namespace seastrip {

std::string InputIssue::to_string() const {
  std::string where = source.empty() ? std::string("input") : source;
  if (line > 0) where += fmt::format(":{}", line);
  std::string what;
  if (!field.empty()) {
    what = value.empty() ? fmt::format(" field '{}'", field)
                         : fmt::format(" field '{}' = '{}'", field, value);
  } else if (!value.empty()) {
    what = fmt::format(" value '{}'", value);
  }
  if (what.empty()) return fmt::format("{}: {}", where, rule);
  return fmt::format("{}:{}: {}", where, what, rule);
}

namespace {
std::string join_issues(const std::vector<InputIssue>& issues) {
  std::string message;
  for (const auto& issue : issues) {
    if (!message.empty()) message += '\n';
    message += issue.to_string();
  }
  return message;
}
}  // namespace

InputError::InputError(std::vector<InputIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

void IssueList::throw_if_any() const {
  if (!issues_.empty()) throw InputError(issues_);
}

}  // namespace seastrip
